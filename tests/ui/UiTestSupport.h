#pragma once
// Shared set-up of the ui tests: one QApplication (platform from QT_QPA_PLATFORM), settings in a
// scratch folder, and helpers to wait for background work.

#include <functional>
#include <memory>

#include <QEvent>
#include <QPointF>
#include <QString>
#include <QStringList>

#include "ui/document/Document.h"

class QWidget;

namespace kinema::test {

/// Sends a real mouse event to `w` (QTest::mouseMove carries no buttons): a press, move or release at `at`
/// with the button that changed and the buttons held.
void sendMouse(QWidget& w, QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers = Qt::NoModifier);

/// Processes events until `done` is true or `timeoutMs` passed; returns done().
bool waitUntil(const std::function<bool()>& done, int timeoutMs = 30000);
/// A file or "demo:NAME" as document content, loaded synchronously (without analysis); a test failure
/// and null when it cannot be loaded.
std::unique_ptr<ui::DocumentContent> loadedContent(const QString& source);
/// The baked normal demo as document content (loaded synchronously, with analysis).
std::unique_ptr<ui::DocumentContent> demoContent();
/// Kinema itself (the `kinema` executable) run as a user would, without a display: DISPLAY and
/// QT_QPA_PLATFORM removed, PATH = `path` (without xvfb-run, or with it). Waits up to two minutes.
struct ProgramRun {
    int code = -1;
    QString out, err;
};
ProgramRun runWithoutDisplay(const QStringList& args, const QString& path);
/// A big BVH file (the demo baked with many cycles) written once to the scratch folder.
QString bigBvhFile();

}  // namespace kinema::test
