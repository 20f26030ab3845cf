#pragma once
// Analysis ▸ Map joints…: which joint of the file plays each role (pelvis, left hip, ...), chosen from a
// list when the names do not say. Pre-filled with the roles the analysis uses now; OK makes the choice
// the document's joint mapping (as Load joint mapping… does with a file), Save mapping… writes it as the
// JSON file `kinema analyze --mapping FILE` reads (docs/file-formats.md, "Joint mapping JSON").

#include <map>
#include <vector>

#include <QDialog>

#include "core/JointRoles.h"

class QComboBox;
class QLabel;

namespace kinema::ui {

class Document;

/// The roles the deviation table needs (all but head, toe and clavicle, which no clinical angle uses
/// alone) that `roles` has no joint for, in core::allRoleKeys() order.
std::vector<core::RoleKey> missingTableRoles(const core::JointRoleMap& roles);
/// "left_hip, left_knee" (the role names of the mapping file).
QString roleList(const std::vector<core::RoleKey>& keys);
/// The roles the document's analysis uses (its mapping included); from the names when it has none yet.
core::JointRoleMap currentRoles(const Document& doc);
/// Makes `roles` the document's joint mapping: its JSON text (io::jointMappingToJson) under `path` (the
/// file it was saved to, or a label when it was not). Not undoable (the analysis choices have no undo
/// path). Returns an error sentence, empty when done. Never throws.
QString applyJointRoles(Document& doc, const core::JointRoleMap& roles, const QString& path = {});

/// One combo box per role, listing "(none)" and the skeleton's joints (End Sites left out).
class JointMappingDialog : public QDialog {
    Q_OBJECT
public:
    /// `doc` must have content and outlive the dialog.
    explicit JointMappingDialog(Document& doc, QWidget* parent = nullptr);

    /// The combo box of `key` (object name "role_<name>", e.g. "role_left_hip").
    QComboBox* comboFor(core::RoleKey key) const;
    /// The roles as chosen in the combo boxes.
    core::JointRoleMap roles() const;
    /// Writes the chosen roles to `path` atomically and remembers it as the mapping's path. Returns an
    /// error sentence (the writer's), empty when written.
    QString saveTo(const QString& path);
    /// The file the mapping was last saved to; empty when it was not.
    const QString& savedPath() const { return m_savedPath; }

private:
    void updateMissing();
    void askAndSave();

    Document& m_doc;
    std::map<std::size_t, QComboBox*> m_combos;  ///< by index in core::allRoleKeys()
    QLabel* m_missing;
    QString m_savedPath;
};

/// Opens the dialog over `parent`; OK applies the roles to `doc` (applyJointRoles), with a warning
/// dialog when that fails. Does nothing without content.
void mapJointsReaction(QWidget* parent, Document& doc);

}  // namespace kinema::ui
