#include "app/render/RenderCommands.h"

#include <string>

#include <QCoreApplication>
#include <QProcess>
#include <QStandardPaths>

namespace kinema::cli {
namespace {

/// Set in the process xvfb-run starts, so that it does not relaunch itself again.
constexpr const char* kRelaunchedVariable = "KINEMA_OWN_XVFB";

bool isDrawingCommand(const std::string& name) {
    return name == "report" || name == "snapshot" || name == "animate";
}

}  // namespace

void addRenderCommands(CLI::App& app, Commands& commands) {
    addReportCommand(app, commands);
    addSnapshotCommand(app, commands);
    addAnimateCommand(app, commands);
}

std::optional<int> runUnderOwnXvfb(int argc, char** argv) {
    if (argc < 2 || !isDrawingCommand(argv[1])) return std::nullopt;
    if (!qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty(kRelaunchedVariable)) return std::nullopt;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") return std::nullopt;  // no display needed for that
    }
    const QString xvfbRun = QStandardPaths::findExecutable(QStringLiteral("xvfb-run"));
    if (xvfbRun.isEmpty()) return std::nullopt;
    QCoreApplication app(argc, argv);
    QStringList args{QStringLiteral("-a"), QStringLiteral("-s"), QStringLiteral("-screen 0 1280x1024x24 -nolisten tcp -noreset"),
                     QCoreApplication::applicationFilePath()};
    for (int i = 1; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QString::fromLatin1(kRelaunchedVariable), QStringLiteral("1"));
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::ForwardedChannels);
    child.setInputChannelMode(QProcess::ForwardedInputChannel);
    child.start(xvfbRun, args);
    if (!child.waitForStarted(-1)) return std::nullopt;  // then without 3D, as if it were not there
    child.waitForFinished(-1);
    if (child.exitStatus() != QProcess::NormalExit) return 1;
    return child.exitCode();
}

}  // namespace kinema::cli
