// Images of the 3D figure (ui/report/ImageExport.h) through `kinema snapshot` and `kinema animate` run
// in-process, read back with OpenImageIO: the requested size, not blank (the figure's pixels differ from the
// background, in many colours), the metadata, a GIF's frame count, a PNG sequence, lines and text scaled at
// high resolution; bad input (unwritable output, bad frame, range, size, cycle) exits 1 or 2 with a message
// naming it and leaves no file; a file without legs still draws its figure; a cancelled export leaves
// nothing. Gl*: VTK draws the figure (run under xvfb-run).

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <QTimer>

#include "UiTestSupport.h"
#include "app/render/RenderCommands.h"
#include "app/render/RenderSession.h"
#include "core/Error.h"
#include "core/Version.h"
#include "support/CliRun.h"
#include "support/SmallBvh.h"
#include "support/TestData.h"
#include "ui/app/MainWindow.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewState.h"
#include "ui/report/ImageExport.h"

namespace {

namespace fs = std::filesystem;
using kinema::test::runKinema;

const std::vector<kinema::cli::Registrar> kDrawing{&kinema::cli::addRenderCommands};

kinema::test::CliRun kinemaRun(const std::vector<std::string>& args) {
    return runKinema(args, kDrawing);
}

/// An image file as OpenImageIO reads it: its first subimage's pixels (RGB) and attributes.
struct Picture {
    std::string format, software, description;
    int width = 0, height = 0, channels = 0, subimages = 0;
    std::vector<std::uint8_t> rgb;
    const std::uint8_t* at(int x, int y) const { return &rgb[static_cast<std::size_t>((y * width + x) * 3)]; }
};

Picture readPicture(const fs::path& path) {
    Picture p;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        ADD_FAILURE() << "cannot read " << path << ": " << OIIO::geterror();
        return p;
    }
    const OIIO::ImageSpec& spec = in->spec();
    p.format = in->format_name();
    p.width = spec.width;
    p.height = spec.height;
    p.channels = spec.nchannels;
    p.software = spec.get_string_attribute("Software");
    p.description = spec.get_string_attribute("ImageDescription");
    p.rgb.resize(static_cast<std::size_t>(p.width) * p.height * 3);
    EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, p.rgb.data())) << in->geterror();
    while (in->seek_subimage(p.subimages, 0)) ++p.subimages;
    return p;
}

int distinctColours(const Picture& p) {
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i + 2 < p.rgb.size(); i += 3)
        colours.insert(static_cast<std::uint32_t>(p.rgb[i] << 16 | p.rgb[i + 1] << 8 | p.rgb[i + 2]));
    return static_cast<int>(colours.size());
}

/// The share of pixels in the upper 80 % of the image (above the floor, clear of the legend's corner: the
/// right two thirds) that differ from the background (the upper-right corner's colour): the figure.
double figureShare(const Picture& p) {
    const std::uint8_t* bg = p.at(p.width - 1, 0);
    int differing = 0, all = 0;
    for (int y = 0; y < p.height * 8 / 10; ++y)
        for (int x = p.width / 3; x < p.width; ++x, ++all) {
            const std::uint8_t* c = p.at(x, y);
            if (std::abs(c[0] - bg[0]) + std::abs(c[1] - bg[1]) + std::abs(c[2] - bg[2]) > 30) ++differing;
        }
    return static_cast<double>(differing) / all;
}

/// Whether some pixel is near `rgb` (within 40 per channel sum): a joint drawn in that state's colour.
bool hasColourNear(const Picture& p, int r, int g, int b) {
    for (std::size_t i = 0; i + 2 < p.rgb.size(); i += 3)
        if (std::abs(p.rgb[i] - r) + std::abs(p.rgb[i + 1] - g) + std::abs(p.rgb[i + 2] - b) < 40)
            return true;
    return false;
}

std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// A trunk and two arms, no legs (tests/support/SmallBvh.h).
fs::path armsOnlyFile(const fs::path& dir) {
    const fs::path path = dir / "arms.bvh";
    std::ofstream(path) << kinema::test::kArmsOnlyBvh;
    return path;
}

}  // namespace

TEST(GlImageExport, SnapshotPngHasTheRequestedSizeTheFigureAndTheMetadata) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.Snapshot");
    const fs::path png = dir / "walk.png";
    const auto run =
        kinemaRun({"snapshot", "demo:normal", "--frame", "30", "--size", "800x450", "-o", png.string()});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find("wrote " + png.string() + ": 800x450"), std::string::npos) << run.out;
    const Picture p = readPicture(png);
    EXPECT_EQ(p.format, "png");
    EXPECT_EQ(p.width, 800);
    EXPECT_EQ(p.height, 450);
    EXPECT_EQ(p.channels, 3);
    EXPECT_GT(distinctColours(p), 200) << "shaded surfaces, not a flat image";
    EXPECT_GT(figureShare(p), 0.02);
    // The joints within the norm are drawn in their state's colour (sky blue, RangeStateStyle).
    EXPECT_TRUE(hasColourNear(p, 0x56, 0xB4, 0xE9));
    EXPECT_EQ(p.software, std::string("Kinema ") + kinema::core::kVersion);
    EXPECT_NE(p.description.find("Demo: Normal walking"), std::string::npos) << p.description;
    EXPECT_NE(p.description.find("frame 30 (0-based)"), std::string::npos) << p.description;
    EXPECT_NE(p.description.find("surfaces, side view"), std::string::npos) << p.description;
    EXPECT_EQ(entries(dir), std::vector<std::string>{"walk.png"});
}

TEST(GlImageExport, ViewsModelsAndFormatsFollowTheOptions) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.Options");
    const auto front = kinemaRun({"snapshot", "demo:normal", "--frame", "30", "--view", "front", "--model",
                                  "lines", "--size", "640x360", "-o", (dir / "front.JPG").string()});
    ASSERT_EQ(front.code, 0) << front.err;
    const auto top = kinemaRun({"snapshot", "demo:normal", "--time", "0.5", "--view", "top", "--model",
                                "mesh", "--size", "640x360", "-o", (dir / "top.tiff").string()});
    ASSERT_EQ(top.code, 0) << top.err;
    const Picture f = readPicture(dir / "front.JPG");
    const Picture t = readPicture(dir / "top.tiff");
    EXPECT_EQ(f.format, "jpeg");
    EXPECT_EQ(t.format, "tiff");
    EXPECT_NE(f.description.find("lines, front view"), std::string::npos) << f.description;
    EXPECT_NE(t.description.find("frame 30 (0-based)"), std::string::npos)
        << "0.5 s at 60 fps: " << t.description;
    EXPECT_NE(t.description.find("mesh, top view"), std::string::npos) << t.description;
    EXPECT_EQ(t.software, f.software);
    EXPECT_GT(figureShare(f), 0.005);
    EXPECT_GT(figureShare(t), 0.005);
    EXPECT_NE(f.rgb, t.rgb);
}

TEST(GlImageExport, LinesAndTextGrowWithTheImage) {
    // The stick figure's lines are drawn in pixels: scaled with the image, the figure covers the same share
    // of a 1920x1080 image as of a 960x540 one (unscaled it would cover about half of it).
    const fs::path dir = kinema::test::scratchDir("GlImageExport.Scale");
    for (const char* size : {"960x540", "1920x1080"}) {
        const auto run = kinemaRun({"snapshot", "demo:normal", "--frame", "30", "--model", "lines", "--size",
                                    size, "-o", (dir / (std::string(size) + ".png")).string()});
        ASSERT_EQ(run.code, 0) << run.err;
    }
    const double small = figureShare(readPicture(dir / "960x540.png"));
    const double large = figureShare(readPicture(dir / "1920x1080.png"));
    EXPECT_GT(small, 0.01);
    EXPECT_NEAR(large / small, 1.0, 0.25) << small << " " << large;
}

TEST(GlImageExport, SnapshotAt4KIsTheSameFigureSharper) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.4K");
    const auto run = kinemaRun(
        {"snapshot", "demo:normal", "--frame", "30", "--size", "3840x2160", "-o", (dir / "4k.png").string()});
    ASSERT_EQ(run.code, 0) << run.err;
    const Picture p = readPicture(dir / "4k.png");
    EXPECT_EQ(p.width, 3840);
    EXPECT_EQ(p.height, 2160);
    EXPECT_GT(figureShare(p), 0.02);
}

TEST(GlImageExport, GifHasTheRequestedFrameCount) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.Gif");
    const fs::path gif = dir / "walk.gif";
    // Frames 0-59 of the 60 fps demo (0.983 s) at 10 fps: 0, 0.1, ... 0.9 s, ten frames.
    const auto run = kinemaRun({"animate", "demo:normal", "--range", "0:60", "--fps", "10", "--size",
                                "320x180", "-o", gif.string()});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find("10 frames of 320x180 at 10 fps"), std::string::npos) << run.out;
    const Picture p = readPicture(gif);
    EXPECT_EQ(p.format, "gif");
    EXPECT_EQ(p.subimages, 10);
    EXPECT_NE(p.description.find("Demo: Normal walking, frames 0-54 (0-based"), std::string::npos)
        << p.description;
    EXPECT_NE(p.description.find("10 frames at 10 fps, surfaces, side view"), std::string::npos)
        << p.description;
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 180);
    EXPECT_GT(figureShare(p), 0.02);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"walk.gif"});
}

TEST(GlImageExport, OneGaitCycleLoops) {
    const kinema::cli::RenderSession session;
    auto loaded = kinema::cli::loadMotion("demo:normal", "", true);
    const kinema::core::GaitCycle cycle = kinema::ui::gaitCycle(*loaded.gait, kinema::core::Side::Right, 1);
    kinema::ui::AnimationRequest request;
    request.path = QStringLiteral("cycle.gif");
    request.cycle = cycle;
    const kinema::ui::AnimationPlan plan = kinema::ui::planAnimation(*loaded.document, request);
    // 15 fps by default: a frame every 7/100 s over the cycle, its last frame (the next strike) left out.
    EXPECT_DOUBLE_EQ(plan.frameSeconds, 0.07);
    const double seconds = (cycle.end - cycle.start) * loaded.document->frameTimeSeconds();
    EXPECT_EQ(static_cast<long>(plan.frames.size()), std::lround(seconds / 0.07));
    EXPECT_EQ(plan.frames.front(), static_cast<int>(std::lround(cycle.start)));
    EXPECT_LT(plan.frames.back(), cycle.end);

    const fs::path dir = kinema::test::scratchDir("GlImageExport.Cycle");
    const auto run = kinemaRun(
        {"animate", "demo:normal", "--cycle", "right", "--size", "320x180", "-o", (dir / "c.gif").string()});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_EQ(readPicture(dir / "c.gif").subimages, static_cast<int>(plan.frames.size()));
    const auto second =
        kinemaRun({"animate", "demo:normal", "--cycle", "left:99", "-o", (dir / "d.gif").string()});
    EXPECT_EQ(second.code, 1);
    EXPECT_NE(second.err.find("left gait cycle 99: there are"), std::string::npos) << second.err;
    EXPECT_FALSE(fs::exists(dir / "d.gif"));
}

TEST(GlImageExport, PngSequenceWritesOneNumberedFilePerFrame) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.Sequence");
    const auto run = kinemaRun(
        {"animate", "demo:normal", "--range", "10:15", "--size", "320x180", "-o", (dir / "f.png").string()});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"f-0001.png", "f-0002.png", "f-0003.png", "f-0004.png",
                                                      "f-0005.png"}));
    const Picture last = readPicture(dir / "f-0005.png");
    EXPECT_EQ(last.width, 320);
    EXPECT_NE(last.description.find("frame 14 (0-based)"), std::string::npos) << last.description;
    EXPECT_NE(readPicture(dir / "f-0001.png").rgb, last.rgb) << "the figure moves";
}

TEST(GlImageExport, UnwritableOutputExitsOneWithTheNameAndLeavesNothing) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.Unwritable");
    std::ofstream(dir / "blocker") << "a file, not a folder";
    for (const fs::path& target : {dir / "blocker" / "x.png", dir / "missing" / "x.png"}) {
        const auto snap = kinemaRun({"snapshot", "demo:normal", "-o", target.string()});
        EXPECT_EQ(snap.code, 1) << target;
        EXPECT_NE(snap.err.find("cannot write " + target.string()), std::string::npos) << snap.err;
        const fs::path gif = target.parent_path() / "x.gif";
        const auto anim = kinemaRun({"animate", "demo:normal", "--range", "0:3", "-o", gif.string()});
        EXPECT_EQ(anim.code, 1);
        EXPECT_NE(anim.err.find("cannot write " + gif.string()), std::string::npos) << anim.err;
    }
    // /proc takes no new file, even from root: the write itself fails.
    const auto proc =
        kinemaRun({"snapshot", "demo:normal", "--size", "64x64", "-o", "/proc/kinema-snapshot-test.png"});
    EXPECT_EQ(proc.code, 1);
    EXPECT_NE(proc.err.find("/proc/kinema-snapshot-test.png"), std::string::npos) << proc.err;
    EXPECT_FALSE(fs::exists("/proc/kinema-snapshot-test.png"));
    EXPECT_EQ(entries(dir), std::vector<std::string>{"blocker"});
}

TEST(GlImageExport, BadFrameRangeSizeOrCycleNamesTheValue) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.BadInput");
    const std::string png = (dir / "x.png").string(), gif = (dir / "x.gif").string();
    struct Case {
        std::vector<std::string> args;
        int code;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"snapshot", "demo:normal", "--frame", "9999", "-o", png},
         1,
         "--frame 9999: outside the 264 frames"},
        {{"snapshot", "demo:normal", "--time", "99", "-o", png}, 1, "--time 99: outside the motion"},
        {{"snapshot", "demo:normal", "--size", "big", "-o", png}, 2, "\"big\" is not a size WIDTHxHEIGHT"},
        {{"snapshot", "demo:normal", "--size", "9000x100", "-o", png}, 1, "--size: size 9000x100 is outside"},
        {{"snapshot", "demo:normal", "--view", "back", "-o", png}, 2, "back"},
        {{"snapshot", "demo:normal", "-o", (dir / "x.bmp").string()},
         1,
         "unsupported extension .bmp (images: .png, .jpg"},
        {{"snapshot", (dir / "missing.bvh").string(), "-o", png}, 1, "missing.bvh: no such file"},
        {{"animate", "demo:normal", "--range", "50:10", "-o", gif},
         1,
         "--range 50:10: outside the 264 frames"},
        {{"animate", "demo:normal", "--range", "0:9999", "-o", gif}, 1, "--range 0:9999"},
        {{"animate", "demo:normal", "--range", "a:b", "-o", gif}, 1, "--range \"a:b\": not a frame range"},
        {{"animate", "demo:normal", "--cycle", "middle", "-o", gif}, 1, "--cycle \"middle\""},
        {{"animate", "demo:normal", "--fps", "70", "-o", gif}, 1, "frame rate 70: a GIF plays at most 50"},
        {{"animate", "demo:normal", "-o", (dir / "x.mp4").string()},
         1,
         "x.mp4: an animation is written as .gif"},
        {{"animate", "demo:normal", "--range", "0:10", "--cycle", "left", "-o", gif}, 2, "excludes"},
    };
    for (const Case& c : cases) {
        const auto run = kinemaRun(c.args);
        EXPECT_EQ(run.code, c.code) << c.args[2] << " " << c.args[3] << ": " << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
    }
    EXPECT_TRUE(entries(dir).empty());
}

TEST(GlImageExport, AFileWithoutLegsStillDrawsItsFigure) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.NoLegs");
    const fs::path arms = armsOnlyFile(dir);
    const auto run = kinemaRun({"snapshot", arms.string(), "--frame", "1", "--view", "front", "--size",
                                "480x270", "-o", (dir / "arms.png").string()});
    ASSERT_EQ(run.code, 0) << run.err;
    EXPECT_GT(figureShare(readPicture(dir / "arms.png")), 0.003);
    // Without any clinical joint there is no analysis: the figure all the same, every joint not analysed.
    std::ofstream(dir / "small.bvh") << kinema::test::kSmallBvh;
    const auto small = kinemaRun(
        {"snapshot", (dir / "small.bvh").string(), "--size", "480x270", "-o", (dir / "small.png").string()});
    ASSERT_EQ(small.code, 0) << small.err;
    EXPECT_NE(small.err.find("warning: "), std::string::npos) << small.err;
    EXPECT_NE(small.err.find("not analysed"), std::string::npos) << small.err;
    EXPECT_TRUE(fs::exists(dir / "small.png"));
    // What is really impossible says why: one gait cycle of arms, the table of a motion without analysis.
    const auto cycle =
        kinemaRun({"animate", arms.string(), "--cycle", "left", "-o", (dir / "c.gif").string()});
    EXPECT_EQ(cycle.code, 1);
    EXPECT_NE(cycle.err.find("gait cycle"), std::string::npos) << cycle.err;
    const auto table = kinemaRun(
        {"snapshot", (dir / "small.bvh").string(), "--what", "table", "-o", (dir / "t.png").string()});
    EXPECT_EQ(table.code, 1);
    EXPECT_NE(table.err.find("no deviation table"), std::string::npos) << table.err;
    EXPECT_FALSE(fs::exists(dir / "c.gif"));
    EXPECT_FALSE(fs::exists(dir / "t.png"));
}

TEST(GlImageExport, ACancelledExportLeavesNoFile) {
    const kinema::cli::RenderSession session;
    auto loaded = kinema::cli::loadMotion("demo:normal", "", true);
    const fs::path dir = kinema::test::scratchDir("GlImageExport.Cancel");
    for (const char* name : {"walk.gif", "walk.png"}) {
        kinema::ui::AnimationRequest request;
        request.path = QString::fromStdString((dir / name).string());
        request.size = QSize(160, 90);
        request.range = {0, 20};
        const int frames =
            static_cast<int>(kinema::ui::planAnimation(*loaded.document, request).frames.size());
        ASSERT_GT(frames, 4) << name;
        int calls = 0, last = 0;
        EXPECT_THROW(kinema::ui::exportAnimation(*loaded.document, loaded.gait.get(), request,
                                                 [&, frames](int done, int total) {
                                                     ++calls;
                                                     EXPECT_EQ(total, frames);
                                                     EXPECT_GE(done, last) << "progress only grows";
                                                     last = done;
                                                     return done < 4;  // Cancel after the fourth frame
                                                 }),
                     kinema::CancelledError)
            << name;
        // A PNG sequence reports each frame written; a GIF the frames encoded (other threads encode them).
        if (std::string(name) == "walk.png") {
            EXPECT_EQ(calls, 5);
        }
        EXPECT_GE(last, 4) << name;
        EXPECT_TRUE(entries(dir).empty()) << name << ": " << ::testing::PrintToString(entries(dir));
    }
}

TEST(GlImageExport, WithoutADisplayTheFigureIsRefusedTheChartIsNot) {
    const fs::path dir = kinema::test::scratchDir("GlImageExport.NoDisplay");
    const QByteArray display = qgetenv("DISPLAY");
    qunsetenv("DISPLAY");
    const auto snap = kinemaRun({"snapshot", "demo:normal", "-o", (dir / "x.png").string()});
    const auto anim = kinemaRun({"animate", "demo:normal", "-o", (dir / "x.gif").string()});
    const auto chart = kinemaRun({"snapshot", "demo:normal", "--what", "chart", "--size", "640x360", "-o",
                                  (dir / "chart.png").string()});
    const auto help = kinemaRun({"snapshot", "--help"});
    qputenv("DISPLAY", display);
    EXPECT_EQ(snap.code, 1);
    EXPECT_NE(snap.err.find("no display to draw the 3D figure with"), std::string::npos) << snap.err;
    EXPECT_EQ(anim.code, 1);
    EXPECT_NE(anim.err.find("xvfb"), std::string::npos) << anim.err;
    EXPECT_EQ(chart.code, 0) << chart.err;
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("--size"), std::string::npos);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"chart.png"});
}

TEST(GlImageExport, WithoutADisplayTheProgramDrawsOnAnXvfbOfItsOwn) {
    // As a program, with no DISPLAY: main() runs the command again under xvfb-run (when on the PATH) or
    // refuses the figure with the message and exit 1 (when not).
    const fs::path dir = kinema::test::scratchDir("GlImageExport.OwnXvfb");
    const auto snapshot = [&](const fs::path& png, const QString& path) {
        const kinema::test::ProgramRun run = kinema::test::runWithoutDisplay(
            {QStringLiteral("snapshot"), QStringLiteral("demo:normal"), QStringLiteral("--size"), QStringLiteral("320x180"),
             QStringLiteral("-o"), QString::fromStdString(png.string())},
            path);
        return std::pair{run.code, run.err};
    };
    const auto [own, ownErr] = snapshot(dir / "own.png", qEnvironmentVariable("PATH"));
    EXPECT_EQ(own, 0) << ownErr.toStdString();
    EXPECT_EQ(readPicture(dir / "own.png").width, 320);
    const auto [none, noneErr] = snapshot(dir / "none.png", QStringLiteral("/nonexistent"));
    EXPECT_EQ(none, 1);
    EXPECT_TRUE(noneErr.contains(QStringLiteral("no xvfb-run to start one"))) << noneErr.toStdString();
    EXPECT_FALSE(fs::exists(dir / "none.png"));
}

// File ▸ Export image… and Export frames / animation… in the program, driven through their dialogs.

namespace {

/// The main window on the normal demo, analysed, its gait cycles found, paused.
struct DemoWindow {
    kinema::ui::MainWindow w;
    DemoWindow() {
        w.resize(1280, 860);
        w.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
        w.openDemo();
        EXPECT_TRUE(kinema::test::waitUntil([&] { return !w.isBusy() && w.gaitModel().analysis(); }, 60000));
        w.viewState().setPlaying(false);
    }
    QAction* action(const char* name) { return w.findChild<QAction*>(QString::fromLatin1(name)); }
};

/// Once the dialog named `name` is open, `fill` sets its fields; then its Export button is pressed.
void whenDialogOpens(const char* name, std::function<void(QDialog&)> fill) {
    auto* timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, name, fill] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        if (!dialog || dialog->objectName() != QLatin1String(name)) return;
        timer->stop();
        timer->deleteLater();
        fill(*dialog);
        dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    timer->start();
}

void choose(QDialog& dialog, const char* combo, const QString& startingWith) {
    auto* box = dialog.findChild<QComboBox*>(QString::fromLatin1(combo));
    ASSERT_TRUE(box) << combo;
    const int index = box->findText(startingWith, Qt::MatchStartsWith);
    ASSERT_GE(index, 0) << startingWith.toStdString();
    box->setCurrentIndex(index);
}

void setSize(QDialog& dialog, int width, int height) {
    choose(dialog, "exportSize", QStringLiteral("Other size"));
    dialog.findChild<QSpinBox*>(QStringLiteral("exportWidth"))->setValue(width);
    dialog.findChild<QSpinBox*>(QStringLiteral("exportHeight"))->setValue(height);
}

}  // namespace

TEST(GlImageExport, TheFileMenuHasTheExportsAfterTheSaveEntries) {
    DemoWindow win;
    QAction* image = win.action("exportImage");
    QAction* animation = win.action("exportAnimation");
    ASSERT_TRUE(image && animation);
    EXPECT_TRUE(image->isEnabled());
    EXPECT_TRUE(animation->isEnabled());
    const QList<QAction*> file = win.w.menuBar()->actions().front()->menu()->actions();
    const int save = static_cast<int>(file.indexOf(win.action("saveGaitSet")));
    EXPECT_GT(file.indexOf(image), save);
    EXPECT_EQ(file.indexOf(animation), file.indexOf(image) + 1);
    EXPECT_TRUE(file.back()->text().contains(QStringLiteral("Quit")));
}

TEST(GlImageExport, ExportImageWritesTheViewAtTheChosenSize) {
    DemoWindow win;
    win.w.viewState().setFrame(30);
    const fs::path dir = kinema::test::scratchDir("GlImageExport.ImageDialog");
    const QString png = QString::fromStdString((dir / "view.png").string());
    whenDialogOpens("exportImageDialog", [&](QDialog& d) {
        d.grab().save(QString::fromStdString(
            (kinema::test::sharedOutputDir("ui-screenshots") / "export-image-dialog.png").string()));
        choose(d, "exportSize", QStringLiteral("Full HD"));
        d.findChild<QLineEdit*>(QStringLiteral("exportPath"))->setText(png);
    });
    win.action("exportImage")->trigger();
    const Picture p = readPicture(png.toStdString());
    EXPECT_EQ(p.width, 1920);
    EXPECT_EQ(p.height, 1080);
    EXPECT_GT(figureShare(p), 0.02);
    EXPECT_NE(p.description.find("frame 30 (0-based)"), std::string::npos) << p.description;
    // The table too, at its own size; the dialog remembers the size.
    const QString table = QString::fromStdString((dir / "table.jpg").string());
    whenDialogOpens("exportImageDialog", [&](QDialog& d) {
        choose(d, "exportWhat", QStringLiteral("Deviation table"));
        setSize(d, 1000, 600);
        d.findChild<QLineEdit*>(QStringLiteral("exportPath"))->setText(table);
    });
    win.action("exportImage")->trigger();
    const Picture t = readPicture(table.toStdString());
    EXPECT_EQ(t.format, "jpeg");
    EXPECT_EQ(t.width, 1000);
    EXPECT_NE(t.description.find("deviation table against"), std::string::npos) << t.description;
}

TEST(GlImageExport, ExportAnimationWritesOneGaitCycleAsAGif) {
    DemoWindow win;
    const fs::path dir = kinema::test::scratchDir("GlImageExport.AnimationDialog");
    const QString gif = QString::fromStdString((dir / "cycle.gif").string());
    whenDialogOpens("exportAnimationDialog", [&](QDialog& d) {
        d.grab().save(QString::fromStdString(
            (kinema::test::sharedOutputDir("ui-screenshots") / "export-animation-dialog.png").string()));
        choose(d, "exportFrames", QStringLiteral("Gait cycle: right 1"));
        setSize(d, 240, 135);
        d.findChild<QLineEdit*>(QStringLiteral("exportPath"))->setText(gif);
    });
    win.action("exportAnimation")->trigger();
    kinema::ui::AnimationRequest request;
    request.path = gif;
    request.cycle = kinema::ui::gaitCycle(win.w.gaitModel(), kinema::core::Side::Right, 1);
    const auto plan = kinema::ui::planAnimation(win.w.document(), request);
    const Picture p = readPicture(gif.toStdString());
    EXPECT_EQ(p.subimages, static_cast<int>(plan.frames.size()));
    EXPECT_EQ(p.width, 240);
    EXPECT_EQ(entries(dir), std::vector<std::string>{"cycle.gif"});
}

TEST(GlImageExport, CancelInTheProgressDialogLeavesNothing) {
    DemoWindow win;
    const fs::path dir = kinema::test::scratchDir("GlImageExport.CancelDialog");
    const QString png = QString::fromStdString((dir / "frames.png").string());
    whenDialogOpens("exportAnimationDialog", [&](QDialog& d) {
        choose(d, "exportFormat", QStringLiteral("PNG sequence"));
        setSize(d, 160, 90);
        d.findChild<QLineEdit*>(QStringLiteral("exportPath"))->setText(png);
    });
    // Cancel as soon as the progress dialog has counted a few frames.
    QTimer cancel;
    cancel.setInterval(5);
    int counted = 0;
    QObject::connect(&cancel, &QTimer::timeout, [&] {
        auto* progress = win.w.findChild<QProgressDialog*>(QStringLiteral("exportProgress"));
        if (!progress || progress->value() < 3 || progress->wasCanceled()) return;
        counted = progress->value();
        progress->cancel();
    });
    cancel.start();
    win.action("exportAnimation")->trigger();
    cancel.stop();
    EXPECT_GE(counted, 3) << "the export ran and was cancelled while it did";
    EXPECT_LT(counted, 264);
    EXPECT_TRUE(entries(dir).empty()) << ::testing::PrintToString(entries(dir));
}

TEST(GlImageExport, AFailedExportSaysWhichFileInAMessageBox) {
    DemoWindow win;
    const fs::path dir = kinema::test::scratchDir("GlImageExport.ErrorDialog");
    const std::string target = (dir / "missing" / "view.png").string();
    whenDialogOpens("exportImageDialog", [&](QDialog& d) {
        setSize(d, 320, 180);
        d.findChild<QLineEdit*>(QStringLiteral("exportPath"))->setText(QString::fromStdString(target));
    });
    QString shown;
    QTimer closer;
    closer.setInterval(20);
    QObject::connect(&closer, &QTimer::timeout, [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            shown = box->text();
            box->accept();
        }
    });
    closer.start();
    win.action("exportImage")->trigger();
    closer.stop();
    EXPECT_TRUE(shown.contains(QString::fromStdString(target))) << shown.toStdString();
    EXPECT_FALSE(fs::exists(target));
}
