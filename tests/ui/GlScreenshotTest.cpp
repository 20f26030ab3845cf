// Writes the documentation screenshots (docs/images/ are copied from here) and checks that the
// window grab contains the 3D view (not a blank or uniform image).

#include <QDir>
#include <QTableView>
#include <QTest>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/DeviationPanel.h"
#include "ui/MainWindow.h"
#include "ui/SceneView.h"
#include "ui/TimelineWidget.h"

using namespace kinema;

namespace {

int distinctColours(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
    return colours.size();
}

QString shot(QWidget& w, const std::string& name) {
    static const auto dir = test::scratchDir("ui-screenshots");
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
    w.timeline().pause();  // the demo walks on start; the picture needs a fixed frame
    w.timeline().setFrame(40);
    shot(w, "demo-start");
    for (auto [model, name] : {std::pair{ui::BodyModel::Lines, "model-lines"},
                               std::pair{ui::BodyModel::Surfaces, "model-surfaces"},
                               std::pair{ui::BodyModel::Mesh, "model-mesh"}}) {
        w.setBodyModel(model);
        shot(w.sceneView(), name);
    }
    w.setBodyModel(ui::BodyModel::Surfaces);
    const auto files = test::realWalkingFiles();
    ASSERT_FALSE(files.empty());
    w.openFile(QString::fromStdString(files.front().string()));
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }));
    w.setCameraPreset(ui::CameraPreset::Side);
    w.timeline().setFrame(w.timeline().frameCount() / 2);
    shot(w, "real-capture-side");
    // The table with out-of-range cells: the capture against the source paper's norm set.
    shot(*w.deviationPanel().parentWidget(), "deviation-table");
}
