#include "ui/Document.h"

#include "ui/MotionAnalysis.h"

namespace kinema::ui {

Document::Document(QObject* parent) : QObject(parent) {
    connect(&m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document() = default;

void Document::setContent(std::unique_ptr<DocumentContent> content) {
    m_undo.clear();
    m_edits.clear();
    m_savedPath.clear();
    m_content = std::move(content);
    emit contentReset();
    emit modifiedChanged(false);
}

int Document::frameCount() const {
    return m_content ? static_cast<int>(m_content->effective->frameCount()) : 0;
}

double Document::frameTimeSeconds() const {
    return m_content ? m_content->effective->frameTimeSeconds() : 1.0 / 30.0;
}

void Document::setAnalysis(std::shared_ptr<const MotionAnalysis> analysis, const QString& error) {
    if (!m_content) return;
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

void Document::setOverrides(int frame, const std::vector<ChannelValue>& values) {
    if (!m_content || frame < 0 || frame >= frameCount()) return;
    emit aboutToEdit();
    for (const auto& v : values) m_edits.set(frame, v.column, v.value);
    refreshFrame(frame);
}

void Document::clearOverrides(int frame, const std::vector<int>& columns) {
    if (!m_content || frame < 0 || frame >= frameCount()) return;
    emit aboutToEdit();
    for (int c : columns) m_edits.erase(frame, c);
    refreshFrame(frame);
}

void Document::refreshFrame(int frame) {
    m_edits.applyToFrame(m_content->bvh.motion, *m_content->effective, frame);
    const auto f = static_cast<std::size_t>(frame);
    m_content->poses->update(m_content->bvh.skeleton, *m_content->effective, f, f + 1);
    emit framesChanged(frame, frame);
}

void Document::markSaved(const QString& savedPath) {
    m_savedPath = savedPath;
    m_undo.setClean();
}

}  // namespace kinema::ui
