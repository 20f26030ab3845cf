#include "ui/app/StartPage.h"

#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QStyle>
#include <QVBoxLayout>

#include "io/DemoGaits.h"
#include "ui/app/RecentFiles.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

namespace {
constexpr int kPageMaxWidth = 760;     ///< logical pixels: the column of choices stays readable on a wide screen
constexpr double kTitleScale = 1.6;    ///< the page's title, relative to the application font
constexpr int kRecentRowsShown = 6;    ///< the recent list's height in rows before it scrolls

QLabel* heading(const QString& text, double scale, QWidget* parent) {
    auto* label = new QLabel(text, parent);
    QFont f = label->font();
    f.setBold(true);
    if (f.pointSizeF() > 0) f.setPointSizeF(f.pointSizeF() * scale);
    label->setFont(f);
    return label;
}
}  // namespace

StartPage::StartPage(RecentFiles& recent, QWidget* parent)
    : QWidget(parent), m_recent(recent), m_message(new QLabel(this)), m_recentList(new QListWidget(this)),
      m_noRecent(new QLabel(tr("No file opened yet."), this)) {
    setObjectName(QStringLiteral("startPage"));
    setAutoFillBackground(true);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);
    auto* inner = new QWidget(scroll);
    auto* centring = new QHBoxLayout(inner);
    auto* column = new QWidget(inner);
    column->setMaximumWidth(kPageMaxWidth);
    centring->addStretch(1);
    centring->addWidget(column, 100);
    centring->addStretch(1);
    scroll->setWidget(inner);

    auto* layout = new QVBoxLayout(column);
    layout->addWidget(heading(tr("No motion is open"), kTitleScale, column));
    m_message->setObjectName(QStringLiteral("startPageMessage"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->hide();
    layout->addWidget(m_message);
    auto* open = new QPushButton(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("Open a motion or gait curve set…"), column);
    open->setObjectName(QStringLiteral("startOpen"));
    connect(open, &QPushButton::clicked, this, &StartPage::openFileRequested);
    auto* openRow = new QHBoxLayout;
    openRow->addWidget(open);
    openRow->addStretch(1);
    layout->addLayout(openRow);

    layout->addSpacing(open->sizeHint().height() / 2);
    layout->addWidget(heading(tr("Recent files"), 1.0, column));
    m_recentList->setObjectName(QStringLiteral("startRecent"));
    m_recentList->setFixedHeight(m_recentList->fontMetrics().height() * (kRecentRowsShown + 1));
    connect(m_recentList, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        emit openRecentRequested(item->data(Qt::UserRole).toString());
    });
    layout->addWidget(m_recentList);
    layout->addWidget(m_noRecent);

    layout->addSpacing(open->sizeHint().height() / 2);
    layout->addWidget(heading(tr("Demo gaits"), 1.0, column));
    addDemos(*layout);
    layout->addStretch(1);

    connect(&recent, &RecentFiles::changed, this, &StartPage::showRecentFiles);
    showRecentFiles();
}

void StartPage::setMessage(const QString& message) {
    m_message->setText(message);
    m_message->setVisible(!message.isEmpty());
}

QString StartPage::message() const { return m_message->text(); }

void StartPage::showRecentFiles() {
    m_recentList->clear();
    for (const QString& path : m_recent.files()) {
        auto* item = new QListWidgetItem(QStringLiteral("%1 — %2").arg(QFileInfo(path).fileName(), QFileInfo(path).absolutePath()),
                                         m_recentList);
        item->setData(Qt::UserRole, path);
        item->setToolTip(path);
    }
    m_recentList->setVisible(m_recentList->count() > 0);
    m_noRecent->setVisible(m_recentList->count() == 0);
}

void StartPage::addDemos(QVBoxLayout& layout) {
    auto* grid = new QGridLayout;
    grid->setColumnStretch(1, 1);
    int row = 0;
    try {
        for (const io::DemoGaitInfo& d : io::demoGaits()) {
            const QString name = QString::fromStdString(d.name);
            auto* button = new QPushButton(vocabulary(d.title), this);
            button->setObjectName(QStringLiteral("startDemo-%1").arg(name));
            connect(button, &QPushButton::clicked, this, [this, name] { emit openDemoRequested(name); });
            auto* description = new QLabel(vocabulary(d.description), this);
            description->setWordWrap(true);
            grid->addWidget(button, row, 0, Qt::AlignTop);
            grid->addWidget(description, row, 1);
            ++row;
        }
    } catch (const std::exception& e) {  // a broken resources folder: say so, offer nothing
        grid->addWidget(new QLabel(tr("The demos are unavailable: %1").arg(QString::fromStdString(e.what())), this), 0, 0, 1, 2);
    }
    layout.addLayout(grid);
}

}  // namespace kinema::ui
