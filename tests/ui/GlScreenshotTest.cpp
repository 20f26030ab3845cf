// Writes the documentation screenshots (docs/images/ are copied from here) and checks that the
// window grab contains the 3D view (not a blank or uniform image).

#include <tuple>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QMouseEvent>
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
#include "ui/chart/ChartView.h"
#include "ui/document/Document.h"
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

// The chart: the demo's five lanes, a real walk's knee against the norm band, and a curve being edited
// over its ghost, in the window at 1280x800 with the chart raised. Writes chart-*.png to look at.
TEST(GlScreenshotTest, WritesTheChartImages) {
    ui::MainWindow w;
    w.resize(1280, 800);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }));
    w.viewState().setPlaying(false);
    w.viewState().setFrame(100);
    auto* dock = qobject_cast<QDockWidget*>(w.chartView().parentWidget());
    ASSERT_TRUE(dock);
    dock->raise();
    w.resizeDocks({dock}, {430}, Qt::Vertical);
    shot(w, "chart-window-1280x800");
    dock->setFloating(true);
    dock->resize(1200, 640);
    shot(*dock, "chart-demo-five-lanes");
    // The demo's own curve set: the knee's swing peak lowered by 25 degrees in every cycle (the teacher's
    // stiff knee), its keys shown in each cycle over the curve as it was.
    w.viewState().selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    ASSERT_TRUE(w.chartView().startEditing()) << w.chartView().lastMessage().toStdString();
    {
        const core::Curve& set = *w.chartView().editedCurve();
        std::size_t top = 0;
        for (std::size_t i = 0; i < set.size(); ++i)
            if (set.keys()[i].value > set.keys()[top].value) top = i;
        const double t = (1.0 + set.keys()[top].time / 100.0) * w.document().gaitCycleSeconds();
        const QPointF from = w.chartView().toPixel(0, t, set.keys()[top].value);
        const QPointF to = w.chartView().toPixel(0, t, set.keys()[top].value - 25.0);
        for (auto [type, at, b, bs] : {std::tuple{QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::MouseButtons(Qt::LeftButton)},
                                       std::tuple{QEvent::MouseMove, to, Qt::NoButton, Qt::MouseButtons(Qt::LeftButton)},
                                       std::tuple{QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::MouseButtons(Qt::NoButton)}}) {
            QMouseEvent e(type, at, w.chartView().mapToGlobal(at.toPoint()), b, bs, Qt::NoModifier);
            QApplication::sendEvent(&w.chartView(), &e);
        }
    }
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }));
    shot(*dock, "chart-demo-set-edit");
    w.chartView().stopEditing();
    w.viewState().clearSelection();
    const auto files = test::realWalkingFiles();
    w.openFile(QString::fromStdString(files.front().string()));
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }));
    w.viewState().selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    w.viewState().setFrame(w.viewState().frameCount() / 2);
    w.chartView().frameAll();
    shot(*dock, "chart-real-walk-knee");
    // Edit the left knee over four seconds: its swing peaks lowered by dragging one key down.
    const double dt = w.document().frameTimeSeconds();
    w.chartView().setTimeView(w.viewState().frame() * dt - 2.0, w.viewState().frame() * dt + 2.0);
    ASSERT_TRUE(w.chartView().startEditing()) << w.chartView().lastMessage().toStdString();
    const core::Curve& curve = *w.chartView().editedCurve();
    std::size_t peak = 1;
    for (std::size_t i = 1; i + 1 < curve.size(); ++i)
        if (curve.keys()[i].value > curve.keys()[peak].value) peak = i;
    const core::Key k = curve.keys()[peak];
    const QPointF from = w.chartView().toPixel(0, k.time, k.value);
    const QPointF to = w.chartView().toPixel(0, k.time, k.value - 25.0);
    auto mouse = [&](QEvent::Type type, QPointF at, Qt::MouseButton b, Qt::MouseButtons bs) {
        QMouseEvent e(type, at, w.chartView().mapToGlobal(at.toPoint()), b, bs, Qt::NoModifier);
        QApplication::sendEvent(&w.chartView(), &e);
    };
    mouse(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    mouse(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
    mouse(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }));
    shot(*dock, "chart-edited-knee");
}
