#pragma once
// The ids of Kinema's undo commands, in one place (Tiled's undocommands.h): QUndoCommand::id() of every
// command returns one of these, so which commands may merge is explicit. QUndoStack merges a pushed command
// into the one on top only when both have the same id (not -1) and the top one's mergeWith() accepts; the
// edit commands accept only steps of the same gesture (a gesture id shared by the wheel steps of one field,
// the moves of one drag), of the same channels, over frames that overlap or touch.

namespace kinema::ui {

enum UndoCommandId : int {
    kUndoNoMerge = -1,          ///< Qt's default id: never merges
    kUndoSetChannelValues = 1,  ///< SetChannelValuesCommand: the joint editor's value at one frame
    kUndoSetDofCurve = 2,       ///< SetDofCurveCommand: a curve of one DOF over a span of frames (the chart)
    kUndoSetGaitSet = 3,        ///< SetGaitSetCommand: the gait's curve set edited (the chart on a demo)
    kUndoSetGaitEvents = 4,     ///< SetGaitEventsCommand: gait events moved, added or deleted (never merge)
};

}  // namespace kinema::ui
