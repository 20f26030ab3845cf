// ui/report/ImageExport.h without OpenGL (Qt's offscreen platform): the chart and the deviation table as
// images of the requested size (not blank, the table whole), images written with their metadata, which
// frames an animation draws, the sequence's file names, the gait cycle chosen.

#include <filesystem>
#include <set>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <QColor>

#include "UiTestSupport.h"
#include "core/Error.h"
#include "support/TestData.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/ViewState.h"
#include "ui/report/ImageExport.h"

using namespace kinema;
namespace fs = std::filesystem;

namespace {

int distinctColours(const QImage& image) {
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

/// Pixels within 30 (sum over channels) of `colour`.
int pixelsNear(const QImage& image, const QColor& colour) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
                    std::abs(c.blue() - colour.blue()) <
                30)
                ++n;
        }
    return n;
}

struct Demo {
    ui::Document document;
    ui::ViewState view{&document};
    Demo() { document.setContent(test::demoContent()); }
};

}  // namespace

TEST(ImageExport, ChartImageHasTheSizeAndTheCurves) {
    Demo demo;
    demo.view.setFrame(40);
    for (const QSize size : {QSize(1920, 1080), QSize(3840, 2160), QSize(640, 480)}) {
        const QImage chart = ui::renderChart(demo.document, demo.view, nullptr, size);
        EXPECT_EQ(chart.size(), size);
        EXPECT_GT(distinctColours(chart), 50) << size.width();
        // The left side's curves are drawn in its red, in proportion to the size (lines scale with it).
        const double red =
            pixelsNear(chart, QColor(0xC0, 0x1C, 0x28)) / static_cast<double>(size.width() * size.height());
        EXPECT_GT(red, 0.001) << size.width();
    }
}

TEST(ImageExport, TableImageShowsEveryColumnAtAnySize) {
    Demo demo;
    const auto analysis = demo.document.analysis();
    ASSERT_TRUE(analysis);
    for (const QSize size : {QSize(1920, 1080), QSize(1200, 1600), QSize(800, 300)}) {
        const QImage table = ui::renderTable(demo.document, size);
        EXPECT_EQ(table.size(), size);
        EXPECT_GT(distinctColours(table), 20);
        // Cells within the norm are filled with the state's colour (a light tint of it): many such pixels
        // in the rightmost tenth too, so the last column is not cut off.
        const QImage right = table.copy(size.width() * 9 / 10, 0, size.width() / 10, size.height());
        int tinted = 0;
        for (int y = 0; y < right.height(); ++y)
            for (int x = 0; x < right.width(); ++x) {
                const QColor c = right.pixelColor(x, y);
                if (c.blue() > c.red() + 20) ++tinted;
            }
        EXPECT_GT(tinted, right.width() * 4) << size.width() << "x" << size.height();
    }
    ui::Document empty;
    std::unique_ptr<ui::DocumentContent> content = test::loadedContent(QStringLiteral("demo:normal"));
    empty.setContent(std::move(content));
    empty.setAnalysis(nullptr, QStringLiteral("No clinical angles: test"));
    try {
        ui::renderTable(empty, QSize(640, 480));
        ADD_FAILURE() << "a table without analysis";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("No clinical angles: test"), std::string::npos) << e.what();
    }
}

TEST(ImageExport, WrittenImagesCarrySoftwareAndDescription) {
    Demo demo;
    const fs::path dir = test::scratchDir("ImageExport.Write");
    const QImage chart = ui::renderChart(demo.document, demo.view, nullptr, QSize(320, 200));
    const QString path = QString::fromStdString((dir / "chart.png").string());
    ui::writeImage(path, chart, QStringLiteral("the chart"));
    auto in = OIIO::ImageInput::open(path.toStdString());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 320);
    EXPECT_EQ(in->spec().get_string_attribute("Software"), ui::exportSoftware().toStdString());
    EXPECT_EQ(in->spec().get_string_attribute("ImageDescription"), "the chart");
    EXPECT_THROW(ui::writeImage(QString::fromStdString((dir / "x.webp").string()), chart, {}), Error);
    EXPECT_THROW(ui::renderChart(demo.document, demo.view, nullptr, QSize(9000, 10)), Error);
    EXPECT_EQ(
        ui::figureDescription(demo.document, 12, {}),
        QStringLiteral("Demo: Normal walking, frame 12 (0-based) of 264, 0.200 s, surfaces, side view"));
}

TEST(ImageExport, AnimationPlansSampleTheCaptureAtTheRate) {
    Demo demo;
    const ui::Document& doc = demo.document;
    ASSERT_EQ(doc.frameCount(), 264);  // 60 fps
    ui::AnimationRequest r;
    r.path = QStringLiteral("a.gif");
    r.range = {0, 59};
    // A GIF at 15 fps: 7/100 s a frame (14.3 fps), frame k at 0.07 k s.
    ui::AnimationPlan plan = ui::planAnimation(doc, r);
    EXPECT_DOUBLE_EQ(plan.frameSeconds, 0.07);
    ASSERT_EQ(plan.frames.size(), 15u);  // 0 .. 0.98 s
    EXPECT_EQ(plan.frames[1], 4);        // 0.07 s = frame 4.2
    EXPECT_EQ(plan.frames[14], 59);
    // A PNG sequence: every frame, or at the rate asked.
    r.path = QStringLiteral("a.png");
    plan = ui::planAnimation(doc, r);
    EXPECT_EQ(plan.frames.size(), 60u);
    EXPECT_DOUBLE_EQ(plan.frameSeconds, 1.0 / 60.0);
    r.fps = 30.0;
    plan = ui::planAnimation(doc, r);
    EXPECT_EQ(plan.frames.size(), 30u);
    EXPECT_EQ(plan.frames[1], 2);
    // All frames when no range is given.
    r.range = {};
    r.fps = 0.0;
    EXPECT_EQ(ui::planAnimation(doc, r).frames.size(), 264u);
    // Refused: beyond the capture's rate, outside the motion, another extension.
    r.fps = 120.0;
    EXPECT_THROW(ui::planAnimation(doc, r), Error);
    r.fps = 0.0;
    r.range = {200, 300};
    EXPECT_THROW(ui::planAnimation(doc, r), Error);
    r.range = {};
    r.path = QStringLiteral("a.mov");
    EXPECT_THROW(ui::planAnimation(doc, r), Error);
}

TEST(ImageExport, SequenceNamesAndGaitCycles) {
    EXPECT_EQ(ui::sequencePath(QStringLiteral("/tmp/walk.png"), 7, 120),
              QStringLiteral("/tmp/walk-0007.png"));
    EXPECT_EQ(ui::sequencePath(QStringLiteral("walk.PNG"), 12, 20000), QStringLiteral("walk-00012.PNG"));
    EXPECT_EQ(ui::sequencePath(QStringLiteral("out/a.b.png"), 1, 1), QStringLiteral("out/a.b-0001.png"));

    ui::Document doc;
    ui::GaitModel gait(&doc);
    std::unique_ptr<ui::DocumentContent> content = test::demoContent();
    const auto analysis = content->analysis;
    doc.setContent(std::move(content));
    doc.setAnalysis(analysis);  // as the program installs it: the gait analysis follows
    gait.waitForIdle();
    test::waitUntil([&] { return gait.analysis() != nullptr; });
    ASSERT_TRUE(gait.analysis());
    const core::GaitCycle first = ui::gaitCycle(gait, core::Side::Left, 1);
    EXPECT_EQ(first.side, core::Side::Left);
    EXPECT_GT(first.end, first.start);
    const core::GaitCycle second = ui::gaitCycle(gait, core::Side::Left, 2);
    EXPECT_GT(second.start, first.start);
    EXPECT_THROW(ui::gaitCycle(gait, core::Side::Right, 0), Error);
    EXPECT_THROW(ui::gaitCycle(gait, core::Side::Right, 50), Error);
}
