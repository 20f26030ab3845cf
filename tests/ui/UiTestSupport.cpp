#include "UiTestSupport.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QProcess>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QThread>
#include <gtest/gtest.h>

#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include "ui/scene/SceneView.h"
#include "ui/document/MotionAnalysis.h"
#include "support/TestData.h"
#include "ui/document/FileLoader.h"
#include "ui/document/Language.h"
#include "ui/document/NormLibrary.h"

namespace kinema::test {

void sendMouse(QWidget& w, QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers) {
    QMouseEvent e(type, at, w.mapToGlobal(at.toPoint()), button, buttons, modifiers);
    QApplication::sendEvent(&w, &e);
}
namespace {

/// A folder name of this process's own under the build tree's test output (see QTemporaryDir).
QString privateDirTemplate(const std::string& name) {
    return QString::fromStdString((sharedOutputDir("private") / (name + "-XXXXXX")).string());
}

class QtEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        kinema::ui::useSceneSurfaceFormat();
        static int argc = 1;
        static char name[] = "kinema_ui_tests";
        static char* argv[] = {name, nullptr};
        m_app = std::make_unique<QApplication>(argc, argv);
        QCoreApplication::setOrganizationName(QStringLiteral("KinemaTests"));
        QCoreApplication::setApplicationName(QStringLiteral("KinemaTests"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        // Settings of this process only: ctest runs the tests in parallel processes.
        m_settings = std::make_unique<QTemporaryDir>(privateDirTemplate("ui-settings"));
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings->path());
        // English as the program shows it: its plural forms ("1 frame", "264 frames") from kinema_en.qm.
        m_english = std::make_unique<kinema::ui::Translations>();
        m_english->load(QStringLiteral("en"));
        m_english->install();
    }
    void TearDown() override {
        m_english.reset();
        m_app.reset();
        m_settings.reset();
    }

private:
    std::unique_ptr<QApplication> m_app;
    std::unique_ptr<QTemporaryDir> m_settings;
    std::unique_ptr<kinema::ui::Translations> m_english;
};

[[maybe_unused]] const auto* kEnvironment = ::testing::AddGlobalTestEnvironment(new QtEnvironment);

}  // namespace

bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
    return done();
}

std::unique_ptr<ui::DocumentContent> loadedContent(const QString& source) {
    std::atomic<bool> cancel{false};
    ui::LoadOutcome outcome = ui::FileLoader::loadNow(source, cancel);
    EXPECT_TRUE(outcome.content) << outcome.error.toStdString();
    return std::move(outcome.content);
}

std::unique_ptr<ui::DocumentContent> demoContent() {
    std::unique_ptr<ui::DocumentContent> content = loadedContent(QStringLiteral("demo:normal"));
    if (!content) return nullptr;
    const ui::AnalysisResult result = ui::MotionAnalysis::create(content->bvh.skeleton, *content->effective,
                                                                 *content->poses, ui::defaultNormSet());
    EXPECT_TRUE(result.analysis) << result.error;
    content->analysis = result.analysis;
    return content;
}

ProgramRun runWithoutDisplay(const QStringList& args, const QString& path) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    env.insert(QStringLiteral("PATH"), path);
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(KINEMA_EXECUTABLE), args);
    EXPECT_TRUE(p.waitForFinished(120000)) << args.join(QLatin1Char(' ')).toStdString();
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

QString bigBvhFile() {
    // Each test runs in its own process and ctest runs several at once: every process writes its own
    // copy in a folder of its own (a shared one was emptied by one process while another wrote into it),
    // removed when the process ends.
    static const QTemporaryDir dir(privateDirTemplate("ui-big"));
    static const QString path = [] {
        if (!dir.isValid()) throw std::runtime_error("cannot make a folder for the big BVH file");
        const std::filesystem::path file = dir.filePath(QStringLiteral("big_demo.bvh")).toStdString();
        const io::BvhDocument doc = io::bakeDemoGait("normal", 300, 120.0);
        io::writeBvhFile(file, doc.skeleton, doc.motion);
        return QString::fromStdString(file.string());
    }();
    return path;
}

}  // namespace kinema::test
