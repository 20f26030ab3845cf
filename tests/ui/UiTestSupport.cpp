#include "UiTestSupport.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QSurfaceFormat>
#include <QThread>
#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>

#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include "ui/MotionAnalysis.h"
#include "support/TestData.h"
#include "ui/FileLoader.h"
#include "ui/NormLibrary.h"

namespace kinema::test {
namespace {

class QtEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
        static int argc = 1;
        static char name[] = "kinema_ui_tests";
        static char* argv[] = {name, nullptr};
        m_app = std::make_unique<QApplication>(argc, argv);
        QCoreApplication::setOrganizationName(QStringLiteral("KinemaTests"));
        QCoreApplication::setApplicationName(QStringLiteral("KinemaTests"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                           QString::fromStdString(scratchDir("ui-settings").string()));
    }
    void TearDown() override { m_app.reset(); }

private:
    std::unique_ptr<QApplication> m_app;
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

QString bigBvhFile() {
    static const QString path = [] {
        const auto file = scratchDir("ui-big") / "big_demo.bvh";
        const io::BvhDocument doc = io::bakeDemoGait("normal", 300, 120.0);
        io::writeBvhFile(file, doc.skeleton, doc.motion);
        return QString::fromStdString(file.string());
    }();
    return path;
}

}  // namespace kinema::test
