#include "ui/panels/DeviationPanel.h"

#include <algorithm>

#include <QAction>
#include <QFileInfo>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include "ui/panels/DeviationTableModel.h"
#include "ui/document/Document.h"
#include "ui/panels/JointMappingDialog.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {
namespace {

QString html(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }

/// "1 frame", "36 frames" (plural forms from the translation; English's from translations/kinema_en.ts).
QString framesText(std::size_t n) { return QObject::tr("%n frame(s)", "", static_cast<int>(n)); }

/// "zero at frame 13 of the timeline (--reference-frame 12) · joint mapping legs.json (--mapping)".
QString choicesText(const AnalysisChoices& c) {
    QStringList parts;
    if (c.referenceFrame)
        parts << QObject::tr("zero at frame %1 of the timeline (kinema analyze --reference-frame %2)")
                     .arg(*c.referenceFrame + 1)
                     .arg(*c.referenceFrame);
    if (c.hasMapping())
        parts << QObject::tr("joint mapping %1 (--mapping)")
                     .arg(QFileInfo(QString::fromStdString(c.mappingPath)).fileName().toHtmlEscaped());
    return parts.join(QStringLiteral(" · "));
}

}  // namespace

QString deviationCaption(const MotionAnalysis& a, int shownNotes) {
    QStringList lines;
    lines << QObject::tr("<b>Neutral:</b> %1").arg(html(a.neutralText()));
    const QString chosen = choicesText(a.choices());
    if (!chosen.isEmpty()) lines << QObject::tr("<b>Chosen:</b> %1").arg(chosen);
    // How the roles were found, what is missing, the cross-checks: one line each. The gimbal-lock notes (the
    // last of ClinicalAnalysis::notes(), one long sentence per joint-side) in one line; the tooltip has them all.
    const core::ClinicalAnalysis& c = a.clinical();
    std::vector<std::string> notes = c.roles.messages;
    notes.insert(notes.end(), c.calibration.messages.begin(), c.calibration.messages.end());
    notes.insert(notes.end(), c.calibration.checks.begin(), c.calibration.checks.end());
    const int shown = std::min<int>(shownNotes, static_cast<int>(notes.size()));
    for (int i = 0; i < shown; ++i) lines << QStringLiteral("• %1").arg(html(notes[static_cast<std::size_t>(i)]));
    if (static_cast<int>(notes.size()) > shown)
        lines << QObject::tr("• … %1 more: hover here to read every note").arg(notes.size() - static_cast<std::size_t>(shown));
    QStringList locked;
    for (core::ClinicalJoint j : core::kAllClinicalJoints)
        for (core::Side side : core::kBothSides)
            if (const std::size_t n = a.angles().singularFrames(j, side))
                locked << QStringLiteral("%1 %2").arg(shownJointSide(j, side), framesText(n));
    if (!locked.isEmpty())
        lines << QObject::tr("• within %1° of the Z-X-Y gimbal lock (abduction near ±90°, flexion and rotation "
                             "unreliable there): %2")
                     .arg(core::kSingularityMarginDeg)
                     .arg(locked.join(QStringLiteral(", ")));
    const core::DeviationReport& r = a.report();
    const std::size_t frames = a.angles().frameCount();
    QString range = QObject::tr("frames %1–%2 of %3 analysed").arg(r.firstFrame + 1).arg(r.lastFrame).arg(frames);
    if (r.firstFrame > 0 && r.firstFrame == a.clinical().leadingReferenceFrames)
        range += r.firstFrame == 1 ? QObject::tr(" (the first, a held reference pose, left out)")
                                   : QObject::tr(" (the first %1, a held reference pose, left out)").arg(r.firstFrame);
    QString normsLine = QObject::tr("<b>%1</b>: %2; borderline within %3°, (0, 0) entries ±%4°. Click a cell: its worst frame.")
                            .arg(vocabulary(a.norms().name).toHtmlEscaped(), range)
                            .arg(r.borderlineMarginDeg)
                            .arg(r.zeroToleranceDeg);
    const QString caveat = normSetCaveat(a.norms());
    if (!caveat.isEmpty()) normsLine += QStringLiteral(" <i>%1</i>").arg(caveat.toHtmlEscaped());
    lines << normsLine;
    return lines.join(QStringLiteral("<br>"));
}

QString deviationCaptionDetails(const MotionAnalysis& a) {
    QString tip = QObject::tr("<b>Neutral:</b> %1").arg(html(a.neutralText()));
    const auto& notes = a.notes();
    if (!notes.empty()) {
        tip += QObject::tr("<br><b>Notes:</b>");
        for (const auto& n : notes) tip += QStringLiteral("<br>• %1").arg(html(n));
    }
    const QString caveat = normSetCaveat(a.norms());
    if (!caveat.isEmpty()) tip += QStringLiteral("<br><i>%1</i>").arg(caveat.toHtmlEscaped());
    tip += QObject::tr("<br>The command line gives the same numbers: kinema analyze FILE%1%2 --norms %3")
               .arg(a.choices().referenceFrame ? QStringLiteral(" --reference-frame %1").arg(*a.choices().referenceFrame)
                                               : QString())
               .arg(a.choices().hasMapping() ? QStringLiteral(" --mapping %1").arg(html(a.choices().mappingPath)) : QString())
               .arg(html(a.norms().id));
    return QStringLiteral("<p style='white-space:pre-wrap'>%1</p>").arg(tip);
}

DeviationPanel::DeviationPanel(ViewState* viewState, QWidget* parent)
    : QWidget(parent),
      m_viewState(viewState),
      m_model(new DeviationTableModel(this)),
      m_proxy(new QSortFilterProxyModel(this)),
      m_view(new QTableView(this)),
      m_norms(new QComboBox(this)),
      m_status(new QLabel(this)),
      m_missingRow(new QWidget(this)),
      m_missingText(new QLabel(m_missingRow)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Norm set:"), this));
    m_norms->setObjectName(QStringLiteral("normChooser"));
    QString error;
    for (const auto& n : normLibrary(&error)) {
        m_norms->addItem(vocabulary(n->name), QString::fromStdString(n->id));
        QString tip = QString::fromStdString(n->citation);
        const QString caveat = normSetCaveat(*n);
        if (!caveat.isEmpty())
            tip += QStringLiteral("\n\n") + tr("Kept to compare with the source paper. ") + caveat;
        m_norms->setItemData(m_norms->count() - 1, tip, Qt::ToolTipRole);
    }
    top->addWidget(m_norms, 1);
    auto* copy = new QPushButton(tr("Copy"), this);
    copy->setToolTip(tr("Copy the table as tab-separated text"));
    top->addWidget(copy);
    layout->addLayout(top);

    m_proxy->setSourceModel(m_model);
    m_proxy->setSortRole(DeviationTableModel::kSortRole);
    m_view->setObjectName(QStringLiteral("deviationTable"));
    m_view->setModel(m_proxy);
    m_view->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);  // model order until a click
    m_view->setSortingEnabled(true);
    m_view->setSelectionBehavior(QAbstractItemView::SelectItems);
    m_view->setWordWrap(false);
    m_view->verticalHeader()->hide();
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);
    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->horizontalHeader()->setStretchLastSection(true);
    m_view->setAlternatingRowColors(false);
    // Roles not found: the table then leaves out the joints they carry; say which, and offer the mapping.
    m_missingRow->setObjectName(QStringLiteral("missingRoles"));
    auto* missingLayout = new QHBoxLayout(m_missingRow);
    missingLayout->setContentsMargins(0, 0, 0, 0);
    m_missingText->setObjectName(QStringLiteral("missingRolesText"));
    m_missingText->setWordWrap(true);
    missingLayout->addWidget(m_missingText, 1);
    auto* mapJoints = new QPushButton(tr("Map joints…"), m_missingRow);
    mapJoints->setObjectName(QStringLiteral("mapJointsButton"));
    mapJoints->setToolTip(tr("Choose the joint of each role from a list (Analysis ▸ Map joints…)"));
    missingLayout->addWidget(mapJoints, 0, Qt::AlignTop);
    m_missingRow->hide();
    layout->addWidget(m_missingRow);
    connect(mapJoints, &QPushButton::clicked, this, [this] {
        emit mapJointsRequested();
        if (m_viewState && m_viewState->document().hasContent()) mapJointsReaction(this, m_viewState->document());
    });
    layout->addWidget(m_view, 1);
    m_status->setObjectName(QStringLiteral("deviationCaption"));
    m_status->setWordWrap(true);
    m_status->setTextFormat(Qt::RichText);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setText(error.isEmpty() ? QString() : tr("Norm sets could not be read: %1").arg(error));
    layout->addWidget(m_status);

    auto* copyAction = new QAction(tr("Copy as text"), m_view);
    copyAction->setShortcut(QKeySequence::Copy);
    copyAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_view->addAction(copyAction);
    m_view->setContextMenuPolicy(Qt::ActionsContextMenu);
    connect(copyAction, &QAction::triggered, this, &DeviationPanel::copyAsText);
    connect(copy, &QPushButton::clicked, this, &DeviationPanel::copyAsText);
    connect(m_norms, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
        const QString id = m_norms->itemData(i).toString();
        if (m_viewState) m_viewState->setNormSet(findNormSet(id));
        emit normSetChosen(id);
    });
    connect(m_view, &QTableView::clicked, this, [this](const QModelIndex& proxyIndex) {
        const QModelIndex index = m_proxy->mapToSource(proxyIndex);
        const auto dof = m_model->dofAt(index);
        const auto frame = m_model->worstFrameAt(index);
        if (!dof || !frame) return;
        if (m_viewState) {
            m_viewState->selectDof(*dof);
            m_viewState->setPlaying(false);
            m_viewState->setFrame(*frame);
        }
        emit dofActivated(*dof, *frame);
    });
    if (!viewState) return;
    connect(viewState, &ViewState::selectionChanged, this, &DeviationPanel::showSelection);
    const auto showNormSet = [this] {
        if (const auto n = m_viewState->normSet()) setCurrentNormSet(QString::fromStdString(n->id));
    };
    connect(viewState, &ViewState::normSetChanged, this, showNormSet);
    showNormSet();
}

void DeviationPanel::showSelection() {
    const auto& target = m_viewState->selection().clinical;
    if (target)
        selectJointRow(target->joint, target->side);
    else
        clearJointRow();
}

void DeviationPanel::setAnalysis(std::shared_ptr<const MotionAnalysis> analysis, const QString& failure) {
    if (analysis) {
        m_status->setText(deviationCaption(*analysis));
        m_status->setToolTip(deviationCaptionDetails(*analysis));
    } else {
        const QString why = failure.isEmpty() ? tr("No clinical joints found in this skeleton (or no norm set).") : failure;
        QString text = QStringLiteral("<b>%1</b>").arg(why.toHtmlEscaped().replace(QLatin1Char('\n'), QStringLiteral("<br>")));
        if (why.contains(QStringLiteral("not found")) || why.contains(tr("not found", "as in the analysis's message 'its joints were not found'")))
            text += tr("<br>Analysis ▸ Load joint mapping… names them (docs/file-formats.md, \"Joint mapping JSON\").");
        m_status->setText(text);
        m_status->setToolTip(QString());
    }
    showMissingRoles(analysis.get(), failure);
    m_model->setAnalysis(std::move(analysis));
    if (m_viewState) showSelection();  // the new rows
}

void DeviationPanel::showMissingRoles(const MotionAnalysis* analysis, const QString& failure) {
    std::vector<core::RoleKey> missing;
    if (analysis)
        missing = missingTableRoles(analysis->clinical().roles.roles);
    else if (m_viewState && m_viewState->document().hasContent() && !failure.isEmpty())
        missing = missingTableRoles(currentRoles(m_viewState->document()));
    m_missingText->setText(tr("<b>Joint roles not found:</b> %1. The table leaves out the joints they carry.")
                               .arg(roleList(missing).toHtmlEscaped()));
    m_missingRow->setVisible(!missing.empty());
}

void DeviationPanel::showAnalysing() {
    m_status->setText(tr("Analysing the motion against the norm set; the table fills in when done."));
    m_status->setToolTip(QString());
}

void DeviationPanel::setCurrentNormSet(const QString& id) {
    const int i = m_norms->findData(id);
    if (i >= 0) m_norms->setCurrentIndex(i);
}

void DeviationPanel::selectJointRow(core::ClinicalJoint joint, core::Side side) {
    const int row = m_model->rowOf(joint, side);
    if (row < 0) {
        clearJointRow();
        return;
    }
    const QModelIndex index = m_proxy->mapFromSource(m_model->index(row, DeviationTableModel::kJointColumn));
    m_view->selectionModel()->select(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    m_view->selectionModel()->setCurrentIndex(index, QItemSelectionModel::NoUpdate);
    m_view->scrollTo(index);
}

void DeviationPanel::clearJointRow() { m_view->clearSelection(); }

std::optional<std::pair<core::ClinicalJoint, core::Side>> DeviationPanel::selectedJointRow() const {
    const QModelIndexList rows = m_view->selectionModel()->selectedRows(DeviationTableModel::kJointColumn);
    if (rows.isEmpty()) return std::nullopt;
    const auto dof = m_model->dofAt(m_proxy->mapToSource(rows.front()));
    if (!dof) return std::nullopt;
    return std::pair{dof->joint, dof->side};
}

void DeviationPanel::copyAsText() { QApplication::clipboard()->setText(m_model->toText()); }

}  // namespace kinema::ui
