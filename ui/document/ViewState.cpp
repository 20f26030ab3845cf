#include "ui/document/ViewState.h"

#include <algorithm>
#include <cmath>

#include "ui/document/Document.h"

namespace kinema::ui {

std::optional<core::DofId> Selection::dof() const {
    if (!clinical || dofSlot < 0) return std::nullopt;
    return core::DofId{clinical->joint, clinical->side, dofSlot};
}

bool Selection::operator==(const Selection& o) const {
    const bool sameClinical = clinical.has_value() == o.clinical.has_value() &&
                              (!clinical || (clinical->joint == o.clinical->joint && clinical->side == o.clinical->side));
    return joint == o.joint && sameClinical && dofSlot == o.dofSlot;
}

ViewState::ViewState(Document* document, QObject* parent) : QObject(parent), m_document(document) {
    connect(document, &Document::contentReset, this, &ViewState::onContentReset);
    connect(document, &Document::analysisChanged, this, &ViewState::onAnalysisChanged);
}

int ViewState::frameCount() const { return m_document->frameCount(); }

void ViewState::setFrame(int frame) {
    frame = std::clamp(frame, 0, std::max(0, frameCount() - 1));
    if (frame == m_frame) return;
    m_frame = frame;
    emit frameChanged(frame);
}

void ViewState::stepFrames(int delta) {
    setPlaying(false);
    setFrame(m_frame + delta);
}

void ViewState::stepSeconds(double seconds) {
    setFrame(m_frame + static_cast<int>(std::lround(seconds * framesPerSecond())));
}

int ViewState::framesPerSecond() const {
    const double t = m_document->frameTimeSeconds();
    return t > 0.0 ? std::max(1, static_cast<int>(std::lround(1.0 / t))) : 1;
}

FrameRange ViewState::playRange() const {
    return m_range.isEmpty() ? FrameRange{0, frameCount() - 1} : m_range;
}

void ViewState::setPlaying(bool playing) {
    const FrameRange play = playRange();
    if (playing && play.count() < 2) playing = false;
    if (playing == m_playing) return;
    if (playing && (m_frame >= play.last || !play.contains(m_frame))) setFrame(play.first);
    m_playing = playing;
    emit playbackChanged();
}

void ViewState::setSpeed(double factor) {
    factor = std::clamp(factor, kMinSpeed, kMaxSpeed);
    if (factor == m_speed) return;
    m_speed = factor;
    emit playbackChanged();
}

void ViewState::setLoop(bool loop) {
    if (loop == m_loop) return;
    m_loop = loop;
    emit playbackChanged();
}

Selection ViewState::normalised(Selection s) const {
    if (!m_document->hasContent() || s.joint >= m_document->skeleton().jointCount() || s.joint < -1) s.joint = -1;
    if (!m_document->hasContent()) s.clinical.reset();
    if (!s.clinical || s.dofSlot < -1 || s.dofSlot > 2) s.dofSlot = -1;
    return s;
}

void ViewState::setSelection(const Selection& selection) {
    const Selection s = normalised(selection);
    if (s == m_selection) return;
    m_selection = s;
    emit selectionChanged();
}

void ViewState::selectJoint(int joint) {
    Selection s;
    s.joint = joint;
    const auto analysis = m_document->analysis();
    if (analysis && joint >= 0 && m_document->hasContent() && joint < m_document->skeleton().jointCount())
        s.clinical = analysis->targetOf(joint);
    setSelection(s);
}

void ViewState::selectDof(const core::DofId& dof) {
    Selection s;
    const auto analysis = m_document->analysis();
    s.joint = analysis ? analysis->jointOf(dof.joint, dof.side) : -1;
    s.clinical = ClinicalTarget{dof.joint, dof.side};
    s.dofSlot = dof.slot;
    setSelection(s);
}

void ViewState::setRange(FrameRange range) {
    range.first = std::max(range.first, 0);
    range.last = std::min(range.last, frameCount() - 1);
    if (range.isEmpty()) range = {};
    if (range == m_range) return;
    m_range = range;
    emit rangeChanged();
}

void ViewState::setNormSet(std::shared_ptr<const core::NormSet> norms) {
    if (norms == m_normSet || (norms && m_normSet && norms->id == m_normSet->id)) return;
    m_normSet = std::move(norms);
    emit normSetChanged();
}

void ViewState::onContentReset() {
    // The selection first: a view that follows it must not keep a joint of the old skeleton while the
    // frame changes below.
    setSelection({});
    setRange({});
    setPlaying(false);
    setFrame(0);
}

void ViewState::onAnalysisChanged() {
    // Another analysis may give the selected joint another clinical side (a joint mapping was loaded).
    const auto analysis = m_document->analysis();
    if (m_selection.joint < 0 || !analysis) return;  // without one, keep what was known
    Selection s = m_selection;
    const auto target = analysis->targetOf(s.joint);
    const bool same = target && s.clinical && target->joint == s.clinical->joint && target->side == s.clinical->side;
    s.clinical = target;
    if (!same) s.dofSlot = -1;
    setSelection(s);
}

}  // namespace kinema::ui
