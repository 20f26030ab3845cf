#include "app/render/RenderSession.h"

#include <atomic>
#include <iostream>
#include <utility>

#include <QApplication>
#include <QFileInfo>

#include "app/cli/Translate.h"
#include "core/CurveBake.h"
#include "core/Error.h"
#include "io/CurveSetFile.h"
#include "io/NormSetFile.h"
#include "ui/document/Document.h"
#include "ui/document/EditCommand.h"
#include "ui/document/FileLoader.h"
#include "ui/document/GaitModel.h"
#include "ui/document/Language.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/SetGaitSetCommand.h"
#include "ui/document/UndoCommandIds.h"
#include "ui/scene/Scene.h"

namespace kinema::cli {
namespace {

int g_argc = 1;
char g_name[] = "kinema";
char* g_argv[] = {g_name, nullptr};

/// Qt's offscreen platform warns that XDG_RUNTIME_DIR is not set (a server, a CI machine): noise on a
/// command's stderr. Every other message goes on as before.
QtMessageHandler g_previousHandler = nullptr;
void quietHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set"))) return;
    if (g_previousHandler) g_previousHandler(type, context, message);
    else std::cerr << qFormatLogMessage(type, context, message).toStdString() << "\n";
}

}  // namespace

RenderSession::RenderSession() {
    if (QCoreApplication::instance()) return;
    g_previousHandler = qInstallMessageHandler(&quietHandler);
    // Never a window: the views paint into the report and the images; VTK opens its own offscreen window
    // on the display when there is one.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    m_app = std::make_unique<QApplication>(g_argc, g_argv);
    ui::installProgramTranslations();  // the report in the program's language, as from its menu
}

RenderSession::~RenderSession() = default;

bool RenderSession::can3D() { return ui::Scene::canRender(); }

std::string RenderSession::no3DReason() {
    if (can3D()) return {};
    return translate("kinema::cli",
                     "no display to draw the 3D figure with (DISPLAY is not set) and no xvfb-run to "
                     "start one (Debian package xvfb)");
}

LoadedMotion::LoadedMotion() = default;
LoadedMotion::~LoadedMotion() {
    gait.reset();  // it observes the document
}
LoadedMotion::LoadedMotion(LoadedMotion&&) noexcept = default;
LoadedMotion& LoadedMotion::operator=(LoadedMotion&&) noexcept = default;

LoadedMotion loadMotion(const std::string& source, const std::string& norms, bool withGait, std::ostream* warnings) {
    const QString qsource = QString::fromStdString(source);
    if (!qsource.startsWith(QStringLiteral("demo:")) && !QFileInfo::exists(qsource))
        throw IoError(format(translate("kinema::cli", "%1: no such file"), {source}));
    // The norm set first: a typing error there is found before a long load.
    auto normSet = std::make_shared<const core::NormSet>(io::loadNormSet(norms.empty() ? core::kDefaultNormSetId : norms));
    const std::atomic<bool> cancel{false};
    ui::LoadOutcome outcome = ui::FileLoader::loadNow(qsource, cancel);
    if (!outcome.content) throw Error(outcome.error.toStdString());
    ui::DocumentContent& content = *outcome.content;
    ui::AnalysisResult analysed =
        ui::MotionAnalysis::create(content.bvh.skeleton, *content.effective, *content.poses, normSet);
    if (!analysed.analysis && !warnings) throw Error(source + ": " + analysed.error);

    LoadedMotion loaded;
    loaded.document = std::make_unique<ui::Document>();
    if (withGait && analysed.analysis) loaded.gait = std::make_unique<ui::GaitModel>(loaded.document.get());
    loaded.document->setContent(std::move(outcome.content));
    if (analysed.analysis) {
        loaded.document->setAnalysis(std::move(analysed.analysis));
    } else {
        *warnings << translate("kinema::cli", "warning: ")
                  << format(translate("kinema::cli",
                                      "%1: %2 (the figure is drawn with every joint not analysed)"),
                            {source, analysed.error})
                  << "\n";
        loaded.document->setAnalysis(nullptr, QString::fromStdString(analysed.error));
    }
    if (loaded.gait) loaded.gait->waitForIdle();
    return loaded;
}

void checkOutputFolder(const std::string& path) {
    const QFileInfo target(QString::fromStdString(path));
    const QFileInfo folder(target.absolutePath());
    if (!folder.isDir())
        throw IoError(folder.exists()
                          ? format(translate("kinema::cli", "cannot write %1: the folder %2 is not a folder"),
                                   {path, folder.filePath().toStdString()})
                          : format(translate("kinema::cli", "cannot write %1: the folder %2 does not exist"),
                                   {path, folder.filePath().toStdString()}));
}

void applyCurveSet(LoadedMotion& loaded, const std::string& setPath) {
    ui::Document& doc = *loaded.document;
    auto set = std::make_shared<const core::CurveSet>(io::readCurveSet(setPath));
    const auto analysis = doc.analysis();
    if (set->timeBase() == core::TimeBase::GaitCyclePercent) {
        if (!doc.gaitSet())
            throw Error(format(translate("kinema::cli",
                                         "%1: its curves are over a gait cycle; they edit a gait made "
                                         "from curves (a demo gait or a .cset opened as the motion), not "
                                         "a capture"),
                               {setPath}));
        doc.undoStack()->push(new ui::SetGaitSetCommand(&doc, set, QObject::tr("Curves from %1").arg(QString::fromStdString(setPath)),
                                                        ui::kUndoNoMerge));
    } else {
        const core::Motion baked = core::bakeCurveSet(doc.skeleton(), analysis->calibration(), *set, {}, &doc.capturedMotion());
        doc.undoStack()->push(new ui::EditCommand(&doc, doc.editTo(baked), QObject::tr("Curves from %1").arg(QString::fromStdString(setPath)),
                                                  ui::kUndoNoMerge));
    }
    analyseAgain(loaded);
}

void analyseAgain(LoadedMotion& loaded) {
    ui::Document& doc = *loaded.document;
    const auto analysis = doc.analysis();
    // As the program's AnalysisUpdater does in the background (the same calibration, every frame again).
    const std::size_t frames = doc.motion().frameCount();
    doc.setAnalysis(analysis->withFrames(0, frames - 1, *doc.sharedPoses()), {}, doc.editRevision());
    if (loaded.gait) loaded.gait->waitForIdle();
}

}  // namespace kinema::cli
