// `kinema WORD` when WORD is not a command, run as a user would: the real program in a child process,
// without a display. A word that is neither a command nor a file is a usage error with the list of
// commands, a missing file says so, and with no display the program says so in one line instead of
// reaching Qt's xcb plug-in (which aborts with SIGABRT and a core dump).

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include "support/TestData.h"

namespace {

struct ProgramRun {
    bool signalled = false;  ///< the program died of a signal (SIGABRT: Qt's "could not connect to display")
    int code = -1;
    std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Runs the program with `args` (shell words, quoted by the caller) without DISPLAY, WAYLAND_DISPLAY and
/// QT_QPA_PLATFORM, in `dir`, with core dumps off (a failing run leaves no core file behind); `environment`:
/// NAME=value words for env(1).
ProgramRun runWithoutDisplay(const std::filesystem::path& dir, const std::string& args,
                             const std::string& environment = {}) {
    const std::string command = "cd '" + dir.string() + "' && ulimit -c 0 && env -u DISPLAY -u WAYLAND_DISPLAY "
                                "-u QT_QPA_PLATFORM " + environment + " '" KINEMA_EXECUTABLE "' " + args +
                                " > out.txt 2> err.txt";
    const int status = std::system(command.c_str());
    ProgramRun r;
    r.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) >= 128);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "out.txt");
    r.err = slurp(dir / "err.txt");
    return r;
}

std::size_t lineCount(const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

TEST(DesktopStartCli, AnUnknownWordIsAUsageErrorWithTheListOfCommands) {
    const auto dir = kinema::test::scratchDir("DesktopStartUnknownWord");
    const ProgramRun r = runWithoutDisplay(dir, "nosuchcmd");
    EXPECT_FALSE(r.signalled) << r.err;
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("'nosuchcmd' is neither a command nor a file"), std::string::npos) << r.err;
    for (const char* command : {"info", "analyze", "gait", "report"})
        EXPECT_NE(r.err.find(std::string("\n  ") + command + " "), std::string::npos) << command << " in\n" << r.err;
    EXPECT_EQ(r.err.find("platform plugin"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(DesktopStartCli, AMissingFileIsNamed) {
    const auto dir = kinema::test::scratchDir("DesktopStartMissingFile");
    for (const std::string file : {"walk.bvh", "no/such/folder/walk", "take.cset"}) {
        const ProgramRun r = runWithoutDisplay(dir, "'" + file + "'");
        EXPECT_FALSE(r.signalled) << r.err;
        EXPECT_EQ(r.code, 1) << file << ": " << r.err;
        EXPECT_EQ(r.err, "kinema: " + file + ": no such file\n");
    }
}

TEST(DesktopStartCli, NoDisplayIsOneLineNamingTheCommandsThatWorkWithoutOne) {
    const auto dir = kinema::test::scratchDir("DesktopStartNoDisplay");
    const kinema::io::BvhDocument doc = kinema::io::bakeDemoGait("normal", 1, 60.0);
    kinema::io::writeBvhFile(dir / "walk.bvh", doc.skeleton, doc.motion);
    for (const std::string args : {"", "walk.bvh", "--screenshot shot.png walk.bvh"}) {
        const ProgramRun r = runWithoutDisplay(dir, args);
        EXPECT_FALSE(r.signalled) << "'" << args << "': " << r.err;
        EXPECT_EQ(r.code, 1) << "'" << args << "': " << r.err;
        EXPECT_EQ(lineCount(r.err), 1u) << r.err;
        EXPECT_EQ(r.err.rfind("kinema: no display", 0), 0u) << r.err;
        for (const char* command : {"info", "analyze", "gait", "convert"})
            EXPECT_NE(r.err.find(command), std::string::npos) << command << " in " << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "shot.png"));
        EXPECT_FALSE(std::filesystem::exists(dir / "core"));
    }
}

// The user's language reaches the sentences io builds, not only the command line's own: a reader's error in
// Chinese with its file:line:column as it is. (No stored setting: a fresh configuration folder.)
TEST(DesktopStartCli, AReadersErrorIsInTheUsersLanguage) {
    const auto dir = kinema::test::scratchDir("DesktopStartChinese");
    {
        std::ofstream bad(dir / "bad.bvh", std::ios::binary);
        bad << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n";
    }
    const std::string fresh = "XDG_CONFIG_HOME='" + (dir / "config").string() + "' LC_ALL= LC_MESSAGES= LANGUAGE= ";
    const ProgramRun chinese = runWithoutDisplay(dir, "info bad.bvh", fresh + "LANG=zh_CN.UTF-8");
    const ProgramRun english = runWithoutDisplay(dir, "info bad.bvh", fresh + "LANG=C");
    EXPECT_EQ(chinese.code, 1) << chinese.err;
    EXPECT_EQ(english.code, 1) << english.err;
    EXPECT_NE(english.err.find("bad.bvh:5:1: expected a number for OFFSET of joint Hips, found \"}\""), std::string::npos)
        << english.err;
    // The same place, in Chinese ("应为" = "expected"), and no English sentence left.
    EXPECT_NE(chinese.err.find("bad.bvh:5:1: "), std::string::npos) << chinese.err;
    EXPECT_NE(chinese.err.find("应为"), std::string::npos) << chinese.err;
    EXPECT_EQ(chinese.err.find("expected"), std::string::npos) << chinese.err;
}

// A usage error that CLI11 words is in the user's language too, and stays CLI11's English in English.
TEST(DesktopStartCli, AUsageErrorIsInTheUsersLanguage) {
    const auto dir = kinema::test::scratchDir("DesktopStartChineseUsage");
    const std::string fresh = "XDG_CONFIG_HOME='" + (dir / "config").string() + "' LC_ALL= LC_MESSAGES= LANGUAGE= ";
    const ProgramRun chinese = runWithoutDisplay(dir, "demo --cycles abc", fresh + "LANG=zh_CN.UTF-8");
    const ProgramRun english = runWithoutDisplay(dir, "demo --cycles abc", fresh + "LANG=C");
    EXPECT_EQ(chinese.code, 2) << chinese.err;
    EXPECT_EQ(english.code, 2) << english.err;
    EXPECT_EQ(english.err.rfind("kinema: --cycles: Value abc not in range 1 to 1000\n", 0), 0u) << english.err;
    EXPECT_EQ(chinese.err.rfind("kinema: --cycles：值 abc 不在 1 到 1000 的范围内\n", 0), 0u) << chinese.err;
}

TEST(DesktopStartCli, ACommandStillRunsWithoutADisplay) {
    const auto dir = kinema::test::scratchDir("DesktopStartCommand");
    const ProgramRun r = runWithoutDisplay(dir, "demo --list");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("normal"), std::string::npos) << r.out;
}

}  // namespace
