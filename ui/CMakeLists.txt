# The desktop program (Qt Widgets + VTK), one static library per room (docs/architecture.md, "Rooms"):
#   document  the model beside core: document, view state, playback, loading, analysis, undo commands
#   scene     the 3D view; the only room with VTK (linked privately: no other room can include it)
#   panels    the Qt views of the document: deviation table, joint editor, file info, timeline
#   chart     the joint-angle chart and its Bézier editing
#   gait      the gait views: the Gait panel (parameters, scores), the cycle view (4x3 page), the event strip
#   acquisition  the suit: device list, calibration, live traces, recording (io/SuitSession.h)
#   report    the PDF report and the image exports (PNG/JPEG/TIFF, frame sequences, GIF): draws the other views
#   app       the main window, menus as reactions, recent files, start-up: composes the rest
# A room includes only the rooms listed before it that it links; tests/core/LayerRuleTest checks it.
# Sources are listed, not globbed: a new file is added here, in its room.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
# Debian's VTK 9.1 config needs the MPI::MPI_C target (hence C in project() and MPI first).
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  GUISupportQt RenderingOpenGL2 RenderingCore RenderingFreeType RenderingAnnotation
  FiltersSources FiltersGeneral FiltersCore InteractionStyle IOGeometry IOImport CommonCore CommonDataModel)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# room: the library kinema_ui_<room> from ui/<room>/ FILES..., linking LIBS publicly.
function(kinema_ui_room room)
  cmake_parse_arguments(ARG "" "" "FILES;LIBS" ${ARGN})
  list(TRANSFORM ARG_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${room}/)
  add_library(kinema_ui_${room} STATIC ${ARG_FILES})
  target_include_directories(kinema_ui_${room} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(kinema_ui_${room} PUBLIC ${ARG_LIBS} PRIVATE kinema_warnings)
endfunction()

kinema_ui_room(document LIBS kinema_io Qt5::Widgets Qt5::Concurrent FILES
  AnalysisChoices.h
  AnalysisUpdater.h AnalysisUpdater.cpp
  Document.h Document.cpp
  EditCommand.h EditCommand.cpp
  FileLoader.h FileLoader.cpp
  MotionAnalysis.h MotionAnalysis.cpp
  NormLibrary.h NormLibrary.cpp
  Playback.h Playback.cpp
  RangeStateStyle.h RangeStateStyle.cpp
  ReportFields.h
  SetChannelValuesCommand.h SetChannelValuesCommand.cpp
  SetDofCurveCommand.h SetDofCurveCommand.cpp
  SetGaitSetCommand.h SetGaitSetCommand.cpp
  GaitModel.h GaitModel.cpp
  Language.h Language.cpp
  SetGaitEventsCommand.h SetGaitEventsCommand.cpp
  UndoCommandIds.h
  ViewState.h ViewState.cpp
  ViewStyle.h
  Vocabulary.h Vocabulary.cpp)

kinema_ui_room(scene LIBS kinema_ui_document FILES
  Scene.h Scene.cpp SceneImpl.h SceneCamera.cpp SceneOffscreen.cpp SceneSelection.cpp
  SceneAccess.h
  SceneBodies.h SceneBodies.cpp
  SceneDocument.h SceneDocument.cpp
  SceneMeshBody.cpp
  SceneTrunk.h SceneTrunk.cpp
  SceneVersion.h SceneVersion.cpp
  SceneView.h SceneView.cpp)
target_link_libraries(kinema_ui_scene PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS kinema_ui_scene MODULES ${VTK_LIBRARIES})

kinema_ui_room(panels LIBS kinema_ui_document FILES
  DeviationPanel.h DeviationPanel.cpp
  DeviationTableModel.h DeviationTableModel.cpp
  FileInfoPanel.h FileInfoPanel.cpp
  JointEditor.h JointEditor.cpp
  FrameSlider.h FrameSlider.cpp JointMappingDialog.h JointMappingDialog.cpp
  TimelineWidget.h TimelineWidget.cpp)

kinema_ui_room(chart LIBS kinema_ui_document FILES
  ChartView.h ChartView.cpp
  ChartCursors.cpp ChartCycleAxis.cpp ChartDenseCurve.cpp ChartDenseCurve.h ChartEditing.cpp ChartGaitEvents.cpp ChartKeys.cpp ChartPainting.cpp ChartSupport.h)

kinema_ui_room(gait LIBS kinema_ui_document FILES
  CycleView.h CycleView.cpp
  GaitEventStrip.h GaitEventStrip.cpp
  GaitPanel.h GaitPanel.cpp)

kinema_ui_room(acquisition LIBS kinema_ui_document FILES
  AcquisitionModel.h AcquisitionModel.cpp
  AcquisitionPanel.h AcquisitionPanel.cpp
  LiveTraces.h LiveTraces.cpp)

kinema_ui_room(report LIBS kinema_ui_scene kinema_ui_panels kinema_ui_chart kinema_ui_gait kinema_ui_document FILES
  ReportWriter.h ReportWriter.cpp
  ReportDialog.h ReportDialog.cpp
  ReportPages.h ReportPages.cpp ReportGaitPages.cpp ReportDrawing.h
  ImageExport.h ImageExport.cpp)

kinema_ui_room(app LIBS kinema_ui_report kinema_ui_acquisition kinema_ui_scene kinema_ui_panels kinema_ui_chart kinema_ui_gait kinema_ui_document FILES
  AcquisitionReactions.h AcquisitionReactions.cpp
  AnalysisReactions.h AnalysisReactions.cpp
  ChartReactions.h ChartReactions.cpp
  DesktopApp.h DesktopApp.cpp
  DesktopScreenshot.h DesktopScreenshot.cpp
  ExportReactions.h ExportReactions.cpp
  GaitReactions.h GaitReactions.cpp
  HelpReactions.h HelpReactions.cpp
  MainWindow.h MainWindow.cpp
  Reaction.h Reaction.cpp
  Reactions.h Reactions.cpp
  RecentFiles.h RecentFiles.cpp
  ReportReactions.h ReportReactions.cpp
  SettingsDialog.h SettingsDialog.cpp
  StartPage.h StartPage.cpp
  ViewReactions.h ViewReactions.cpp
  WindowReactions.h WindowReactions.cpp)
target_sources(kinema_ui_app PRIVATE ${PROJECT_SOURCE_DIR}/resources/ui/kinema_ui.qrc)
# Help > About names the program's licence (the top-level CMakeLists.txt, KINEMA_LICENCE).
set_property(SOURCE app/HelpReactions.cpp APPEND PROPERTY COMPILE_DEFINITIONS KINEMA_LICENCE="${KINEMA_LICENCE}")

# The whole desktop program, for the executable, the tests and the benchmarks.
add_library(kinema_ui INTERFACE)
target_link_libraries(kinema_ui INTERFACE kinema_ui_app)

# VTK for the scene's own tests, which look inside it (its renderer, its camera); nothing else links it.
add_library(kinema_ui_scene_internals INTERFACE)
target_link_libraries(kinema_ui_scene_internals INTERFACE kinema_ui_scene ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS kinema_ui_scene_internals MODULES ${VTK_LIBRARIES})
