// "Load body part gives no confirmation and a part in the wrong units is invisible: say what was attached
// where, and scale a part whose size is far from the segment's (say so)." A thigh-sized box written in
// millimetres, centimetres and metres, attached to the demo's left thigh (a skeleton in centimetres) through
// View ▸ Load body part's reaction in a main window (the file dialog aside).

#include <fstream>

#include <QAction>
#include <QMainWindow>
#include <QStatusBar>
#include <QTest>
#include <gtest/gtest.h>

#include <vtkRenderer.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/app/ViewReactions.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"
#include "ui/scene/SceneAccess.h"
#include "ui/scene/SceneView.h"

using namespace kinema;

namespace {

// A box 12 x 42 x 12 cm (a thigh, hanging down from the hip) in units of `cmPerUnit`.
void writeThigh(const std::filesystem::path& file, double unitsPerCm) {
    const double x = 6.0 * unitsPerCm, y = -42.0 * unitsPerCm, z = 6.0 * unitsPerCm;
    std::ofstream out(file);
    for (int k = 0; k < 8; ++k)
        out << "v " << ((k & 1) ? x : -x) << ' ' << ((k & 2) ? y : 0.0) << ' ' << ((k & 4) ? z : -z) << '\n';
    out << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
}

struct Case {
    const char* name;
    double unitsPerCm;
    double scale;  // expected
};

class GlBodyPartTest : public ::testing::TestWithParam<Case> {};

TEST_P(GlBodyPartTest, SaysWhatWasAttachedWhereAndScalesAPartInOtherUnits) {
    const Case c = GetParam();
    ui::Document document;
    ui::ViewState viewState(&document);
    QMainWindow window;
    auto* view = new ui::SceneView(&document, &viewState);
    window.setCentralWidget(view);
    window.resize(900, 700);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    document.setContent(test::loadedContent(QStringLiteral("demo:normal")));
    ASSERT_TRUE(document.hasContent());
    const int thigh = document.skeleton().find("LeftUpLeg");
    ASSERT_GE(thigh, 0);
    viewState.selectJoint(thigh);
    QAction action(QStringLiteral("Load body part"));
    ui::LoadBodyPartReaction reaction(&action, *view, viewState);
    EXPECT_TRUE(action.isEnabled());

    const auto file = test::scratchDir(std::string("ui-body-part-") + c.name) / (std::string("thigh_") + c.name + ".obj");
    writeThigh(file, c.unitsPerCm);
    const QString message = reaction.attach(QString::fromStdString(file.string()));
    EXPECT_EQ(window.statusBar()->currentMessage(), message);
    EXPECT_EQ(view->bodyModel(), ui::BodyModel::Mesh);
    const QString expectedStart = QStringLiteral("Attached thigh_%1.obj to Left hip (LeftUpLeg)").arg(QString::fromLatin1(c.name));
    EXPECT_TRUE(message.startsWith(expectedStart)) << message.toStdString();
    if (c.scale == 1.0) {
        EXPECT_EQ(message, expectedStart + QStringLiteral("."));
    } else {
        EXPECT_TRUE(message.contains(QStringLiteral("scaled ×%1").arg(QLocale().toString(c.scale, 'g', 6)))) << message.toStdString();
        EXPECT_TRUE(message.contains(QStringLiteral("%1 times the size of the segment")
                                         .arg(c.scale < 1.0 ? QLocale().toString(static_cast<qlonglong>(std::llround(1.0 / c.scale)))
                                                            : QLocale().toString(1.0 / c.scale, 'g', 2))))
            << message.toStdString();
    }
    // Drawn at the thigh's size: the figure's bounds stay a figure's (a box 10 or 100 times too big would not).
    view->render();
    double b[6];
    ui::detail::SceneAccess::renderer(view->scene())->ComputeVisiblePropBounds(b);
    EXPECT_LT(b[3] - b[2], 2.5 * 170.0);
    EXPECT_LT(b[1] - b[0], 2.5 * 170.0);
}

INSTANTIATE_TEST_SUITE_P(GlUnits, GlBodyPartTest,
                         ::testing::Values(Case{"mm", 10.0, 0.1}, Case{"cm", 1.0, 1.0}, Case{"m", 0.01, 100.0}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
