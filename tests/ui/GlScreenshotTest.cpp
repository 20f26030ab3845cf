// Writes the documentation screenshots (docs/images/ are copied from here) and checks that the
// window grab contains the 3D view (not a blank or uniform image).

#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QTest>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/app/AnalysisReactions.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/app/MainWindow.h"
#include "ui/scene/SceneView.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

int distinctColours(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
    return colours.size();
}

QString shot(QWidget& w, const std::string& name) {
    static const auto dir = test::sharedOutputDir("ui-screenshots");
    QTest::qWait(100);
    const QImage image = w.grab().toImage();
    const QString path = QString::fromStdString((dir / (name + ".png")).string());
    image.save(path);
    EXPECT_GT(distinctColours(image), 50) << name;
    return path;
}

}  // namespace

TEST(GlScreenshotTest, WritesTheDocumentationImages) {
    ui::MainWindow w;
    w.resize(1560, 940);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }));
    w.viewState().setPlaying(false);  // the demo walks on start; the picture needs a fixed frame
    w.viewState().setFrame(40);
    shot(w, "demo-start");
    for (auto [model, name] : {std::pair{ui::BodyModel::Lines, "model-lines"},
                               std::pair{ui::BodyModel::Surfaces, "model-surfaces"},
                               std::pair{ui::BodyModel::Mesh, "model-mesh"}}) {
        w.sceneView().setBodyModel(model);
        shot(w.sceneView(), name);
    }
    w.sceneView().setBodyModel(ui::BodyModel::Surfaces);
    const auto files = test::realWalkingFiles();
    ASSERT_FALSE(files.empty());
    w.openFile(QString::fromStdString(files.front().string()));
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }));
    w.sceneView().setCameraPreset(ui::CameraPreset::Side);
    w.viewState().setFrame(w.viewState().frameCount() / 2);
    shot(w, "real-capture-side");
    // The table with out-of-range cells and its caption: the capture against the default norm set (AAOS).
    shot(*w.deviationPanel().parentWidget(), "deviation-table");
}

// A laptop's screen: the deviation caption (neutral, notes, norm set) stays whole under the table, and the
// table keeps rows to read. Writes window-1280x800.png and deviation-table-1280x800.png to look at.
TEST(GlScreenshotTest, TheDeviationCaptionFitsAt1280x800) {
    ui::MainWindow w;
    w.resize(1280, 800);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    const auto file = test::sharedDataDir() / "bvh" / "neuron_xyz_milad_125fps_blankline.bvh";
    w.openFile(QString::fromStdString(file.string()));
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }));
    ASSERT_TRUE(w.document().analysis());
    QTest::qWait(100);
    QLabel& caption = w.deviationPanel().caption();
    EXPECT_TRUE(caption.isVisible());
    EXPECT_GE(caption.height(), caption.heightForWidth(caption.width())) << "the caption is cut";
    QTableView& table = w.deviationPanel().view();
    EXPECT_GE(table.viewport()->height(), 4 * table.verticalHeader()->defaultSectionSize()) << "fewer than 4 rows show";
    shot(w, "window-1280x800");
    shot(*w.deviationPanel().parentWidget(), "deviation-table-1280x800");
    // The longest caption: a chosen zero frame and the source paper's norm set with its caveat.
    w.viewState().setFrame(100);
    ui::useFrameAsZeroReaction(w.document(), w.viewState().frame());
    w.deviationPanel().setCurrentNormSet(QStringLiteral("zhao2012"));
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }));
    QTest::qWait(100);
    EXPECT_TRUE(caption.text().contains(QStringLiteral("frame 101 of the timeline")));
    EXPECT_GE(caption.height(), caption.heightForWidth(caption.width())) << "the caption is cut";
    EXPECT_GE(table.viewport()->height(), 3 * table.verticalHeader()->defaultSectionSize()) << "fewer than 3 rows show";
    shot(*w.deviationPanel().parentWidget(), "deviation-table-1280x800-choices");
}
