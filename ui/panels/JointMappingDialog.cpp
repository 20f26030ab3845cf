#include "ui/panels/JointMappingDialog.h"

#include <algorithm>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGuiApplication>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QVBoxLayout>

#include "io/AtomicFile.h"
#include "io/JointMappingFile.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"

namespace kinema::ui {
namespace {

/// The dialog's preferred height, the room kept free on a smaller screen, and the width beyond the rows'.
constexpr int kPreferredHeightPx = 560;
constexpr int kScreenMarginPx = 80;
constexpr int kExtraWidthPx = 40;

/// The settings key of the folder a mapping was last saved to or loaded from.
const char* const kMappingDirKey = "lastMappingDir";

bool isTableRole(core::Role role) {
    return role != core::Role::Head && role != core::Role::Toe && role != core::Role::Clavicle;
}

}  // namespace

std::vector<core::RoleKey> missingTableRoles(const core::JointRoleMap& roles) {
    std::vector<core::RoleKey> out;
    for (const core::RoleKey& k : roles.missing())
        if (isTableRole(k.role)) out.push_back(k);
    return out;
}

QString roleList(const std::vector<core::RoleKey>& keys) {
    QStringList names;
    for (const core::RoleKey& k : keys) names << QString::fromStdString(core::roleKeyName(k));
    return names.join(QStringLiteral(", "));
}

core::JointRoleMap currentRoles(const Document& doc) {
    if (const auto analysis = doc.analysis()) return analysis->clinical().roles.roles;
    core::JointRoleMap roles = core::findJointRoles(doc.skeleton());
    const AnalysisChoices& c = doc.analysisChoices();
    if (c.hasMapping()) {
        try {
            io::applyJointMappingJson(c.mappingJson, c.mappingPath, doc.skeleton(), roles);
        } catch (const std::exception&) {
            // Checked when it was chosen; the names' roles are the best guess otherwise.
        }
    }
    return roles;
}

QString applyJointRoles(Document& doc, const core::JointRoleMap& roles, const QString& path) {
    if (!doc.hasContent()) return QObject::tr("No motion is open.");
    try {
        const std::string text = io::jointMappingToJson(doc.skeleton(), roles);
        core::JointRoleMap probe;
        io::applyJointMappingJson(text, path.toStdString(), doc.skeleton(), probe);  // as the analysis will read it
        AnalysisChoices c = doc.analysisChoices();
        c.mappingPath = path.isEmpty() ? QObject::tr("made in Map joints…").toStdString() : path.toStdString();
        c.mappingJson = text;
        doc.setAnalysisChoices(c);
        return {};
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
}

JointMappingDialog::JointMappingDialog(Document& doc, QWidget* parent) : QDialog(parent), m_doc(doc) {
    setObjectName(QStringLiteral("jointMappingDialog"));
    setWindowTitle(tr("Map joints"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Choose the joint of the file that plays each role (the joint AT that anatomical "
                                "joint: the hip is the joint whose child is the knee). The list starts with what "
                                "the joint names say."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    auto* form = new QWidget(this);
    auto* rows = new QFormLayout(form);
    const core::Skeleton& skeleton = doc.skeleton();
    const core::JointRoleMap found = currentRoles(doc);
    const std::vector<core::RoleKey> keys = core::allRoleKeys();
    for (std::size_t i = 0; i < keys.size(); ++i) {
        auto* combo = new QComboBox(form);
        const std::string name = core::roleKeyName(keys[i]);
        combo->setObjectName(QStringLiteral("role_") + QString::fromStdString(name));
        combo->addItem(tr("(none)"), -1);
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const core::Joint& joint = skeleton.joint(j);
            if (joint.isEndSite) continue;
            combo->addItem(QString::fromStdString(joint.name), j);
        }
        combo->setCurrentIndex(std::max(0, combo->findData(found.joint(keys[i]))));
        connect(combo, qOverload<int>(&QComboBox::currentIndexChanged), this, &JointMappingDialog::updateMissing);
        rows->addRow(QString::fromStdString(name), combo);
        m_combos[i] = combo;
    }
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(form);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll, 1);

    m_missing = new QLabel(this);
    m_missing->setObjectName(QStringLiteral("mappingMissing"));
    m_missing->setWordWrap(true);
    layout->addWidget(m_missing);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    QPushButton* save = buttons->addButton(tr("Save mapping…"), QDialogButtonBox::ActionRole);
    save->setObjectName(QStringLiteral("saveMapping"));
    save->setToolTip(tr("Write these roles as a joint mapping file (kinema analyze --mapping FILE reads it)"));
    buttons->button(QDialogButtonBox::Ok)->setObjectName(QStringLiteral("applyMapping"));
    connect(save, &QPushButton::clicked, this, &JointMappingDialog::askAndSave);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    updateMissing();
    // Tall enough for most roles, never taller than the screen (the list scrolls; the buttons stay visible).
    const QScreen* screen = parent ? parent->screen() : QGuiApplication::primaryScreen();
    const int available = screen ? screen->availableGeometry().height() - kScreenMarginPx : kPreferredHeightPx;
    resize(sizeHint().width() + kExtraWidthPx, std::min(kPreferredHeightPx, available));
}

QComboBox* JointMappingDialog::comboFor(core::RoleKey key) const {
    const std::vector<core::RoleKey> keys = core::allRoleKeys();
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (keys[i].role == key.role && (keys[i].side == key.side || !core::isSided(key.role))) return m_combos.at(i);
    return nullptr;
}

core::JointRoleMap JointMappingDialog::roles() const {
    core::JointRoleMap out;
    const std::vector<core::RoleKey> keys = core::allRoleKeys();
    for (const auto& [i, combo] : m_combos) out.set(keys[i], combo->currentData().toInt());
    return out;
}

QString JointMappingDialog::saveTo(const QString& path) {
    try {
        io::writeFileAtomically(path.toStdString(), io::jointMappingToJson(m_doc.skeleton(), roles()));
        m_savedPath = path;
        return {};
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
}

void JointMappingDialog::updateMissing() {
    const std::vector<core::RoleKey> missing = missingTableRoles(roles());
    m_missing->setText(missing.empty() ? tr("Every role the table needs has a joint.")
                                       : tr("Still without a joint: %1.").arg(roleList(missing)));
}

void JointMappingDialog::askAndSave() {
    QSettings settings;
    const QString fallback =
        m_doc.filePath().isEmpty() ? QDir::homePath() : QFileInfo(m_doc.filePath()).absolutePath();
    const QString dir = settings.value(QLatin1String(kMappingDirKey), fallback).toString();
    const QString suggested = QDir(dir).filePath(
        (m_doc.filePath().isEmpty() ? QStringLiteral("motion") : QFileInfo(m_doc.filePath()).completeBaseName()) +
        QStringLiteral(".mapping.json"));
    const QString path = QFileDialog::getSaveFileName(this, tr("Save joint mapping"), suggested,
                                                      tr("Joint mapping (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    settings.setValue(QLatin1String(kMappingDirKey), QFileInfo(path).absolutePath());
    const QString error = saveTo(path);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Joint mapping not saved"), error);
}

void mapJointsReaction(QWidget* parent, Document& doc) {
    if (!doc.hasContent()) return;
    JointMappingDialog dialog(doc, parent);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString error = applyJointRoles(doc, dialog.roles(), dialog.savedPath());
    if (!error.isEmpty()) QMessageBox::warning(parent, QObject::tr("Joint mapping not applied"), error);
}

}  // namespace kinema::ui
