#include "ui/report/ImageExport.h"

#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QHeaderView>
#include <QLabel>
#include <QLayout>
#include <QPainter>
#include <QPicture>
#include <QPushButton>
#include <QScrollBar>
#include <QTableView>

#include "core/Error.h"
#include "core/Version.h"
#include "io/ImageFile.h"
#include "ui/chart/ChartView.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/scene/SceneDocument.h"

namespace kinema::ui {
namespace {

std::string text(const QString& s) {
    return s.toStdString();
}

bool hasSuffix(const QString& path, const char* suffix) {
    return QFileInfo(path).suffix().compare(QLatin1String(suffix), Qt::CaseInsensitive) == 0;
}

/// Refuses a target whose folder is missing before any work is done (the write would fail at the end).
void checkFolder(const QString& path) {
    const QFileInfo info(path);
    const QFileInfo folder(info.absolutePath());
    if (!folder.exists())
        throw IoError("cannot write " + text(path) + ": the folder " + text(folder.filePath()) +
                      " does not exist");
    if (!folder.isDir())
        throw IoError("cannot write " + text(path) + ": " + text(folder.filePath()) + " is not a folder");
}

/// The colour legend of the deviation states (as under the 3D view), a small box in the upper-left corner of
/// `image`, clear of the figure, which the camera frames in the middle.
void paintLegend(QImage& image, double scale) {
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    QFont font = QApplication::font();
    font.setPixelSize(std::max(9, static_cast<int>(std::lround(13.0 * scale))));
    p.setFont(font);
    const QFontMetricsF fm(font);
    struct Item {
        QColor colour;
        QString label;
    };
    const std::vector<Item> items = {
        {rangeStateColor(RangeState::Within),
         QObject::tr("within the norm (%1)").arg(rangeStateMark(RangeState::Within))},
        {rangeStateColor(RangeState::Borderline),
         QObject::tr("borderline (%1)").arg(rangeStateMark(RangeState::Borderline))},
        {rangeStateColor(RangeState::Outside),
         QObject::tr("outside the norm (%1)").arg(rangeStateMark(RangeState::Outside))},
        {rangeStateColor(RangeState::NotAnalysed), QObject::tr("not analysed")}};
    const QString title = QObject::tr("Joints");
    const double pad = 7.0 * scale, swatch = std::round(fm.ascent() * 0.9), gap = 6.0 * scale,
                 line = fm.height() * 1.15;
    double textWidth = fm.horizontalAdvance(title);
    for (const Item& it : items)
        textWidth = std::max(textWidth, swatch + gap + fm.horizontalAdvance(it.label));
    const double margin = 10.0 * scale;
    const QRectF box(margin, margin, textWidth + 2.0 * pad,
                     line * (1.0 + static_cast<double>(items.size())) + 2.0 * pad - (line - fm.height()));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 215));
    p.drawRoundedRect(box, 4.0 * scale, 4.0 * scale);
    const QColor ink(0x20, 0x20, 0x24);
    double baseline = box.top() + pad + fm.ascent();
    QFont bold = font;
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(ink);
    p.drawText(QPointF(box.left() + pad, baseline), title);
    p.setFont(font);
    for (const Item& it : items) {
        baseline += line;
        const QRectF sw(box.left() + pad, baseline - fm.ascent() + (fm.ascent() - swatch) * 0.6, swatch,
                        swatch);
        p.setPen(QPen(QColor(0x44, 0x44, 0x44), std::max(1.0, scale)));
        p.setBrush(it.colour);
        p.drawRect(sw);
        p.setPen(ink);
        p.drawText(QPointF(sw.right() + gap, baseline), it.label);
    }
}

/// `widget` laid out at `logical` pixels (never on screen).
void layOut(QWidget& widget, QSize logical) {
    widget.ensurePolished();
    widget.resize(logical);
    if (widget.layout()) {
        widget.layout()->invalidate();
        widget.layout()->activate();
    }
}

/// `widget` as laid out, painted into an image of `size` pixels, `scale` times its size: drawn at that pixel
/// ratio (sharp text) when enlarged, drawn at its size and scaled down smoothly when reduced (Qt draws at no
/// pixel ratio below 1).
QImage paintWidget(QWidget& widget, QSize size, double scale) {
    const double ratio = std::max(1.0, scale);
    QImage image(scale >= 1.0 ? size : widget.size(), QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(ratio);
    image.fill(widget.palette().color(QPalette::Window));
    widget.render(&image, QPoint(), QRegion(), QWidget::DrawWindowBackground | QWidget::DrawChildren);
    image.setDevicePixelRatio(1.0);
    if (image.size() != size) image = image.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    return image.convertToFormat(QImage::Format_RGB888);
}

/// The GIF and PNG cases of an animation.
enum class AnimationKind { Gif, PngSequence };

AnimationKind animationKind(const QString& path) {
    if (hasSuffix(path, "gif")) return AnimationKind::Gif;
    if (hasSuffix(path, "png")) return AnimationKind::PngSequence;
    throw Error(text(path) + ": an animation is an animated GIF (.gif) or a numbered PNG sequence (.png)");
}

QString animationDescription(const Document& document, const AnimationRequest& request,
                             const AnimationPlan& plan) {
    QString what;
    const double ft = document.frameTimeSeconds();
    if (request.cycle) {
        const core::GaitCycle& c = *request.cycle;
        what = QObject::tr("%1 gait cycle, frames %2-%3 (%4-%5 s)")
                   .arg(c.side == core::Side::Left ? QObject::tr("left") : QObject::tr("right"))
                   .arg(c.start, 0, 'f', 1)
                   .arg(c.end, 0, 'f', 1)
                   .arg(c.start * ft, 0, 'f', 3)
                   .arg(c.end * ft, 0, 'f', 3);
    } else {
        const int first = plan.frames.empty() ? 0 : plan.frames.front();
        const int last = plan.frames.empty() ? 0 : plan.frames.back();
        what = QObject::tr("frames %1-%2 (0-based; %3-%4 s)")
                   .arg(first)
                   .arg(last)
                   .arg(first * ft, 0, 'f', 3)
                   .arg(last * ft, 0, 'f', 3);
    }
    return QObject::tr("%1, %2, %3 at %4 fps, %5, %6 view")
        .arg(captureName(document), what)
        .arg(QObject::tr("%n frame(s)", "", static_cast<int>(plan.frames.size())))
        .arg(1.0 / plan.frameSeconds, 0, 'g', 4)
        .arg(bodyModelName(request.figure.model), cameraPresetName(request.figure.camera));
}

void removeFiles(const QStringList& files) {
    for (const QString& f : files) QFile::remove(f);
}

}  // namespace

QString bodyModelName(BodyModel model) {
    switch (model) {
        case BodyModel::Lines:
            return QStringLiteral("lines");
        case BodyModel::Surfaces:
            return QStringLiteral("surfaces");
        case BodyModel::Mesh:
            return QStringLiteral("mesh");
    }
    return {};
}

QString cameraPresetName(CameraPreset preset) {
    switch (preset) {
        case CameraPreset::Front:
            return QStringLiteral("front");
        case CameraPreset::Side:
            return QStringLiteral("side");
        case CameraPreset::Top:
            return QStringLiteral("top");
    }
    return {};
}

double exportPixelScale(QSize size) {
    return std::max(1.0, size.height() / 720.0);
}

void checkExportSize(QSize size, const QString& what) {
    if (size.width() < 16 || size.height() < 16 || size.width() > kMaxExportSide ||
        size.height() > kMaxExportSide)
        throw Error(text(what) + ": size " + std::to_string(size.width()) + "x" +
                    std::to_string(size.height()) + " is outside 16x16 to " + std::to_string(kMaxExportSide) +
                    "x" + std::to_string(kMaxExportSide));
}

QString exportSoftware() {
    return QStringLiteral("Kinema %1").arg(QString::fromLatin1(core::kVersion));
}

QString captureName(const Document& document) {
    if (!document.filePath().isEmpty()) return QFileInfo(document.filePath()).fileName();
    return document.displayName();
}

QString frameText(const Document& document, int frame) {
    return QObject::tr("frame %1 (0-based) of %2, %3 s")
        .arg(frame)
        .arg(document.frameCount())
        .arg(frame * document.frameTimeSeconds(), 0, 'f', 3);
}

QString figureDescription(const Document& document, int frame, const FigureOptions& options) {
    return QObject::tr("%1, %2, %3, %4 view")
        .arg(captureName(document), frameText(document, frame), bodyModelName(options.model),
             cameraPresetName(options.camera));
}

void writeImage(const QString& path, const QImage& image, const QString& description) {
    const bool alpha = image.hasAlphaChannel();
    const QImage pixels = image.convertToFormat(alpha ? QImage::Format_RGBA8888 : QImage::Format_RGB888);
    const io::PixelView view{pixels.constBits(), pixels.width(), pixels.height(), alpha ? 4 : 3,
                             pixels.bytesPerLine()};
    io::writeImageFile(path.toStdString(), view, {text(exportSoftware()), text(description)});
}

struct FigureRenderer::Impl {
    const Document& document;
    const GaitModel* gait;
    FigureOptions options;
    Scene scene;
    Impl(const Document& d, const GaitModel* g, const FigureOptions& o) : document(d), gait(g), options(o) {}
};

FigureRenderer::FigureRenderer(const Document& document, const GaitModel* gait, const FigureOptions& options)
    : m(std::make_unique<Impl>(document, gait, options)) {
    if (!document.hasContent()) throw Error("no motion to draw");
    if (!Scene::canRender())
        throw Error(
            "cannot draw the 3D figure: no display to draw it with (DISPLAY is not set; xvfb-run gives one)");
    m->scene.setSkeleton(document.skeleton(), document.poses());
    m->scene.setBodyModel(options.model);
    m->scene.setShadowVisible(options.shadow);
    m->scene.setCameraPreset(options.camera);
}

FigureRenderer::~FigureRenderer() = default;

QImage FigureRenderer::render(int frame, QSize size) {
    checkExportSize(size, QObject::tr("3D figure"));
    const double scale = exportPixelScale(size);
    m->scene.setPixelScale(scale);
    showDocumentFrame(m->scene, m->document, m->gait,
                      std::clamp(frame, 0, std::max(0, m->document.frameCount() - 1)));
    QImage image = m->scene.renderOffscreen(size.width(), size.height());
    if (m->options.legend && m->document.analysis()) paintLegend(image, scale);
    return image;
}

QImage renderChart(Document& document, ViewState& viewState, GaitModel* gait, QSize size) {
    checkExportSize(size, QObject::tr("chart"));
    const double scale = exportPixelScale(size);
    ChartView chart(&document, &viewState);
    if (gait) chart.setGaitModel(gait);
    const QSize logical(static_cast<int>(std::ceil(size.width() / scale)),
                        static_cast<int>(std::ceil(size.height() / scale)));
    layOut(chart, logical);
    chart.frameSelection();
    // Painted as vectors (a picture: the chart then draws no pixel cache) and played back scaled: sharp at
    // any size.
    QPicture picture;
    chart.render(&picture, QPoint(), QRegion(), QWidget::DrawChildren);
    QImage image(size, QImage::Format_RGB888);
    image.fill(chart.palette().color(QPalette::Base));
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    p.scale(scale, scale);
    p.drawPicture(0, 0, picture);
    p.end();
    return image;
}

QImage renderTable(const Document& document, QSize size) {
    checkExportSize(size, QObject::tr("deviation table"));
    const auto analysis = document.analysis();
    if (!analysis)
        throw Error(text(captureName(document)) + ": no deviation table: " +
                    (document.analysisError().isEmpty() ? std::string("the motion has no analysis")
                                                        : text(document.analysisError())));
    DeviationPanel panel(nullptr);
    panel.setAnalysis(analysis);
    panel.setCurrentNormSet(QString::fromStdString(analysis->norms().id));
    // The image shows what the table says, not the panel's buttons.
    for (QPushButton* b : panel.findChildren<QPushButton*>()) b->hide();
    // Nothing may hold the panel wider than the image (the chooser would, with the longest norm set's name).
    panel.normChooser().setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    panel.normChooser().setMinimumContentsLength(8);
    panel.layout()->setSizeConstraint(QLayout::SetNoConstraint);
    QTableView& view = panel.view();
    view.setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view.setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view.setFocusPolicy(Qt::NoFocus);
    QHeaderView& header = *view.horizontalHeader();
    const QAbstractItemView& items = view;  // sizeHintForColumn is public there
    const int columns = header.count();
    std::vector<int> natural(static_cast<std::size_t>(columns));
    const auto measure = [&] {
        int width = 0;
        for (int c = 0; c < columns; ++c)
            width += natural[static_cast<std::size_t>(c)] =
                std::max(items.sizeHintForColumn(c), header.sectionSizeHint(c));
        return width;
    };
    // The whole table, as large as the image lets it be: the scale at which its natural width and height
    // (every column's contents, every row, the caption) fill the image.
    double scale = exportPixelScale(size);
    for (int pass = 0; pass < 2; ++pass) {
        layOut(panel, QSize(static_cast<int>(std::ceil(size.width() / scale)),
                            static_cast<int>(std::ceil(size.height() / scale))));
        const int width = measure() + 2 * view.frameWidth() + (panel.width() - view.width());
        const int height = header.sizeHint().height() + view.verticalHeader()->length() +
                           2 * view.frameWidth() + (panel.height() - view.height());
        scale = std::clamp(
            std::min(size.width() / static_cast<double>(width), size.height() / static_cast<double>(height)),
            0.5, 8.0);
    }
    // The caption right under the rows, the space left (when the width limits the scale) below it.
    view.setMaximumHeight(header.sizeHint().height() + view.verticalHeader()->length() +
                          2 * view.frameWidth());
    panel.caption().setAlignment(Qt::AlignLeft | Qt::AlignTop);
    layOut(panel, QSize(static_cast<int>(std::ceil(size.width() / scale)),
                        static_cast<int>(std::ceil(size.height() / scale))));
    // The columns share the width left over.
    // (The viewport of a view never shown is laid out only when painted: its frame gives the width.)
    const int extra = std::max(0, view.width() - 2 * view.frameWidth() - measure());
    header.setStretchLastSection(false);
    header.setSectionResizeMode(QHeaderView::Fixed);
    for (int c = 0; c < columns; ++c)
        header.resizeSection(c, natural[static_cast<std::size_t>(c)] + extra / columns +
                                    (c == columns - 1 ? extra % columns : 0));
    view.scrollToTop();
    view.horizontalScrollBar()->setValue(0);
    return paintWidget(panel, size, scale);
}

QString sequencePath(const QString& path, int index, int count) {
    const QFileInfo info(path);
    const int digits = std::max(4, static_cast<int>(QString::number(std::max(1, count)).size()));
    const QString name = QStringLiteral("%1-%2.%3")
                             .arg(info.completeBaseName())
                             .arg(index, digits, 10, QLatin1Char('0'))
                             .arg(info.suffix());
    return info.path() == QLatin1String(".") && !path.startsWith(QLatin1String("./"))
               ? name
               : QDir(info.path()).filePath(name);
}

AnimationPlan planAnimation(const Document& document, const AnimationRequest& request) {
    const AnimationKind kind = animationKind(request.path);
    if (!document.hasContent() || document.frameCount() < 1) throw Error("no motion to animate");
    const int frames = document.frameCount();
    const double ft = document.frameTimeSeconds();
    const double captureFps = 1.0 / ft;
    const bool gif = kind == AnimationKind::Gif;
    double fps = request.fps;
    if (fps < 0.0 || !std::isfinite(fps))
        throw Error("frame rate " + std::to_string(fps) + ": must be positive");
    if (gif && fps > 50.0)
        throw Error("frame rate " + QString::number(fps).toStdString() +
                    ": a GIF plays at most 50 frames per second");
    if (fps > captureFps * 1.0001)
        throw Error("frame rate " + QString::number(fps).toStdString() + ": above the capture's own (" +
                    QString::number(captureFps, 'g', 6).toStdString() + " frames per second)");
    if (fps == 0.0 && gif) fps = std::min(kDefaultAnimationFps, captureFps);
    AnimationPlan plan;
    plan.frameSeconds = gif ? io::GifWriter::frameSecondsFor(fps) : fps > 0.0 ? 1.0 / fps : ft;
    if (request.cycle) {
        const core::GaitCycle& c = *request.cycle;
        if (!(c.end > c.start) || c.start < 0.0 || c.end > frames - 1 + 1e-6)
            throw Error("gait cycle " + QString::number(c.start, 'f', 1).toStdString() + "-" +
                        QString::number(c.end, 'f', 1).toStdString() + " lies outside the motion's frames");
        // Evenly over the cycle, its end left out (it is the next cycle's start): a GIF loops without a jump.
        const double seconds = (c.end - c.start) * ft;
        const int count = std::max(1, static_cast<int>(std::lround(seconds / plan.frameSeconds)));
        for (int k = 0; k < count; ++k)
            plan.frames.push_back(std::clamp(
                static_cast<int>(std::lround(c.start + k * (c.end - c.start) / count)), 0, frames - 1));
        return plan;
    }
    FrameRange range = request.range.isEmpty() ? FrameRange{0, frames - 1} : request.range;
    if (range.first < 0 || range.last >= frames)
        throw Error("frames " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                    " lie outside the " + std::to_string(frames) + " frames of the motion (0-" +
                    std::to_string(frames - 1) + ")");
    if (!gif && request.fps == 0.0) {
        for (int f = range.first; f <= range.last; ++f) plan.frames.push_back(f);
        return plan;
    }
    const double seconds = (range.last - range.first) * ft;
    const int count = static_cast<int>(std::floor(seconds / plan.frameSeconds + 1e-9)) + 1;
    for (int k = 0; k < count; ++k)
        plan.frames.push_back(
            std::min(range.last, range.first + static_cast<int>(std::lround(k * plan.frameSeconds / ft))));
    return plan;
}

core::GaitCycle gaitCycle(const GaitModel& gait, core::Side side, int number) {
    const auto analysis = gait.analysis();
    const std::string sideName = side == core::Side::Left ? "left" : "right";
    if (!analysis) throw Error("no gait analysis of this motion (it needs clinical angles of the legs)");
    std::vector<core::GaitCycle> cycles;
    for (const core::GaitCycle& c : analysis->cycles)
        if (c.side == side) cycles.push_back(c);
    if (cycles.empty()) {
        std::string why = "no " + sideName + " gait cycle found";
        for (const std::string& m : analysis->messages) why += (why.back() == ':' ? " " : ": ") + m;
        throw Error(why);
    }
    if (number < 1 || number > static_cast<int>(cycles.size()))
        throw Error(sideName + " gait cycle " + std::to_string(number) + ": there are " +
                    std::to_string(cycles.size()) + " " + sideName + " cycles (1-" +
                    std::to_string(cycles.size()) + ")");
    return cycles[static_cast<std::size_t>(number - 1)];
}

QStringList exportAnimation(const Document& document, const GaitModel* gait, const AnimationRequest& request,
                            const ExportProgress& progress) {
    const AnimationKind kind = animationKind(request.path);
    checkExportSize(request.size, request.path);
    const AnimationPlan plan = planAnimation(document, request);
    checkFolder(request.path);
    const int total = static_cast<int>(plan.frames.size());
    FigureRenderer renderer(document, gait, request.figure);
    if (progress && !progress(0, total)) throw CancelledError();
    if (kind == AnimationKind::Gif) {
        io::GifWriter gif;
        gif.open(request.path.toStdString(), request.size.width(), request.size.height(),
                 1.0 / plan.frameSeconds,
                 {text(exportSoftware()), text(animationDescription(document, request, plan))});
        // Drawn here, encoded on other threads: the progress counts the frames encoded and is asked again
        // (the UI handles its events) while the encoders have all the frames they keep. A cancel throws; the
        // writer discards the GIF.
        const int slice = progress ? 30 : 1000;
        const auto report = [&] {
            if (progress && !progress(gif.encodedFrames(), total)) throw CancelledError();
        };
        for (int i = 0; i < total; ++i) {
            while (!gif.waitForRoom(slice)) report();
            const QImage image = renderer.render(plan.frames[static_cast<std::size_t>(i)], request.size);
            gif.addFrame({image.constBits(), image.width(), image.height(), 3, image.bytesPerLine()});
            report();
        }
        while (!gif.waitForEncoding(slice)) report();
        report();
        gif.finish();
        return {request.path};
    }
    QStringList written;
    try {
        for (int i = 0; i < total; ++i) {
            const int frame = plan.frames[static_cast<std::size_t>(i)];
            const QString path = sequencePath(request.path, i + 1, total);
            writeImage(path, renderer.render(frame, request.size),
                       figureDescription(document, frame, request.figure));
            written << path;
            if (progress && !progress(i + 1, total)) throw CancelledError();
        }
    } catch (...) {
        removeFiles(written);
        throw;
    }
    return written;
}

}  // namespace kinema::ui
