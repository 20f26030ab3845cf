// The PDF report (ui/report/ReportWriter.h, `kinema report`): its pages, its text as pdftotext reads it (the
// patient fields, the norm set and its citation, the file's SHA-256, every joint beyond the norm), "edited"
// exactly where edited data appears, page 1 against a baseline image, and bad input. Gl*: the report draws
// 3D figures (run under xvfb-run).

#include <filesystem>
#include <fstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <QCryptographicHash>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QRegularExpression>
#include <gtest/gtest.h>

#include "app/render/RenderCommands.h"
#include "app/render/RenderSession.h"
#include "core/DeviationAnalysis.h"
#include "core/Error.h"
#include "support/CliRun.h"
#include "support/SmallBvh.h"
#include "support/TestData.h"
#include "ui/document/Document.h"
#include "ui/document/EditCommand.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/UndoCommandIds.h"
#include "ui/report/ReportDialog.h"
#include "ui/report/ReportWriter.h"
#include "UiTestSupport.h"

namespace {

using kinema::test::runKinema;
namespace fs = std::filesystem;

const std::vector<kinema::cli::Registrar> kDrawing{&kinema::cli::addRenderCommands};

/// A poppler tool's standard output (pdftotext, pdfinfo).
QString poppler(const QString& tool, const QStringList& args) {
    QProcess p;
    p.start(tool, args);
    EXPECT_TRUE(p.waitForFinished(60000)) << tool.toStdString();
    EXPECT_EQ(p.exitCode(), 0) << tool.toStdString() << ": " << p.readAllStandardError().toStdString();
    return QString::fromUtf8(p.readAllStandardOutput());
}

QString pdfText(const fs::path& pdf, int page = 0) {
    QStringList args;  // in reading order (not -layout, which interleaves a table's columns line by line)
    if (page > 0) args << QStringLiteral("-f") << QString::number(page) << QStringLiteral("-l") << QString::number(page);
    args << QString::fromStdString(pdf.string()) << QStringLiteral("-");
    return poppler(QStringLiteral("pdftotext"), args);
}

int pdfPages(const fs::path& pdf) {
    const QString info = poppler(QStringLiteral("pdfinfo"), {QString::fromStdString(pdf.string())});
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

/// pdftotext spreads a table over columns and keeps the font's ligatures (ﬀ): compare without runs of white
/// space, ligatures decomposed.
QString squeezed(const QString& s) {
    return s.normalized(QString::NormalizationForm_KC).replace(QRegularExpression(QStringLiteral("\\s+")), QStringLiteral(" "));
}

TEST(GlReport, StiffKneeDemoAgainstTheGaitNormNamesEverythingAndEveryJointBeyondIt) {
    const fs::path dir = kinema::test::scratchDir("GlReport.StiffKnee");
    const fs::path pdf = dir / "stiff.pdf";
    const auto run = runKinema({"report", "demo:stiff-knee", "-o", pdf.string(), "--norms", "schwartz2008", "--patient",
                                "Jane Doe 4711", "--birth", "1961-03-02", "--session-date", "2026-12-15", "--clinician",
                                "Dr Ada Physio", "--notes", "Knee stiff since surgery"},
                               kDrawing);
    ASSERT_EQ(run.code, 0) << run.err;
    ASSERT_TRUE(fs::exists(pdf));

    // The same plan the writer made: the summary, a page per joint with judged DOFs, the two gait pages.
    auto loaded = kinema::cli::loadMotion("demo:stiff-knee", "schwartz2008", true);
    const kinema::ui::Report report(loaded.document.get(), loaded.gait.get(), {});
    EXPECT_EQ(pdfPages(pdf), report.pageCount());
    EXPECT_EQ(report.pageTitle(report.pageCount() - 1).toStdString(), "Gait: kinematics over the cycle");

    const QString text = squeezed(pdfText(pdf));
    for (const char* field : {"Jane Doe 4711", "1961-03-02", "2026-12-15", "Dr Ada Physio", "Knee stiff since surgery"})
        EXPECT_TRUE(text.contains(QString::fromUtf8(field))) << field;
    const kinema::core::NormSet& norms = loaded.document->analysis()->norms();
    EXPECT_TRUE(text.contains(squeezed(QString::fromStdString(norms.name)))) << norms.name;
    EXPECT_TRUE(text.contains(squeezed(QString::fromStdString(norms.citation)).left(60))) << norms.citation;
    EXPECT_TRUE(text.contains(QStringLiteral("Page 1 of %1").arg(report.pageCount())));
    // Every joint-side the analysis finds beyond the gait norm has its page, which says so.
    int outside = 0;
    for (const kinema::core::JointSummary& s : loaded.document->analysis()->report().summaries) {
        if (s.severity != kinema::core::Severity::Outside) continue;
        ++outside;
        const std::string joint(kinema::core::toString(s.joint));
        int page = -1;
        for (int i = 0; i < report.pageCount(); ++i)
            if (report.pageTitle(i).toLower().toStdString() == joint) page = i + 1;
        ASSERT_GT(page, 0) << joint;
        const QString pageText = squeezed(pdfText(pdf, page));
        const std::string side = s.side == kinema::core::Side::Left ? "left" : "right";
        EXPECT_TRUE(pageText.contains(QString::fromStdString(side + ": outside"))) << joint << " " << side << "\n" << pageText.toStdString();
    }
    EXPECT_GT(outside, 0) << "the stiff knee is beyond the gait norm";
    EXPECT_TRUE(text.contains(QStringLiteral("GPS"))) << "the gait page's scores";
    // An unedited motion: the word never appears.
    EXPECT_FALSE(text.contains(QStringLiteral("edited"), Qt::CaseInsensitive));
    const QString meta = poppler(QStringLiteral("pdfinfo"), {QStringLiteral("-meta"), QString::fromStdString(pdf.string())});
    EXPECT_TRUE(meta.contains(QStringLiteral("Dr Ada Physio"))) << "the XMP author";
    const QString info = poppler(QStringLiteral("pdfinfo"), {QString::fromStdString(pdf.string())});
    EXPECT_TRUE(info.contains(QStringLiteral("Kinema "))) << info.toStdString();
    EXPECT_TRUE(info.contains(QStringLiteral("Jane Doe 4711"))) << "the title";
}

TEST(GlReport, ARealWalkNamesItsFileWithItsSha256) {
    const fs::path bvh = kinema::test::sharedDataDir() / "bvh" / "xia_style_neutral_01_000.bvh";
    const fs::path pdf = kinema::test::scratchDir("GlReport.RealWalk") / "walk.pdf";
    const auto run = runKinema({"report", bvh.string(), "-o", pdf.string(), "--paper", "letter"}, kDrawing);
    ASSERT_EQ(run.code, 0) << run.err;
    QFile file(QString::fromStdString(bvh.string()));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(&file);
    const QString sha = QString::fromLatin1(hash.result().toHex());
    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(sha)) << "SHA-256 " << sha.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("xia_style_neutral_01_000.bvh")));
    EXPECT_TRUE(poppler(QStringLiteral("pdfinfo"), {QString::fromStdString(pdf.string())}).contains(QStringLiteral("612 x 792")));
}

/// Bends the left knee 25° more over frames [first, first + count): one undo step, analysed again.
void editLeftKnee(kinema::cli::LoadedMotion& loaded, int first, int count) {
    kinema::ui::Document& doc = *loaded.document;
    const kinema::core::DofId dof{kinema::core::ClinicalJoint::Knee, kinema::core::Side::Left, 0};
    const auto& angles = doc.analysis()->angles();
    std::vector<double> values;
    for (int f = first; f < first + count; ++f) values.push_back(angles.value(static_cast<std::size_t>(f), dof) + 25.0);
    doc.undoStack()->push(new kinema::ui::EditCommand(&doc, doc.dofCurveEdit(dof, first, values), QStringLiteral("bend"),
                                                      kinema::ui::kUndoNoMerge));
    kinema::cli::analyseAgain(loaded);
}

TEST(GlReport, EditedDataIsMarkedOnEveryPageThatShowsItAndNowhereElse) {
    const kinema::cli::RenderSession session;
    auto loaded = kinema::cli::loadMotion("demo:normal", "", true);
    editLeftKnee(loaded, 20, 40);
    const kinema::ui::Report report(loaded.document.get(), loaded.gait.get(), {});
    const fs::path pdf = kinema::test::scratchDir("GlReport.Edited") / "edited.pdf";
    report.write(QString::fromStdString(pdf.string()));
    ASSERT_EQ(pdfPages(pdf), report.pageCount());
    int marked = 0;
    for (int i = 0; i < report.pageCount(); ++i) {
        const QString title = report.pageTitle(i);
        const bool shows = title == QStringLiteral("Summary") || title == QStringLiteral("Knee") || title.startsWith(QStringLiteral("Gait"));
        EXPECT_EQ(report.pageShowsEdits(i), shows) << title.toStdString();
        const QString text = squeezed(pdfText(pdf, i + 1));
        EXPECT_EQ(text.contains(QStringLiteral("edited"), Qt::CaseInsensitive), shows) << title.toStdString() << "\n" << text.toStdString();
        if (shows) {
            EXPECT_TRUE(text.contains(QStringLiteral("left knee edited: frames 21–60"))) << title.toStdString();  // rows 20..59: frames 21–60 (1-based)
            ++marked;
        }
    }
    EXPECT_GE(marked, 2);
}

TEST(GlReport, PageOneMatchesItsBaselineImage) {
    qputenv("SOURCE_DATE_EPOCH", "1797292800");  // the date printed in the footer: 2026-12-15 00:00 UTC
    const kinema::cli::RenderSession session;
    auto loaded = kinema::cli::loadMotion("demo:stiff-knee", "schwartz2008", true);
    kinema::ui::ReportFields fields;
    fields.patient = QStringLiteral("Baseline Patient");
    fields.sessionDate = QStringLiteral("2026-12-15");
    fields.notes = QStringLiteral("A note.");
    const kinema::ui::Report report(loaded.document.get(), loaded.gait.get(), fields);
    const QImage page = report.pageImage(0, 620).convertToFormat(QImage::Format_RGB888);
    qunsetenv("SOURCE_DATE_EPOCH");
    OIIO::ImageSpec spec(page.width(), page.height(), 3, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf actual(spec);
    for (int y = 0; y < page.height(); ++y)
        actual.set_pixels(OIIO::ROI(0, page.width(), y, y + 1), OIIO::TypeDesc::UINT8, page.constScanLine(y));
    const fs::path baseline = kinema::test::sourceDir() / "tests" / "baselines" / "report_page1.png";
    const fs::path written = kinema::test::scratchDir("GlReport.Baseline") / "report_page1.png";
    actual.write(written.string());
    if (!fs::exists(baseline)) GTEST_FAIL() << "no baseline; this run's page is " << written << " (copy it to " << baseline << ")";
    OIIO::ImageBuf expected(baseline.string());
    ASSERT_EQ(expected.spec().width, page.width());
    ASSERT_EQ(expected.spec().height, page.height());
    // The same fonts and Qt draw the same pixels: on this machine the difference is 0. Another freetype could
    // move a glyph edge by a fraction of a pixel (differences below 0.1 of full scale). Fail when more than
    // 0.05 % of the pixels (about 270) differ by more than 0.1, or any pixel by 0.75 or more: one changed letter
    // of black text ("Patient" to "Patienx") gives 0.87; a missing colour or a moved table far more.
    const OIIO::ImageBufAlgo::CompareResults cmp = OIIO::ImageBufAlgo::compare(actual, expected, 0.1f, 0.75f);
    const double total = static_cast<double>(page.width()) * page.height();
    EXPECT_LT(static_cast<double>(cmp.nfail) / total, 0.0005) << cmp.nfail << " pixels differ; see " << written;
    EXPECT_LT(cmp.maxerror, 0.75) << "see " << written;
}

TEST(GlReport, CancelledLeavesNoFile) {
    const kinema::cli::RenderSession session;
    auto loaded = kinema::cli::loadMotion("demo:normal", "", false);
    const kinema::ui::Report report(loaded.document.get(), nullptr, {});
    const fs::path pdf = kinema::test::scratchDir("GlReport.Cancel") / "cancelled.pdf";
    EXPECT_THROW(report.write(QString::fromStdString(pdf.string()), [](int done, int) { return done < 2; }),
                 kinema::CancelledError);
    EXPECT_FALSE(fs::exists(pdf));
}

TEST(GlReport, BadInputSaysWhyAndWritesNothing) {
    const fs::path dir = kinema::test::scratchDir("GlReport.Bad");
    // An output folder that does not exist.
    auto run = runKinema({"report", "demo:normal", "-o", (dir / "no" / "such" / "r.pdf").string()}, kDrawing);
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find("does not exist"), std::string::npos) << run.err;
    // A norm set that does not exist.
    run = runKinema({"report", "demo:normal", "-o", (dir / "r.pdf").string(), "--norms", "nosuchnorms"}, kDrawing);
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find("nosuchnorms"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "r.pdf"));
    // A file that is not there.
    run = runKinema({"report", (dir / "missing.bvh").string(), "-o", (dir / "r.pdf").string()}, kDrawing);
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find("missing.bvh"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "r.pdf"));
}

TEST(GlReport, AFileWithoutLegsIsReportedWithWhyThereAreNoCycles) {
    const fs::path dir = kinema::test::scratchDir("GlReport.NoLegs");
    std::ofstream(dir / "armsonly.bvh") << kinema::test::kArmsOnlyBvh;
    const fs::path pdf = dir / "armsonly.pdf";
    const auto run = runKinema({"report", (dir / "armsonly.bvh").string(), "-o", pdf.string()}, kDrawing);
    ASSERT_EQ(run.code, 0) << run.err;
    const QString text = squeezed(pdfText(pdf));
    EXPECT_TRUE(text.contains(QStringLiteral("no gait cycles"))) << text.toStdString();
}

}  // namespace

namespace {

/// `kinema report` run as a program, without a display, with `path` as PATH: exit code, stderr, and the
/// number of images (the 3D figures) in the PDF it wrote.
struct Headless {
    int code = -1;
    QString err;
    int images = -1;
};
Headless reportWithoutDisplay(const fs::path& pdf, const QString& path) {
    const kinema::test::ProgramRun run = kinema::test::runWithoutDisplay(
        {QStringLiteral("report"), QStringLiteral("demo:normal"), QStringLiteral("-o"), QString::fromStdString(pdf.string())}, path);
    Headless h;
    h.code = run.code;
    h.err = run.err;
    if (fs::exists(pdf)) {
        const QString list = poppler(QStringLiteral("pdfimages"), {QStringLiteral("-list"), QString::fromStdString(pdf.string())});
        h.images = static_cast<int>(list.count(QLatin1Char('\n'))) - 2;  // two header lines
    }
    return h;
}

TEST(GlReport, WithoutADisplayItStartsItsOwnXvfbOrSaysTheFiguresAreLeftOut) {
    const fs::path dir = kinema::test::scratchDir("GlReport.Headless");
    // With xvfb-run on the PATH: the figures are drawn on an Xvfb of its own.
    const Headless own = reportWithoutDisplay(dir / "own-xvfb.pdf", qEnvironmentVariable("PATH"));
    EXPECT_EQ(own.code, 0) << own.err.toStdString();
    EXPECT_GT(own.images, 0) << own.err.toStdString();
    EXPECT_FALSE(own.err.contains(QStringLiteral("XDG_RUNTIME_DIR"))) << own.err.toStdString();
    // Without it: the report all the same, without figures, and stderr says so.
    const Headless none = reportWithoutDisplay(dir / "no-figures.pdf", QStringLiteral("/nonexistent"));
    EXPECT_EQ(none.code, 0) << none.err.toStdString();
    EXPECT_EQ(none.images, 0);
    EXPECT_TRUE(none.err.contains(QStringLiteral("3D figures left out"))) << none.err.toStdString();
    EXPECT_TRUE(squeezed(pdfText(dir / "no-figures.pdf")).contains(QStringLiteral("3D figures left out"))) << "on the joint pages";
}

}  // namespace

namespace {

TEST(GlReport, TheDialogPreviewsPageOneAsTypedSavesThePdfAndKeepsTheFields) {
    const kinema::cli::RenderSession session;
    auto loaded = kinema::cli::loadMotion("demo:normal", "", true);
    kinema::ui::ReportDialog dialog(loaded.document.get(), loaded.gait.get());
    const QImage before = dialog.previewImage();
    ASSERT_FALSE(before.isNull());
    auto* patient = dialog.findChild<QLineEdit*>();
    ASSERT_NE(patient, nullptr);
    patient->setText(QStringLiteral("Preview Patient"));
    ASSERT_TRUE(kinema::test::waitUntil([&] { return dialog.previewImage() != before; }, 5000)) << "the preview follows the typing";
    const fs::path pdf = kinema::test::scratchDir("GlReport.Dialog") / "dialog.pdf";
    ASSERT_TRUE(dialog.saveTo(QString::fromStdString(pdf.string())));
    EXPECT_TRUE(pdfText(pdf, 1).contains(QStringLiteral("Preview Patient")));
    dialog.done(QDialog::Accepted);
    EXPECT_EQ(loaded.document->reportFields().patient.toStdString(), "Preview Patient") << "kept with the document";
}

}  // namespace
