// The timeline as a user drives it, with real mouse and key events: a click on the bar jumps to the
// clicked frame, Shift+drag selects a range, Home / End / PageUp / PageDown, typing a frame or a time;
// playback loops inside the selected range; the Playback menu's jumps; the empty state without a motion.

#include <cmath>
#include <set>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTest>
#include <QToolButton>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/app/ViewReactions.h"
#include "ui/document/Document.h"
#include "ui/document/Playback.h"
#include "ui/document/ViewState.h"
#include "ui/panels/FrameSlider.h"
#include "ui/panels/TimelineWidget.h"

using namespace kinema;

namespace {

/// A shown timeline over the demo gait (60 fps) or a file.
struct Shown {
    ui::Document doc;
    ui::ViewState state{&doc};
    ui::TimelineWidget timeline{&state};
    explicit Shown(std::unique_ptr<ui::DocumentContent> content) {
        doc.setContent(std::move(content));
        timeline.resize(1200, 40);
        timeline.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&timeline));
    }
    int frames() const { return doc.frameCount(); }
    ui::FrameSlider& bar() { return timeline.frameSlider(); }
    /// The groove's x span in the bar (the style's own geometry, not the bar's mapping).
    std::pair<int, int> groove() {
        QStyleOptionSlider opt;
        opt.initFrom(&bar());
        opt.orientation = Qt::Horizontal;
        opt.minimum = bar().minimum();
        opt.maximum = bar().maximum();
        const QRect g = bar().style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, &bar());
        return {g.left(), g.right()};
    }
    QPoint at(double fraction) {
        const auto [l, r] = groove();
        return {static_cast<int>(l + fraction * (r - l)), bar().height() / 2};
    }
    void click(QPoint p, Qt::KeyboardModifiers mods = Qt::NoModifier) {
        test::sendMouse(bar(), QEvent::MouseButtonPress, p, Qt::LeftButton, Qt::LeftButton, mods);
        test::sendMouse(bar(), QEvent::MouseButtonRelease, p, Qt::LeftButton, Qt::NoButton, mods);
    }
    /// Where the style draws the handle at `frame` (the user sees the handle move under the cursor).
    QRect handleAt(int frame) {
        QStyleOptionSlider opt;
        opt.initFrom(&bar());
        opt.orientation = Qt::Horizontal;
        opt.minimum = bar().minimum();
        opt.maximum = bar().maximum();
        opt.sliderPosition = opt.sliderValue = frame;
        return bar().style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, &bar());
    }
    /// True when the handle at `frame` is centred under `p`: within half the pixels of one frame and a
    /// pixel, or one of the frames that one pixel covers.
    bool under(int frame, QPoint p) {
        const auto [l, r] = groove();
        const double pixelsPerFrame = static_cast<double>(r - l) / std::max(1, frames() - 1);
        const int perPixel = static_cast<int>(1.0 / pixelsPerFrame) + 1;
        for (int f = frame - perPixel; f <= frame + perPixel; ++f)
            if (std::abs(handleAt(f).center().x() - p.x()) <= pixelsPerFrame / 2.0 + 1.0 &&
                (f == frame || pixelsPerFrame < 1.0))
                return true;
        return false;
    }
};

std::string text(const QString& s) { return s.toStdString(); }

}  // namespace

TEST(TimelineTest, AClickOnTheBarJumpsToTheClickedFrameAndADragScrubs) {
    Shown s(test::demoContent());
    ASSERT_GT(s.frames(), 200);
    s.click(s.at(0.75));
    // Before: a click paged 10 frames towards the cursor.
    EXPECT_GT(s.state.frame(), s.frames() / 2);
    EXPECT_TRUE(s.under(s.state.frame(), s.at(0.75))) << s.state.frame();
    s.click(s.at(0.25));
    EXPECT_LT(s.state.frame(), s.frames() / 2);
    EXPECT_TRUE(s.under(s.state.frame(), s.at(0.25))) << s.state.frame();
    s.click(s.at(1.0));
    EXPECT_EQ(s.state.frame(), s.frames() - 1);
    s.click(s.at(0.0));
    EXPECT_EQ(s.state.frame(), 0);
    // Press, drag, release: the frame follows the cursor.
    test::sendMouse(s.bar(), QEvent::MouseButtonPress, s.at(0.1), Qt::LeftButton, Qt::LeftButton);
    test::sendMouse(s.bar(), QEvent::MouseMove, s.at(0.5), Qt::NoButton, Qt::LeftButton);
    EXPECT_TRUE(s.under(s.state.frame(), s.at(0.5))) << s.state.frame();
    test::sendMouse(s.bar(), QEvent::MouseMove, s.at(0.6), Qt::NoButton, Qt::LeftButton);
    test::sendMouse(s.bar(), QEvent::MouseButtonRelease, s.at(0.6), Qt::LeftButton, Qt::NoButton);
    EXPECT_TRUE(s.under(s.state.frame(), s.at(0.6))) << s.state.frame();
    EXPECT_TRUE(s.state.range().isEmpty());  // no Shift: no range
}

TEST(TimelineTest, ShiftDragSelectsARangeAndShiftClickExtendsFromTheFrame) {
    Shown s(test::demoContent());
    QSignalSpy ranges(&s.state, &ui::ViewState::rangeChanged);
    test::sendMouse(s.bar(), QEvent::MouseButtonPress, s.at(0.2), Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
    test::sendMouse(s.bar(), QEvent::MouseMove, s.at(0.3), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
    test::sendMouse(s.bar(), QEvent::MouseMove, s.at(0.4), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
    test::sendMouse(s.bar(), QEvent::MouseButtonRelease, s.at(0.4), Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
    const ui::FrameRange r = s.state.selectedRange();
    ASSERT_FALSE(r.isEmpty());
    EXPECT_TRUE(s.under(r.first, s.at(0.2))) << r.first;
    EXPECT_TRUE(s.under(r.last, s.at(0.4))) << r.last;
    EXPECT_EQ(s.state.frame(), r.last);  // the pose at the end dragged
    EXPECT_EQ(ranges.count(), 2);  // one change for each move onto another frame
    auto* label = s.timeline.findChild<QLabel*>(QStringLiteral("rangeLabel"));
    ASSERT_NE(label, nullptr);
    EXPECT_EQ(text(label->text()), text(s.timeline.rangeText()));
    EXPECT_TRUE(label->text().startsWith(QStringLiteral("range %1–%2 (").arg(r.first + 1).arg(r.last + 1)))
        << text(label->text());

    // Shift+click: from the current frame to the clicked one.
    s.state.setFrame(10);
    s.click(s.at(0.9), Qt::ShiftModifier);
    EXPECT_EQ(s.state.range().first, 10);
    EXPECT_TRUE(s.under(s.state.range().last, s.at(0.9))) << s.state.range().last;
    // In / Out at the frame, then Clear.
    s.state.setFrame(30);
    QTest::mouseClick(s.timeline.findChild<QToolButton*>(QStringLiteral("rangeIn")), Qt::LeftButton);
    EXPECT_EQ(s.state.range().first, 30);
    s.state.setFrame(45);
    QTest::mouseClick(s.timeline.findChild<QToolButton*>(QStringLiteral("rangeOut")), Qt::LeftButton);
    EXPECT_EQ(s.state.range(), (ui::FrameRange{30, 45}));
    EXPECT_EQ(text(s.timeline.rangeText()), text(QStringLiteral("range 31–46 (%1 s)").arg(QLocale().toString(16.0 / 60.0, 'f', 2))));
    QTest::mouseClick(s.timeline.findChild<QToolButton*>(QStringLiteral("clearRange")), Qt::LeftButton);
    EXPECT_TRUE(s.state.range().isEmpty());
    EXPECT_EQ(text(s.timeline.rangeText()), "no range");
}

TEST(TimelineTest, HomeEndAndPageKeysMoveToTheEndsAndBySecond) {
    // A 100 fps capture and the 60 fps demo: PageUp / PageDown move one second's frames of each.
    for (const bool demo : {true, false}) {
        Shown s(demo ? test::demoContent()
                     : test::loadedContent(QString::fromStdString(
                           (test::sharedDataDir() / "bvh" / "rokoko_jesse_dance_100fps.bvh").string())));
        const int perSecond = static_cast<int>(std::lround(1.0 / s.doc.frameTimeSeconds()));
        EXPECT_EQ(perSecond, demo ? 60 : 100);
        ASSERT_GT(s.frames(), 2 * perSecond + 1);
        s.bar().setFocus();
        QTest::keyClick(&s.bar(), Qt::Key_End);
        EXPECT_EQ(s.state.frame(), s.frames() - 1);
        QTest::keyClick(&s.bar(), Qt::Key_Home);
        EXPECT_EQ(s.state.frame(), 0);
        QTest::keyClick(&s.bar(), Qt::Key_PageDown);
        EXPECT_EQ(s.state.frame(), perSecond);
        QTest::keyClick(&s.bar(), Qt::Key_PageDown);
        EXPECT_EQ(s.state.frame(), 2 * perSecond);
        QTest::keyClick(&s.bar(), Qt::Key_PageUp);
        EXPECT_EQ(s.state.frame(), perSecond);
        QTest::keyClick(&s.bar(), Qt::Key_Right);
        EXPECT_EQ(s.state.frame(), perSecond + 1);
        QTest::keyClick(&s.bar(), Qt::Key_PageUp);
        QTest::keyClick(&s.bar(), Qt::Key_PageUp);
        EXPECT_EQ(s.state.frame(), 0);  // clamped
    }
}

TEST(TimelineTest, TypingAFrameOrATimeGoesThere) {
    Shown s(test::demoContent());
    QSpinBox& frame = s.timeline.frameField();
    frame.setFocus();
    frame.selectAll();
    QTest::keyClicks(&frame, QStringLiteral("120"));
    EXPECT_EQ(s.state.frame(), 0);  // not while typing (no jump to frame 1, then 12)
    QTest::keyClick(&frame, Qt::Key_Return);
    EXPECT_EQ(s.state.frame(), 119);  // frame numbers are 1-based
    EXPECT_TRUE(s.timeline.frameText().startsWith(QStringLiteral("frame 120 / ")));

    QDoubleSpinBox& time = s.timeline.timeField();
    EXPECT_NEAR(time.value(), 119.0 / 60.0, 1e-3);  // the time field follows
    time.setFocus();
    time.selectAll();
    QTest::keyClicks(&time, QLocale().toString(1.5));
    QTest::keyClick(&time, Qt::Key_Return);
    EXPECT_EQ(s.state.frame(), 90);  // 1.5 s at 60 fps: frame 91, at 1.500 s
    EXPECT_EQ(frame.value(), 91);
    // Beyond the end: the last frame.
    frame.setFocus();
    frame.selectAll();
    QTest::keyClicks(&frame, QString::number(s.frames()));
    QTest::keyClick(&frame, Qt::Key_Return);
    EXPECT_EQ(s.state.frame(), s.frames() - 1);
}

TEST(TimelineTest, PlaybackLoopsInsideTheSelectedRange) {
    Shown s(test::demoContent());
    ui::Playback playback(&s.state);
    s.state.setSelectedRange({50, 70});
    s.state.setSpeed(ui::ViewState::kMaxSpeed);
    s.state.setLoop(true);
    s.state.setFrame(200);  // outside the range: playing starts at its first frame
    std::set<int> seen;
    int wraps = 0, previous = -1;
    QObject::connect(&s.state, &ui::ViewState::frameChanged, [&](int f) {
        seen.insert(f);
        if (f < previous) ++wraps;
        previous = f;
    });
    s.state.setPlaying(true);
    EXPECT_EQ(s.state.frame(), 50);
    ASSERT_TRUE(test::waitUntil([&] { return wraps >= 2; }, 10000));
    s.state.setPlaying(false);
    EXPECT_GE(*seen.begin(), 50);
    EXPECT_LE(*seen.rbegin(), 70);
    EXPECT_GT(seen.size(), 3u);
    // Without loop: it stops at the range's last frame.
    s.state.setLoop(false);
    s.state.setFrame(60);
    s.state.setPlaying(true);
    ASSERT_TRUE(test::waitUntil([&] { return !s.state.isPlaying(); }, 10000));
    EXPECT_EQ(s.state.frame(), 70);
}

TEST(TimelineTest, WithoutAMotionItSaysSoAndIsDisabled) {
    ui::Document doc;
    ui::ViewState state(&doc);
    ui::TimelineWidget timeline(&state);
    EXPECT_EQ(text(timeline.frameText()), "no motion open");  // not "frame 1 / 0"
    EXPECT_FALSE(timeline.slider().isEnabled());
    EXPECT_FALSE(timeline.frameField().isEnabled());
    EXPECT_EQ(text(timeline.frameField().text()), "no motion");
    EXPECT_FALSE(timeline.playButton().isEnabled());
    doc.setContent(test::demoContent());
    EXPECT_TRUE(timeline.slider().isEnabled());
    EXPECT_EQ(timeline.frameField().value(), 1);
    EXPECT_TRUE(timeline.frameText().startsWith(QStringLiteral("frame 1 / %1").arg(doc.frameCount())));
}

TEST(TimelineTest, ThePlaybackMenuGoesToTheEndsAndBySecond) {
    ui::Document doc;
    ui::ViewState state(&doc);
    QMenu menu;
    ui::populatePlaybackMenu(menu, state);
    auto* start = menu.findChild<QAction*>(QStringLiteral("playbackGoToStart"));
    auto* end = menu.findChild<QAction*>(QStringLiteral("playbackGoToEnd"));
    auto* back = menu.findChild<QAction*>(QStringLiteral("playbackSecondBack"));
    auto* forward = menu.findChild<QAction*>(QStringLiteral("playbackSecondForward"));
    ASSERT_TRUE(start && end && back && forward);
    EXPECT_FALSE(end->isEnabled());  // nothing open
    doc.setContent(test::demoContent());
    EXPECT_EQ(start->shortcut(), QKeySequence(Qt::Key_Home));
    EXPECT_EQ(end->shortcut(), QKeySequence(Qt::Key_End));
    EXPECT_EQ(back->shortcut(), QKeySequence(Qt::Key_PageUp));
    EXPECT_EQ(forward->shortcut(), QKeySequence(Qt::Key_PageDown));
    EXPECT_FALSE(start->isEnabled());
    EXPECT_FALSE(back->isEnabled());
    forward->trigger();
    EXPECT_EQ(state.frame(), state.framesPerSecond());
    end->trigger();
    EXPECT_EQ(state.frame(), doc.frameCount() - 1);
    EXPECT_FALSE(end->isEnabled());
    back->trigger();
    EXPECT_EQ(state.frame(), doc.frameCount() - 1 - state.framesPerSecond());
    start->trigger();
    EXPECT_EQ(state.frame(), 0);
}

// Home is also the chart's Frame all (a shortcut of the chart while it has the focus): there the Playback
// menu's Go to start stands aside, else both would be ambiguous and neither would run.
TEST(TimelineTest, GoToStartStandsAsideWhereTheFocusedWidgetHasItsOwnHome) {
    ui::Document doc;
    ui::ViewState state(&doc);
    QWidget window;
    QMenu menu;
    ui::populatePlaybackMenu(menu, state);
    window.addActions(menu.actions());
    auto* own = new QWidget(&window);
    own->setFocusPolicy(Qt::StrongFocus);
    auto* frameAll = new QAction(QStringLiteral("Frame all"), own);
    frameAll->setShortcut(QKeySequence(Qt::Key_Home));
    frameAll->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    own->addAction(frameAll);
    int framedAll = 0;
    QObject::connect(frameAll, &QAction::triggered, [&] { ++framedAll; });
    auto* other = new QWidget(&window);
    other->setFocusPolicy(Qt::StrongFocus);
    other->move(0, 50);
    window.resize(200, 100);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    doc.setContent(test::demoContent());
    state.setFrame(50);
    auto* start = menu.findChild<QAction*>(QStringLiteral("playbackGoToStart"));
    other->setFocus();
    QTest::keyClick(other, Qt::Key_Home);
    EXPECT_EQ(state.frame(), 0);  // the window's Home
    state.setFrame(50);
    own->setFocus();
    EXPECT_FALSE(start->isEnabled());
    QTest::keyClick(own, Qt::Key_Home);
    EXPECT_EQ(framedAll, 1);  // the focused widget's own Home, not ambiguous
    EXPECT_EQ(state.frame(), 50);
    other->setFocus();
    EXPECT_TRUE(start->isEnabled());
}
