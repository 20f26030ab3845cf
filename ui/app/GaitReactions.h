#pragma once
// The Gait menu's actions (ui/app/Reaction.h): compare with another session of the patient, clear it, load
// a lab's normal bands or go back to the shipped ones, detect the events again (dropping the edited ones),
// copy or save the cycle view as an image.

class QMenu;
class QWidget;

namespace kinema::ui {

class CycleView;
class Document;
class GaitModel;

/// Fills the Gait menu; dialogs open over `parent`.
void populateGaitMenu(QMenu& menu, GaitModel& model, Document& document, CycleView& cycles, QWidget* parent);

}  // namespace kinema::ui
