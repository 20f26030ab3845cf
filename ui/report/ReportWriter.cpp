#include "ui/report/ReportWriter.h"

#include <QBuffer>
#include <QDateTime>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include "core/Error.h"
#include "core/Version.h"
#include "io/AtomicFile.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/report/ReportPages.h"
#include "ui/scene/Scene.h"

namespace kinema::ui {

using report::Context;
using report::PageKind;

struct Report::Impl {
    Context ctx;
};

namespace {

/// The 3D figure at each joint page's worst frame, from the front and the side, as the program draws it
/// (surfaces, joints in their deviation colours, the joint highlighted).
void renderSnapshots(Context& ctx) {
    const Document& doc = *ctx.document;
    const MotionAnalysis& a = ctx.analysis();
    Scene scene;
    scene.setSkeleton(doc.skeleton(), *doc.sharedPoses());
    scene.setBodyModel(BodyModel::Surfaces);
    for (const report::Page& page : ctx.pages) {
        if (page.kind != PageKind::Joint) continue;
        const std::optional<int> frame = report::worstFrameOf(a, page.joint);
        if (!frame) continue;
        report::Snapshot shot;
        shot.frame = *frame;
        scene.showFrame(*frame);
        scene.setJointStates(a.jointStates(*frame));
        const int left = a.jointOf(page.joint, core::Side::Left);
        scene.setSelectedJoint(left >= 0 ? left : a.jointOf(page.joint, core::Side::Right));
        scene.setCameraPreset(CameraPreset::Front);
        shot.front = scene.renderOffscreen(480, 640);
        scene.setCameraPreset(CameraPreset::Side);
        shot.side = scene.renderOffscreen(480, 640);
        ctx.snapshots[static_cast<int>(page.joint)] = std::move(shot);
    }
}

QByteArray xmpMetadata(const QString& title, const QString& author) {
    auto esc = [](const QString& s) { return s.toHtmlEscaped(); };
    const QString xmp = QStringLiteral(
        "<?xpacket begin='' id='W5M0MpCehiHzreSzNTczkc9d'?>"
        "<x:xmpmeta xmlns:x='adobe:ns:meta/'><rdf:RDF xmlns:rdf='http://www.w3.org/1999/02/22-rdf-syntax-ns#'>"
        "<rdf:Description rdf:about='' xmlns:dc='http://purl.org/dc/elements/1.1/' "
        "xmlns:xmp='http://ns.adobe.com/xap/1.0/' xmlns:pdf='http://ns.adobe.com/pdf/1.3/'>"
        "<dc:title><rdf:Alt><rdf:li xml:lang='x-default'>%1</rdf:li></rdf:Alt></dc:title>"
        "<dc:creator><rdf:Seq><rdf:li>%2</rdf:li></rdf:Seq></dc:creator>"
        "<xmp:CreatorTool>Kinema %3</xmp:CreatorTool><pdf:Producer>Kinema %3 (Qt %4)</pdf:Producer>"
        "</rdf:Description></rdf:RDF></x:xmpmeta><?xpacket end='w'?>")
                            .arg(esc(title), esc(author), QString::fromLatin1(core::kVersion), QString::fromLatin1(qVersion()));
    return xmp.toUtf8();
}

}  // namespace

Report::Report(Document* document, GaitModel* gait, ReportFields fields, ReportOptions options)
    : m(std::make_unique<Impl>()) {
    if (!document || !document->hasContent() || !document->analysis())
        throw Error("a report needs an analysed motion");
    Context& ctx = m->ctx;
    ctx.document = document;
    // With cycles, the gait pages; without, the summary says why there are none.
    ctx.gait = gait && gait->analysis() ? gait : nullptr;
    ctx.fields = std::move(fields);
    ctx.options = options;
    ctx.pageSize = options.paper == Paper::Letter ? QSizeF(612.0, 792.0) : QPageSize(QPageSize::A4).size(QPageSize::Point);
    const QString path = document->filePath();
    ctx.fileName = path.isEmpty() ? document->displayName() : QFileInfo(path).fileName();
    ctx.sha256 = document->fileSha256();  // once per opened file, not per preview
    // SOURCE_DATE_EPOCH (reproducible builds' convention) fixes the date printed, for identical reports.
    bool fixed = false;
    const qint64 epoch = qEnvironmentVariable("SOURCE_DATE_EPOCH").toLongLong(&fixed);
    ctx.generated = (fixed ? QDateTime::fromSecsSinceEpoch(epoch, Qt::UTC) : QDateTime::currentDateTime())
                        .toString(QStringLiteral("yyyy-MM-dd HH:mm"));
    ctx.pages = report::planPages(ctx);
    if (options.snapshots) {
        if (Scene::canRender()) renderSnapshots(ctx);
        else ctx.notes << QObject::tr("3D figures left out: no display to draw them with");
    }
}

Report::~Report() = default;

int Report::pageCount() const { return static_cast<int>(m->ctx.pages.size()); }
QString Report::pageTitle(int page) const { return m->ctx.pages.at(static_cast<std::size_t>(page)).title; }
bool Report::pageShowsEdits(int page) const { return !m->ctx.pages.at(static_cast<std::size_t>(page)).edits.isEmpty(); }
QSizeF Report::pageSizePoints() const { return m->ctx.pageSize; }
QString Report::fileSha256() const { return m->ctx.sha256; }
QStringList Report::notes() const { return m->ctx.notes; }

void Report::paintPage(QPainter& painter, int page) const {
    const Context& ctx = m->ctx;
    const report::Page& pg = ctx.pages.at(static_cast<std::size_t>(page));
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QRectF body = report::paintFrame(painter, ctx, page);
    switch (pg.kind) {
        case PageKind::Summary: report::paintSummary(painter, ctx, body); break;
        case PageKind::Joint: report::paintJoint(painter, ctx, pg, body); break;
        case PageKind::GaitParameters: report::paintGaitParameters(painter, ctx, pg, body); break;
        case PageKind::GaitCycles: report::paintGaitCycles(painter, ctx, pg, body); break;
    }
    painter.restore();
}

QImage Report::pageImage(int page, int widthPx) const {
    const QSizeF size = m->ctx.pageSize;
    const double scale = widthPx / size.width();
    QImage image(widthPx, static_cast<int>(std::lround(size.height() * scale)), QImage::Format_RGB32);
    // 72 dots per inch: a point of the page is a unit of the painter before the scale, as in the PDF.
    image.setDotsPerMeterX(2835);
    image.setDotsPerMeterY(2835);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.scale(scale, scale);
    paintPage(painter, page);
    return image;
}

QByteArray Report::pdf(const ReportProgress& progress) const {
    const Context& ctx = m->ctx;
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setResolution(72);  // a device unit is a point
        writer.setPageLayout(QPageLayout(ctx.options.paper == Paper::Letter ? QPageSize(QPageSize::Letter) : QPageSize(QPageSize::A4),
                                         QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
        const QString title = ctx.fields.patient.trimmed().isEmpty()
                                  ? QObject::tr("Kinema report: %1").arg(ctx.fileName)
                                  : QObject::tr("Kinema report: %1, %2").arg(ctx.fields.patient.trimmed(), ctx.fileName);
        writer.setTitle(title);
        writer.setCreator(QStringLiteral("Kinema %1").arg(QString::fromLatin1(core::kVersion)));
        writer.setDocumentXmpMetadata(xmpMetadata(title, ctx.fields.clinician.trimmed()));
        QPainter painter(&writer);
        for (int i = 0; i < pageCount(); ++i) {
            if (progress && !progress(i, pageCount())) throw CancelledError();
            if (i > 0) writer.newPage();
            paintPage(painter, i);
        }
        painter.end();
    }
    if (progress) progress(pageCount(), pageCount());
    return buffer.data();
}

void Report::write(const QString& path, const ReportProgress& progress) const {
    const QByteArray bytes = pdf(progress);
    io::writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace kinema::ui
