#include "ui/document/GaitModel.h"

#include <algorithm>

#include <QCoreApplication>
#include <QFile>
#include <QMenu>
#include <QFileInfo>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "core/Error.h"
#include "core/GaitSynthesis.h"
#include "io/GaitBandFile.h"
#include "io/GaitEventsFile.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/SetGaitEventsCommand.h"

namespace kinema::ui {

namespace {

// The shipped bands, as the norm library read them for its gait norm (the file is read once).
std::shared_ptr<const core::GaitBandSet> shippedBands() {
    for (const auto& n : normLibrary())
        if (n->judgesAgainstGaitBand() && n->id == io::kDefaultGaitBandSetId) return n->gaitBands;
    return nullptr;  // no scores then; the panel says there is no band
}

}  // namespace

GaitModel::GaitModel(Document* document, QObject* parent)
    : QObject(parent), m_document(document), m_bands(shippedBands()) {
    m_start.setSingleShot(true);
    connect(&m_start, &QTimer::timeout, this, [this] {
        m_pending = false;
        startJob();
    });
    connect(document, &Document::framesChanged, this, [this] { m_sinceEdit.start(); });
    connect(document, &Document::contentReset, this, [this] {
        m_sinceEdit.invalidate();
        ++m_generation;  // a running job's result belongs to the old content
        m_jobReadsDocument = false;  // it keeps the old motion and poses alive through its shared pointers
        m_analysis.reset();
        m_events.clear();
        m_userEvents = false;
        m_saveError.clear();
        m_eventsSource = m_document->gaitSet() ? tr("by construction (the curve set's: foot off at 60 % of the cycle)")
                                               : tr("detected from the motion");
        loadSidecar();
        emit eventsChanged();
        emit analysisChanged();
    });
    connect(document, &Document::analysisChanged, this, &GaitModel::schedule);
    // A job reads the document's poses in place: an edit waits for it (as AnalysisUpdater's).
    connect(document, &Document::aboutToEdit, this, [this] {
        if (!m_jobReadsDocument) return;
        m_watcher.waitForFinished();
        m_jobReadsDocument = false;
    }, Qt::DirectConnection);
    connect(&m_watcher, &QFutureWatcher<std::shared_ptr<const core::GaitAnalysis>>::finished, this,
            &GaitModel::onFinished);
}

GaitModel::~GaitModel() { m_watcher.waitForFinished(); }

void GaitModel::waitForIdle() {
    while (isBusy()) {
        m_watcher.waitForFinished();
        QCoreApplication::processEvents();
    }
}

void GaitModel::loadSidecar() {
    const QString path = m_document->filePath();
    if (path.isEmpty()) return;
    const auto sidecar = io::gaitEventsPathFor(path.toStdString());
    if (!QFileInfo::exists(QString::fromStdString(sidecar.string()))) return;
    try {
        io::GaitEventsFile saved = io::readGaitEventsFile(sidecar);
        m_events = std::move(saved.events);
        m_userEvents = true;
        m_eventsSource = tr("from %1").arg(QFileInfo(QString::fromStdString(sidecar.string())).fileName());
    } catch (const Error& e) {
        m_saveError = tr("The saved gait events were not used: %1").arg(QString::fromStdString(e.what()));
    }
}

void GaitModel::setEvents(std::vector<core::GaitEvent> events, bool user) {
    m_events = std::move(events);
    m_userEvents = user;
    m_saveError.clear();
    const QString path = m_document->filePath();
    if (user && !path.isEmpty() && !m_document->isDemo()) {
        io::GaitEventsFile file;
        file.capture = QFileInfo(path).fileName().toStdString();
        file.frameCount = static_cast<std::size_t>(m_document->frameCount());
        file.frameTimeSeconds = m_document->frameTimeSeconds();
        file.events = m_events;
        const auto sidecar = io::gaitEventsPathFor(path.toStdString());
        try {
            io::writeGaitEventsFile(sidecar, file);
            m_eventsSource = tr("edited, saved to %1").arg(QFileInfo(QString::fromStdString(sidecar.string())).fileName());
        } catch (const Error& e) {
            m_saveError = QString::fromStdString(e.what());
            m_eventsSource = tr("edited (not saved)");
        }
    } else if (!user && !path.isEmpty() && !m_document->isDemo()) {
        // Back to the detected events (an undo of the first edit): the file the edit wrote goes too.
        QFile::remove(QString::fromStdString(io::gaitEventsPathFor(path.toStdString()).string()));
        m_eventsSource = tr("detected from the motion");
    } else {
        m_eventsSource = user ? tr("edited") : tr("detected from the motion");
    }
    emit eventsChanged();
    schedule();
}

namespace {

void sortByFrame(std::vector<core::GaitEvent>& events) {
    std::stable_sort(events.begin(), events.end(),
                     [](const core::GaitEvent& a, const core::GaitEvent& b) { return a.frame < b.frame; });
}

}  // namespace

QString GaitModel::eventName(core::Side side, core::GaitEventKind kind) {
    const bool left = side == core::Side::Left;
    if (kind == core::GaitEventKind::FootStrike) return left ? tr("left foot strike") : tr("right foot strike");
    return left ? tr("left foot off") : tr("right foot off");
}

void GaitModel::addEditActions(QMenu& menu, double frame, std::optional<core::Side> side, std::optional<std::size_t> hit) {
    for (core::Side s : core::kBothSides) {
        if (side && *side != s) continue;
        for (core::GaitEventKind kind : {core::GaitEventKind::FootStrike, core::GaitEventKind::FootOff})
            menu.addAction(tr("Add %1 at frame %2").arg(eventName(s, kind)).arg(frame + 1),
                           [this, s, kind, frame] { addEvent(s, kind, frame); });
    }
    if (hit && *hit < m_events.size()) {
        menu.addSeparator();
        const core::GaitEvent& e = m_events[*hit];
        menu.addAction(tr("Delete this %1").arg(eventName(e.side, e.kind)), [this, index = *hit] { deleteEvent(index); });
    }
}

void GaitModel::moveEvent(std::size_t index, double frame) {
    std::vector<core::GaitEvent> events = m_events;
    if (index >= events.size()) return;
    core::GaitEvent& e = events[index];
    const QString text = tr("Move %1").arg(eventName(e.side, e.kind));
    e.frame = std::clamp(frame, 0.0, static_cast<double>(std::max(0, m_document->frameCount() - 1)));
    e.manual = true;
    e.confidence = 1.0;
    sortByFrame(events);
    m_document->undoStack()->push(new SetGaitEventsCommand(this, std::move(events), text));
}

void GaitModel::addEvent(core::Side side, core::GaitEventKind kind, double frame) {
    std::vector<core::GaitEvent> events = m_events;
    core::GaitEvent e;
    e.side = side;
    e.kind = kind;
    e.frame = std::clamp(frame, 0.0, static_cast<double>(std::max(0, m_document->frameCount() - 1)));
    e.manual = true;
    events.push_back(e);
    sortByFrame(events);
    m_document->undoStack()->push(
        new SetGaitEventsCommand(this, std::move(events), tr("Add %1").arg(eventName(side, kind))));
}

void GaitModel::deleteEvent(std::size_t index) {
    std::vector<core::GaitEvent> events = m_events;
    if (index >= events.size()) return;
    const QString text = tr("Delete %1").arg(eventName(events[index].side, events[index].kind));
    events.erase(events.begin() + static_cast<std::ptrdiff_t>(index));
    m_document->undoStack()->push(new SetGaitEventsCommand(this, std::move(events), text));
}

void GaitModel::setBands(std::shared_ptr<const core::GaitBandSet> bands) {
    m_bands = std::move(bands);
    schedule();
}

void GaitModel::setBandChoice(std::optional<std::string> bandId) {
    m_bandId = std::move(bandId);
    schedule();
}

void GaitModel::setComparison(std::shared_ptr<const core::GaitAnalysis> other, QString name) {
    m_comparison = std::move(other);
    m_comparisonName = std::move(name);
    emit comparisonChanged();
}

std::optional<bool> GaitModel::footInContact(core::Side side, double frame) const {
    // The last event of this foot at or before the frame decides, inside the span the events cover.
    const core::GaitEvent* last = nullptr;
    bool after = false;
    for (const core::GaitEvent& e : m_events) {
        if (e.side != side) continue;
        if (e.frame <= frame)
            last = &e;
        else {
            after = true;
            break;
        }
    }
    if (!last || !after) return std::nullopt;
    return last->kind == core::GaitEventKind::FootStrike;
}

void GaitModel::schedule() {
    const bool editing = m_sinceEdit.isValid() && m_sinceEdit.elapsed() < m_editPauseMs;
    if (m_pending) {
        if (editing) m_start.start(m_editPauseMs);  // still editing: wait for the pause again
        return;
    }
    const bool wasBusy = isBusy();
    m_pending = true;
    m_start.start(editing ? m_editPauseMs : 0);
    if (!wasBusy) emit busyChanged(true);
}

void GaitModel::startJob() {
    if (m_jobRunning) {
        m_rerun = true;  // started again when this one finishes
        return;
    }
    const auto analysis = m_document->analysis();
    if (!m_document->hasContent() || !analysis) {
        emit busyChanged(false);
        return;
    }
    m_jobGeneration = m_generation;
    core::GaitAnalysisOptions options;
    if (m_userEvents) {
        options.events = m_events;
    } else if (m_document->gaitSet()) {
        // A gait made from a curve set (a demo): its events are known by construction.
        options.events = core::synthesizedGaitEvents(static_cast<std::size_t>(m_document->frameCount()),
                                                     1.0 / m_document->frameTimeSeconds(), m_document->gaitCycleSeconds());
    }
    options.bandId = m_bandId;
    const bool user = m_userEvents;
    m_jobReadsDocument = true;
    m_jobRunning = true;
    m_watcher.setFuture(QtConcurrent::run(
        [skeleton = m_document->skeleton(), motion = m_document->sharedMotion(), poses = m_document->sharedPoses(),
         analysis, bands = m_bands, options, user]() -> std::shared_ptr<const core::GaitAnalysis> {
            auto out = std::make_shared<core::GaitAnalysis>(
                core::analyseGait(skeleton, *motion, *poses, analysis->clinical(), bands.get(), options));
            out->userEvents = user;
            return out;
        }));
}

void GaitModel::onFinished() {
    m_jobReadsDocument = false;
    m_jobRunning = false;
    const bool stale = m_jobGeneration != m_generation;
    if (!stale) {
        m_analysis = m_watcher.result();
        if (!m_userEvents && m_events != m_analysis->detection.events) {
            m_events = m_analysis->detection.events;
            emit eventsChanged();
        }
        emit analysisChanged();
    }
    if (m_rerun || stale) {
        m_rerun = false;
        startJob();
        if (m_jobRunning) return;
    }
    emit busyChanged(isBusy());
}

}  // namespace kinema::ui
