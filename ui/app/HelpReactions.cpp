#include "ui/app/HelpReactions.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QIcon>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QUrl>
#include <QVBoxLayout>
#include <QtGlobal>
#include <algorithm>
#include <exception>

#include "core/Version.h"
#include "io/GaitBandFile.h"
#include "io/Libraries.h"
#include "io/NormSetFile.h"
#include "io/ResourcePaths.h"
#include "ui/document/Vocabulary.h"
#include "ui/scene/SceneVersion.h"

// The program's licence, one string in the top-level CMakeLists.txt (ui/CMakeLists.txt passes it here).
#ifndef KINEMA_LICENCE
#error "ui/CMakeLists.txt defines KINEMA_LICENCE for this file"
#endif

namespace kinema::ui {
namespace {

constexpr int kAboutWidth = 640, kAboutHeight = 600;
constexpr int kGuideWidth = 980, kGuideHeight = 760;
constexpr int kIconSize = 64;
/// Room kept beside a picture in the guide for the margins and the scroll bar.
constexpr int kGuideImageMargin = 40;
constexpr int kGuideMinImageWidth = 200;

QString esc(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }

QString libraryRow(const QString& name, const QString& version, const QString& use) {
    return QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td></tr>")
        .arg(name.toHtmlEscaped(), version.toHtmlEscaped(), use.toHtmlEscaped());
}

QString librariesHtml() {
    QString rows;
    const QString qtVersion = QString::fromLatin1(qVersion());
    const QString qtBuilt = QStringLiteral(QT_VERSION_STR);
    rows += libraryRow(QStringLiteral("Qt"),
                       qtVersion == qtBuilt ? qtVersion : QObject::tr("%1 (built with %2)").arg(qtVersion, qtBuilt),
                       QObject::tr("windows, charts, reports"));
    rows += libraryRow(QStringLiteral("VTK"), vtkVersionText(), QObject::tr("the 3D view"));
    for (const io::LibraryVersion& l : io::ioLibraryVersions())
        rows += libraryRow(QString::fromStdString(l.name), QString::fromStdString(l.version),
                           vocabulary(l.use));
    return QStringLiteral("<table cellspacing=\"0\" cellpadding=\"2\"><tr><th align=\"left\">%1</th>"
                          "<th align=\"left\">%2</th><th align=\"left\">%3</th></tr>%4</table>")
        .arg(QObject::tr("Library"), QObject::tr("Version"), QObject::tr("Used for"), rows);
}

QString normSetsHtml() {
    QString items;
    try {
        for (const core::NormSet& n : io::builtInNormSets())
            items += QStringLiteral("<li><b>%1</b>: %2</li>").arg(esc(n.name), esc(n.citation));
        for (const core::GaitBandSet& g : io::builtInGaitBandSets())
            items += QStringLiteral("<li><b>%1</b>: %2 %3</li>")
                         .arg(esc(g.name), esc(g.citation),
                              g.licence.empty() ? QString() : QObject::tr("Licence: %1.").arg(esc(g.licence)));
    } catch (const std::exception& e) {
        return QStringLiteral("<p>%1</p>").arg(
            QObject::tr("The built-in norm sets cannot be read: %1").arg(QString::fromStdString(e.what()).toHtmlEscaped()));
    }
    return QStringLiteral("<ul>%1</ul>").arg(items);
}

}  // namespace

QString aboutHtml() {
    const io::ResourceLocation where = io::resourceLocation();
    QString html = QStringLiteral("<h2>Kinema %1</h2>").arg(QString::fromLatin1(core::kVersion));
    html += QStringLiteral("<p>%1</p>").arg(QObject::tr(
        "Clinical joint angles from BVH motion capture, compared with range-of-motion norms and the normal "
        "gait band; edited demo gaits for teaching."));
    html += QStringLiteral("<p><b>%1</b> %2</p>")
                .arg(QObject::tr("Licence:"), QString::fromUtf8(KINEMA_LICENCE).toHtmlEscaped());
    html += QStringLiteral("<h3>%1</h3>").arg(QObject::tr("Libraries")) + librariesHtml();
    html += QStringLiteral("<h3>%1</h3>").arg(QObject::tr("Norm sets and their sources")) + normSetsHtml();
    html += QStringLiteral("<h3>%1</h3><p>%2</p>")
                .arg(QObject::tr("Data"),
                     QObject::tr("Built-in data from %1 (%2).")
                         .arg(QString::fromStdString(where.dir.string()).toHtmlEscaped(),
                              QString::fromLatin1(io::toString(where.origin).data())));
    return html;
}

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
    setObjectName(QStringLiteral("aboutDialog"));
    setWindowTitle(tr("About Kinema"));
    auto* icon = new QLabel(this);
    icon->setPixmap(QIcon(QStringLiteral(":/kinema/icons/kinema.svg")).pixmap(kIconSize, kIconSize));
    icon->setAlignment(Qt::AlignTop);
    auto* text = new QTextBrowser(this);
    text->setObjectName(QStringLiteral("aboutText"));
    text->setOpenExternalLinks(true);
    text->setHtml(aboutHtml());
    auto* row = new QHBoxLayout;
    row->addWidget(icon);
    row->addWidget(text, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(row, 1);
    layout->addWidget(buttons);
    resize(kAboutWidth, kAboutHeight);
}

GuideBrowser::GuideBrowser(QWidget* parent) : QTextBrowser(parent) {
    setObjectName(QStringLiteral("userGuide"));
    setOpenExternalLinks(true);
}

QVariant GuideBrowser::loadResource(int type, const QUrl& name) {
    QVariant data = QTextBrowser::loadResource(type, name);
    if (type != QTextDocument::ImageResource || !data.isValid()) return data;
    QImage image;
    if (data.type() == QVariant::Image) image = data.value<QImage>();
    else if (data.type() == QVariant::ByteArray) image.loadFromData(data.toByteArray());
    const int width = std::max(kGuideMinImageWidth, viewport()->width() - kGuideImageMargin);
    if (image.isNull() || image.width() <= width) return data;
    return QVariant::fromValue(image.scaledToWidth(width, Qt::SmoothTransformation));
}

UserGuideWindow::UserGuideWindow(const QString& frontPage, QWidget* parent)
    : QWidget(parent, Qt::Window), m_browser(new GuideBrowser(this)) {
    setObjectName(QStringLiteral("userGuideWindow"));
    setWindowTitle(tr("Kinema user guide"));
    setAttribute(Qt::WA_DeleteOnClose);
    auto* back = new QPushButton(tr("Back"), this);
    back->setEnabled(false);
    auto* contents = new QPushButton(tr("Contents"), this);
    connect(back, &QPushButton::clicked, m_browser, &QTextBrowser::backward);
    connect(contents, &QPushButton::clicked, m_browser, &QTextBrowser::home);
    connect(m_browser, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(back);
    buttons->addWidget(contents);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(m_browser, 1);
    resize(kGuideWidth, kGuideHeight);
    m_browser->setSource(QUrl::fromLocalFile(frontPage), QTextDocument::MarkdownResource);
}

AboutReaction::AboutReaction(QAction* action, QWidget* dialogParent) : Reaction(action), m_parent(dialogParent) {
    action->setObjectName(QStringLiteral("about"));
    updateEnabledState();
}

void AboutReaction::onTriggered() {
    auto* dialog = new AboutDialog(m_parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

UserGuideReaction::UserGuideReaction(QAction* action, QWidget* window) : Reaction(action), m_window(window) {
    action->setObjectName(QStringLiteral("userGuide"));
    action->setShortcut(QKeySequence::HelpContents);
    updateEnabledState();
}

void UserGuideReaction::onTriggered() {
    if (auto* open = m_window->findChild<UserGuideWindow*>(QString(), Qt::FindDirectChildrenOnly)) {
        open->raise();
        open->activateWindow();
        return;
    }
    const QString page = QString::fromStdString(io::userGuidePath().string());
    if (!QFileInfo(page).isFile()) {
        QMessageBox::warning(m_window, tr("User guide"),
                             tr("The user guide is not installed: %1 is missing.").arg(page));
        return;
    }
    auto* guide = new UserGuideWindow(page, m_window);
    guide->show();
}

void populateHelpMenu(QMenu& menu, QWidget& window) {
    addReaction<UserGuideReaction>(&menu, QObject::tr("&User guide"), &window);
    addReaction<AboutReaction>(&menu, QObject::tr("&About Kinema"), &window);
}

}  // namespace kinema::ui
