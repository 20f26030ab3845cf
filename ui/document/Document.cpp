#include "ui/document/Document.h"

#include <algorithm>

#include <QCryptographicHash>
#include <QFile>

#include "core/ClinicalEdit.h"
#include "core/Error.h"
#include "io/DemoGaits.h"
#include "ui/document/MotionAnalysis.h"

namespace kinema::ui {

Document::Document(QObject* parent) : QObject(parent) {
    connect(&m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
    connect(&m_undo, &QUndoStack::indexChanged, this, &Document::saveStateChanged);
}

Document::~Document() {
    // The undo stack, a member, is destroyed after this body: with unsaved edits it says cleanChanged as it
    // goes, which would reach observers (the main window's reactions) that are already half destroyed.
    disconnect(&m_undo, nullptr, this, nullptr);
}

void Document::setContent(std::unique_ptr<DocumentContent> content) {
    m_undo.clear();
    m_edits.clear();
    m_editRevision = 0;
    m_analysisRevision = 0;  // a loaded content's analysis (if any) is of its captured motion
    m_savedPath.clear();
    m_reportFields = {};
    m_fileSha256.clear();
    m_content = std::move(content);
    emit contentReset();
    emit modifiedChanged(false);
    emit saveStateChanged();
}

void Document::setLiveFrame(int frame, const std::vector<double>& row) {
    if (!isLive() || frame < 0 || frame >= frameCount() || row.size() != m_content->bvh.motion.channelCount()) return;
    emit aboutToEdit();  // a background analysis reading the motion in place finishes first
    const auto f = static_cast<std::size_t>(frame);
    std::copy(row.begin(), row.end(), m_content->bvh.motion.frame(f));
    std::copy(row.begin(), row.end(), m_content->effective->frame(f));
    m_content->poses->update(m_content->bvh.skeleton, *m_content->effective, f, f + 1);
    emit framesChanged(frame, frame);
}

void Document::setGaitSet(std::shared_ptr<const core::CurveSet> set) {
    if (!m_content) return;
    m_content->gaitSet = std::move(set);
    emit gaitSetChanged();
}

core::FrameRanges Document::editedFramesOf(core::ClinicalJoint joint, core::Side side) const {
    core::FrameRanges frames;
    const auto a = analysis();
    if (!a || m_edits.empty()) return frames;
    const int carrier = core::channelJoint(a->calibration(), joint, side);
    const int j = carrier >= 0 ? carrier : a->jointOf(joint, side);
    if (j < 0) return frames;
    const core::Joint& sj = skeleton().joints()[static_cast<std::size_t>(j)];
    const int c0 = sj.firstChannel, c1 = c0 + static_cast<int>(sj.channels.size());
    for (const core::ChannelSpan& s : m_edits.spans())
        if (s.column >= c0 && s.column < c1 && !s.values.empty()) frames.add(s.first, s.first + s.values.size() - 1);
    return frames;
}

QString Document::fileSha256() const {
    const QString path = filePath();
    if (path.isEmpty() || !m_fileSha256.isEmpty()) return m_fileSha256;
    QFile file(path);
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!file.open(QIODevice::ReadOnly) || !hash.addData(&file))
        throw IoError(path.toStdString() + ": cannot be read for its SHA-256");
    m_fileSha256 = QString::fromLatin1(hash.result().toHex());
    return m_fileSha256;
}

double Document::gaitCycleSeconds() const {
    const auto set = gaitSet();
    return set ? io::cycleSecondsOf(*set).value_or(io::kDefaultCycleSeconds) : io::kDefaultCycleSeconds;
}

core::EditRegion Document::gaitSetEdit(const core::CurveSet& set) const {
    if (!m_content || !m_content->gaitSet) throw Error("this motion is not made from a curve set");
    const io::BvhDocument baked = io::bakeGaitOnDefaultSkeleton(set, m_content->gaitCycles, m_content->gaitFrameRate);
    return editTo(baked.motion);
}

core::EditRegion Document::editTo(const core::Motion& target) const {
    if (!m_content) throw Error("no motion to edit");
    const core::Motion& made = m_content->bvh.motion;
    if (target.frameCount() != made.frameCount() || target.channelCount() != made.channelCount())
        throw Error("the edited motion does not have the same frames and channels");
    const std::size_t frames = made.frameCount(), channels = made.channelCount();
    std::vector<core::ChannelSpan> spans;
    for (std::size_t c = 0; c < channels; ++c) {
        bool differs = false;
        for (std::size_t f = 0; f < frames && !differs; ++f) differs = target.frame(f)[c] != made.frame(f)[c];
        if (!differs) continue;
        core::ChannelSpan span{static_cast<int>(c), 0, std::vector<double>(frames)};
        for (std::size_t f = 0; f < frames; ++f) span.values[f] = target.frame(f)[c];
        spans.push_back(std::move(span));
    }
    core::EditRegion region;
    for (std::size_t c = 0; c < channels; ++c) region.columns.push_back(static_cast<int>(c));
    region.first = 0;
    region.last = frames - 1;
    region.spans = std::move(spans);
    return region;
}

int Document::frameCount() const {
    return m_content ? static_cast<int>(m_content->effective->frameCount()) : 0;
}

double Document::frameTimeSeconds() const {
    return m_content ? m_content->effective->frameTimeSeconds() : 1.0 / 30.0;
}

void Document::setAnalysis(std::shared_ptr<const MotionAnalysis> analysis, const QString& error,
                           std::optional<std::uint64_t> ofEditRevision) {
    if (!m_content) return;
    m_analysisRevision = ofEditRevision.value_or(m_editRevision);
    m_content->analysis = std::move(analysis);
    m_content->analysisError = m_content->analysis ? QString() : error;
    emit analysisChanged();
}

const AnalysisChoices& Document::analysisChoices() const {
    static const AnalysisChoices kNone;
    return m_content ? m_content->choices : kNone;
}

void Document::setAnalysisChoices(const AnalysisChoices& choices) {
    if (!m_content || choices == m_content->choices) return;
    m_content->choices = choices;
    emit analysisChoicesChanged();
}

bool Document::analysisIsCurrent() const {
    return m_content && m_content->analysis && m_analysisRevision == m_editRevision;
}

void Document::applyEdits(const core::EditRegion& region) {
    if (!m_content || region.last < region.first || region.last >= static_cast<std::size_t>(frameCount()))
        return;
    const core::Motion& captured = m_content->bvh.motion;
    for (int c : region.columns)
        if (c < 0 || static_cast<std::size_t>(c) >= captured.channelCount()) return;
    emit aboutToEdit();
    m_edits.restore(region);
    m_edits.apply(captured, *m_content->effective, region.columns, region.first, region.last);
    m_content->poses->update(m_content->bvh.skeleton, *m_content->effective, region.first, region.last + 1);
    ++m_editRevision;
    emit framesChanged(static_cast<int>(region.first), static_cast<int>(region.last));
}

core::EditRegion Document::dofCurveEdit(core::DofId dof, int first,
                                        const std::vector<double>& valuesDeg) const {
    const auto a = analysis();
    if (!a) throw Error("no clinical angles to edit: the motion has no analysis");
    if (first < 0 || valuesDeg.empty() || first + static_cast<long long>(valuesDeg.size()) > frameCount())
        throw Error("frames " + std::to_string(first) + ".." +
                    std::to_string(first + static_cast<long long>(valuesDeg.size()) - 1) +
                    " beyond the motion's " + std::to_string(frameCount()));
    const auto f0 = static_cast<std::size_t>(first);
    const std::size_t count = valuesDeg.size();
    const core::ClinicalAngleSeries& series = a->angles();
    if (analysisIsCurrent() && series.frameCount() == static_cast<std::size_t>(frameCount()))
        return core::dofCurveEdit(skeleton(), a->calibration(), motion(), dof, f0, valuesDeg.data(), count,
                                  series.frame(f0));
    // Edits not analysed yet: the current angles from the poses, unwrapped as the analysis will.
    std::vector<double> current(count * core::kAngleColumnCount);
    for (std::size_t i = 0; i < count; ++i) {
        const double* previous = i > 0 ? &current[(i - 1) * core::kAngleColumnCount]
                                 : f0 > 0 && f0 - 1 < series.frameCount() ? series.frame(f0 - 1)
                                                                          : nullptr;
        core::computeClinicalAngles(a->calibration(), poses().rotations(f0 + i), previous,
                                    &current[i * core::kAngleColumnCount]);
    }
    return core::dofCurveEdit(skeleton(), a->calibration(), motion(), dof, f0, valuesDeg.data(), count,
                              current.data());
}

void Document::markSaved(const QString& savedPath) {
    m_savedPath = savedPath;
    m_undo.setClean();
    emit saveStateChanged();
}

std::optional<int> Document::stepsFromSaved() const {
    if (m_undo.cleanIndex() < 0) return std::nullopt;
    return m_undo.index() - m_undo.cleanIndex();
}

}  // namespace kinema::ui
