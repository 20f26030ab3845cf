#include "ui/panels/FileInfoPanel.h"

#include <QFileInfo>
#include <QLocale>

#include "core/SkeletonMetrics.h"
#include "ui/document/Document.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

FileInfoPanel::FileInfoPanel(QWidget* parent) : QTextBrowser(parent) {
    setObjectName(QStringLiteral("fileInfo"));
    setOpenLinks(false);
}

QString FileInfoPanel::savedStateText(const Document& doc) {
    const QString savedAs = QFileInfo(doc.savedPath()).fileName();
    const std::optional<int> steps = doc.stepsFromSaved();
    if (!doc.isModified()) return savedAs.isEmpty() ? QString() : tr("yes, as %1").arg(savedAs);
    if (!steps) return savedAs.isEmpty() ? tr("no: changed since opened") : tr("no: changed since saved as %1").arg(savedAs);
    if (*steps < 0) return savedAs.isEmpty() ? tr("no: %n edit(s) undone since opened", "", -*steps)
                                             : tr("no: %n edit(s) undone since saved as %1", "", -*steps).arg(savedAs);
    return savedAs.isEmpty() ? tr("no: %n edit(s) not saved yet", "", *steps)
                             : tr("no: %n edit(s) since saved as %1", "", *steps).arg(savedAs);
}

void FileInfoPanel::showDocument(const Document& doc) {
    if (m_followed != &doc) {
        if (m_followed) disconnect(m_followed, nullptr, this, nullptr);
        m_followed = &doc;
        connect(&doc, &Document::saveStateChanged, this, [this] {
            if (m_followed) showDocument(*m_followed);
        });
    }
    if (!doc.hasContent()) {
        setHtml(QString());
        return;
    }
    const core::Skeleton& s = doc.skeleton();
    const core::HeightEstimate h = core::estimateHeight(s, doc.capturedMotion());
    const double rate = core::nearestCommonFrameRate(doc.frameTimeSeconds());
    QString html = QStringLiteral("<h3>%1</h3>").arg(doc.displayName().toHtmlEscaped());
    auto row = [&html](const QString& k, const QString& v) {
        html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(k, v.toHtmlEscaped());
    };
    html += QStringLiteral("<table cellspacing=3>");
    row(tr("File"), doc.isDemo() ? tr("built-in demo (no file)") : doc.filePath());
    row(tr("Joints"), tr("%1 (+%2 end sites)").arg(s.realJointCount()).arg(s.jointCount() - s.realJointCount()));
    row(tr("Channels"), QString::number(s.channelCount()));
    row(tr("Frames"), doc.declaredFrames() == static_cast<std::size_t>(doc.frameCount())
                          ? QString::number(doc.frameCount())
                          : tr("%1 (file declares %2)").arg(doc.frameCount()).arg(doc.declaredFrames()));
    row(tr("Frame rate"), tr("%1 fps (frame time %2 s)").arg(QLocale().toString(rate, 'g', 6), QLocale().toString(doc.frameTimeSeconds(), 'g', 8)));
    row(tr("Duration"), tr("%1 s").arg(localNumber(doc.capturedMotion().durationSeconds(), 2)));
    row(tr("Units"), QString::fromStdString(h.explanation));
    row(tr("Edits"), doc.edits().empty() ? tr("none (captured data as read)")
                                         : tr("%1 on %2", "3 values on 2 frames")
                                               .arg(tr("%n value(s)", "", static_cast<int>(doc.edits().size())),
                                                    tr("%n frame(s)", "", static_cast<int>(doc.edits().editedFrameCount()))));
    const QString saved = savedStateText(doc);
    if (!saved.isEmpty()) row(tr("Saved"), saved);
    if (!doc.savedPath().isEmpty()) row(tr("Saved as"), doc.savedPath());
    html += QStringLiteral("</table>");
    if (!doc.warnings().empty()) {
        html += QStringLiteral("<p><b>%1</b></p><ul>").arg(tr("Reader warnings"));
        for (const auto& w : doc.warnings()) html += QStringLiteral("<li>%1</li>").arg(QString::fromStdString(w).toHtmlEscaped());
        html += QStringLiteral("</ul>");
    }
    setHtml(html);
}

}  // namespace kinema::ui
