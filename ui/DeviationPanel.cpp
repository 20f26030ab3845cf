#include "ui/DeviationPanel.h"

#include <QAction>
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

#include "ui/DeviationTableModel.h"
#include "ui/MotionAnalysis.h"
#include "ui/NormLibrary.h"

namespace kinema::ui {

DeviationPanel::DeviationPanel(QWidget* parent)
    : QWidget(parent),
      m_model(new DeviationTableModel(this)),
      m_proxy(new QSortFilterProxyModel(this)),
      m_view(new QTableView(this)),
      m_norms(new QComboBox(this)),
      m_status(new QLabel(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Norm set:"), this));
    m_norms->setObjectName(QStringLiteral("normChooser"));
    QString error;
    for (const auto& n : normLibrary(&error)) {
        m_norms->addItem(QString::fromStdString(n->name), QString::fromStdString(n->id));
        m_norms->setItemData(m_norms->count() - 1, QString::fromStdString(n->citation), Qt::ToolTipRole);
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
    layout->addWidget(m_view, 1);
    m_status->setWordWrap(true);
    m_status->setText(error.isEmpty() ? QString() : tr("Norm sets could not be read: %1").arg(error));
    layout->addWidget(m_status);

    auto* copyAction = new QAction(tr("Copy as text"), m_view);
    copyAction->setShortcut(QKeySequence::Copy);
    copyAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_view->addAction(copyAction);
    m_view->setContextMenuPolicy(Qt::ActionsContextMenu);
    connect(copyAction, &QAction::triggered, this, &DeviationPanel::copyAsText);
    connect(copy, &QPushButton::clicked, this, &DeviationPanel::copyAsText);
    connect(m_norms, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { emit normSetChosen(m_norms->itemData(i).toString()); });
    connect(m_view, &QTableView::clicked, this, [this](const QModelIndex& proxyIndex) {
        const QModelIndex index = m_proxy->mapToSource(proxyIndex);
        const auto dof = m_model->dofAt(index);
        const auto frame = m_model->worstFrameAt(index);
        if (dof && frame) emit dofActivated(*dof, *frame);
    });
}

void DeviationPanel::setAnalysis(std::shared_ptr<const MotionAnalysis> analysis) {
    if (analysis) {
        m_status->setText(tr("%1 — borderline within %2°, (0, 0) entries ±%3°. Click a cell: worst frame.")
                              .arg(QString::fromStdString(analysis->norms().name))
                              .arg(analysis->report().borderlineMarginDeg)
                              .arg(analysis->report().zeroToleranceDeg));
    } else {
        m_status->setText(tr("No clinical joints found in this skeleton (or no norm set)."));
    }
    m_model->setAnalysis(std::move(analysis));
}

void DeviationPanel::showAnalysing() {
    m_status->setText(tr("Analysing the motion against the norm set; the table fills in when done."));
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
