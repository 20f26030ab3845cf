# The command-line front end as a library, so tests can call it in-process. Sources are listed, not globbed.
set(KINEMA_CLI_SOURCES
  AngleInput.h
  Cli.h Cli.cpp
  CmdAnalyze.cpp
  CmdAngles.cpp
  CmdBake.cpp
  CmdConvert.cpp
  CmdDemo.cpp
  CmdDevices.cpp
  CmdEmulate.cpp
  CmdFit.cpp
  CmdGait.cpp
  CmdInfo.cpp
  CmdNorms.cpp
  CmdPositions.cpp
  CmdRecord.cpp
  DesktopStart.h DesktopStart.cpp
  FrameSelection.h FrameSelection.cpp
  Translate.h Translate.cpp)
list(TRANSFORM KINEMA_CLI_SOURCES PREPEND cli/)
add_library(kinema_cli STATIC ${KINEMA_CLI_SOURCES})
target_include_directories(kinema_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_cli PUBLIC kinema_io CLI11::CLI11 PRIVATE kinema_warnings)

add_executable(kinema main.cpp)
target_link_libraries(kinema PRIVATE kinema_cli kinema_warnings)
if(KINEMA_BUILD_UI)
  # The drawing commands (report, snapshot, animate): the command line over the desktop program's views.
  add_library(kinema_cli_render STATIC
    render/RenderCommands.h render/RenderCommands.cpp render/RenderSession.h render/RenderSession.cpp
    render/CmdReport.cpp
    render/CmdSnapshot.cpp render/CmdAnimate.cpp render/ImageCommands.h render/ImageCommands.cpp)
  target_link_libraries(kinema_cli_render PUBLIC kinema_cli kinema_ui PRIVATE kinema_warnings)
  target_link_libraries(kinema PRIVATE kinema_cli_render kinema_ui)
  target_compile_definitions(kinema PRIVATE KINEMA_HAVE_UI=1)
endif()
