find_package(GTest REQUIRED)
include(GoogleTest)

# Where the real captures and Blender's reference positions live (never copied into the repo).
set(KINEMA_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "shared/data with bvh/ and reference/")
get_filename_component(KINEMA_SHARED_DATA_DIR "${KINEMA_SHARED_DATA_DIR}" ABSOLUTE)

# Under a sanitizer the ui tests read the suppressions for the libraries that are not instrumented (Qt,
# Mesa, dbus: each line of the files says why), appended to whatever options the caller set (the
# sanitizers take ':' as a separator, also a leading one), so that `ctest` in build/asan or build/tsan
# needs no set-up. Under TSan the accesses of uninstrumented libraries are not checked
# (ignore_noninstrumented_modules; tests/tsan.supp says why). Under ASan the widget tests unwind every allocation fully: the offscreen platform's
# leak is only named deep in the stack, below Qt frames the fast unwinder cannot cross (no frame
# pointers); about twice as slow. Not the OpenGL tests: the full unwinder deadlocks in Mesa's threads.
set(KINEMA_SANITIZER_UI_ENV)
set(KINEMA_SANITIZER_GL_ENV)
if(KINEMA_SANITIZE STREQUAL "thread")
  set(KINEMA_SANITIZER_UI_ENV ENVIRONMENT_MODIFICATION
    "TSAN_OPTIONS=string_append::suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp:ignore_noninstrumented_modules=1")
  set(KINEMA_SANITIZER_GL_ENV ${KINEMA_SANITIZER_UI_ENV})
elseif(KINEMA_SANITIZE STREQUAL "address" OR KINEMA_SANITIZE STREQUAL "ON")
  set(KINEMA_SANITIZER_UI_ENV ENVIRONMENT_MODIFICATION
    "LSAN_OPTIONS=string_append::suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:fast_unwind_on_malloc=0")
  set(KINEMA_SANITIZER_GL_ENV ENVIRONMENT_MODIFICATION
    "LSAN_OPTIONS=string_append::suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

# One test executable per folder, from the FILES listed (not globbed: a new test file is added here); the
# folder name is its CTest label.
function(kinema_test_suite folder)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS;FILES" ${ARGN})
  list(TRANSFORM ARG_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/ OUTPUT_VARIABLE sources)
  set(target kinema_${folder}_tests)
  add_executable(${target} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/TestData.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/Reparameterise.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main kinema_warnings)
  target_compile_definitions(${target} PRIVATE
    KINEMA_SHARED_DATA_DIR="${KINEMA_SHARED_DATA_DIR}"
    KINEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KINEMA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  if(folder STREQUAL "ui")
    # Widget tests run on the offscreen platform; tests named Gl* need OpenGL: run them under xvfb-run -a.
    # One label each ("ui-gl" matches both `ctest -L ui` and `ctest -L gl`): a list value would be split
    # by the discovery script.
    target_link_libraries(${target} PRIVATE PkgConfig::OIIO Qt5::Test)
    # The program itself, for the tests that run it as a user would (without a display, ...).
    target_compile_definitions(${target} PRIVATE KINEMA_EXECUTABLE="$<TARGET_FILE:kinema>")
    add_dependencies(${target} kinema)
    gtest_discover_tests(${target} TEST_FILTER "-Gl*" DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS "ui" ENVIRONMENT "QT_QPA_PLATFORM=offscreen" ${KINEMA_SANITIZER_UI_ENV})
    gtest_discover_tests(${target} TEST_FILTER "Gl*" DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS "ui-gl" ${KINEMA_SANITIZER_GL_ENV})
    # The panels' readability again at the classroom's scale factors (the discovered run is at 1).
    foreach(scale 1.5 2)
      add_test(NAME ui.GlPanelReadability.scale${scale}
        COMMAND ${target} --gtest_filter=GlPanelReadabilityTest.*)
      set_tests_properties(ui.GlPanelReadability.scale${scale} PROPERTIES LABELS "ui-gl"
        ENVIRONMENT "QT_SCALE_FACTOR=${scale}" ${KINEMA_SANITIZER_GL_ENV})
    endforeach()
    return()
  endif()
  # One label per suite: a list value would be split by the discovery script.
  set(label ${folder})
  if(ARG_LABELS)
    set(label ${ARG_LABELS})
  endif()
  gtest_discover_tests(${target} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
endfunction()

kinema_test_suite(core LIBS kinema_core FILES
  ClinicalAnglesTest.cpp ColumnRangesTest.cpp CurveAnalysisTest.cpp CurveBakeTest.cpp CurveEditTest.cpp CurveFitTest.cpp
  CurveSetTest.cpp CurveTest.cpp CurveTestSupport.h DefaultSkeletonTest.cpp DeviationAnalysisTest.cpp
  EditLayerTest.cpp EscapeTest.cpp ForwardKinematicsTest.cpp GaitCyclesTest.cpp GaitEventsTest.cpp JointRolesShapeTest.cpp JointRolesTest.cpp LayerRuleTest.cpp
  MotionAnalysisTest.cpp NormSetTest.cpp RotationTest.cpp RoundingTest.cpp ShoulderIsbTest.cpp
  GaitDeviationTest.cpp GaitKinematicsTest.cpp GaitScoresTest.cpp TranslateTest.cpp)
kinema_test_suite(io LIBS kinema_io PkgConfig::OIIO FILES
  BvhErrorTest.cpp BvhReaderTest.cpp BvhWriterTest.cpp ClinicalSignsTest.cpp CurveSetFileTest.cpp
  DemoGaitsTest.cpp GaitEventsFileTest.cpp ImageFileTest.cpp JsonErrorsTest.cpp JsonTextTest.cpp NormSetFileTest.cpp
  GaitBandFileTest.cpp GaitSchwartzMappingTest.cpp IoTranslateTest.cpp ResourcePathsTest.cpp)
# The JSON readers' fuzz targets (tests/fuzz/<Name>Fuzz.cpp) over their seed corpora (tests/fuzz/corpus/<dir>/,
# made by Kinema: fitted curve sets, `kinema norms --show`, and broken copies of them) as ordinary tests:
# each target linked with tests/fuzz/FuzzSeedMain.cpp instead of libFuzzer. tools/fuzz.sh builds the same
# targets with libFuzzer to search beyond the seeds.
foreach(fuzz CurveSet:cset NormSet:norms JointMapping:mapping)
  string(REPLACE ":" ";" fuzz ${fuzz})
  list(GET fuzz 0 name)
  list(GET fuzz 1 dir)
  add_executable(kinema_fuzz_seeds_${dir} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}Fuzz.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/FuzzSeedMain.cpp)
  target_include_directories(kinema_fuzz_seeds_${dir} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(kinema_fuzz_seeds_${dir} PRIVATE kinema_io kinema_warnings)
  add_test(NAME fuzz.${name}Seeds COMMAND kinema_fuzz_seeds_${dir} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${dir})
  set_tests_properties(fuzz.${name}Seeds PROPERTIES LABELS io)
endforeach()
# The suit: protocol, emulator, calibration, solver, transports, acquisition thread, recording.
kinema_test_suite(suit LIBS kinema_io FILES
  SuitProtocolTest.cpp SuitAssemblerTest.cpp SuitEmulatorTest.cpp
  SuitCalibrationTest.cpp SuitSolverTest.cpp SuitRoundTripTest.cpp
  SuitTransportTest.cpp SuitAcquisitionTest.cpp SuitRecorderTest.cpp)
kinema_test_suite(cli LIBS kinema_cli FILES
  AnglesCliTest.cpp BakeFitCliTest.cpp FoundationCliTest.cpp GaitCliTest.cpp SuitCliTest.cpp SuitRecordCliTest.cpp)
if(KINEMA_BUILD_UI)
  # `kinema WORD` that is not a command, run as the real program (tests/cli/DesktopStartCliTest.cpp).
  target_sources(kinema_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli/DesktopStartCliTest.cpp)
  target_compile_definitions(kinema_cli_tests PRIVATE KINEMA_EXECUTABLE="$<TARGET_FILE:kinema>")
  add_dependencies(kinema_cli_tests kinema)
endif()
kinema_test_suite(realdata LIBS kinema_cli LABELS real-data FILES
  AnalyzeTextTest.cpp AngleInvarianceTest.cpp BlenderReferenceTest.cpp FitBakeRealTest.cpp
  FlavourEquivalenceTest.cpp GaitDemosTest.cpp GaitEventsRealTest.cpp GaitSyntheticTest.cpp RealFilesInfoTest.cpp ReparameteriseTest.cpp RoundTripTest.cpp
  WalkingAnglesTest.cpp
  GaitVariablesRealTest.cpp)
if(KINEMA_BUILD_UI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  # kinema_cli: the program's table is checked against `kinema analyze` run in-process.
  # kinema_cli_render: the drawing commands (report, snapshot, animate) run in-process.
  kinema_test_suite(ui LIBS kinema_ui kinema_ui_scene_internals kinema_cli kinema_cli_render FILES
    AcquisitionPanelTest.cpp
    AnalysisUpdaterTest.cpp
    ChartCursorKeysTest.cpp
    ChartCycleAxisTest.cpp
    ChartDenseCurveTest.cpp
    ChartMenuTest.cpp
    ChartViewTest.cpp
    ClinicalPipelineTest.cpp
    DemoChart.h
    DeviationTableModelTest.cpp
    DocumentTest.cpp
    EditDuringAnalysisTest.cpp
    EditRangeTest.cpp
    FileInfoPanelTest.cpp
    FileLoaderTest.cpp
    FrameNumberingTest.cpp
    GaitViewsTest.cpp
    GlBodyPartTest.cpp
    GlImageExportTest.cpp
    GlMainWindowTest.cpp
    GlPanelReadabilityTest.cpp
    GlReportTest.cpp
    GlSaveStateTest.cpp
    GlSceneCameraTest.cpp
    GlSceneFramingTest.cpp
    GlSceneImageTest.cpp
    GlSceneMeshPartTest.cpp
    GlSceneSelectionTest.cpp
    GlSceneStaticRootTest.cpp
    GlSceneTrunkTest.cpp
    GlSceneZoomTest.cpp
    GlScreenshotTest.cpp
    GlSettingsRestartTest.cpp
    GlStartPageTest.cpp
    GlTeachingWalkthroughTest.cpp
    GlTranslationTest.cpp
    GlWindowLayoutTest.cpp
    HelpReactionsTest.cpp
    ImageExportTest.cpp
    JointEditorTest.cpp
    JointMappingDialogTest.cpp
    PresentationTest.cpp
    ReactionTest.cpp
    SanitizerSupport.cpp
    StartPageTest.cpp
    TimelineTest.cpp
    ToolTipShortcutTest.cpp
    UiTestSupport.cpp
    UiTestSupport.h
    ViewStateTest.cpp
    WindowFitTest.cpp
    WindowTestSupport.h)
endif()

# The install test (tests/install/install-test.sh): cmake --install into a temporary prefix, moved elsewhere,
# the installed program run with the source and build trees hidden. The default build only: the sanitizer
# builds test the code, not the install (and their binaries would need the sanitizer runtime's options).
if(KINEMA_BUILD_UI AND NOT KINEMA_SANITIZE)
  add_test(NAME install.relocatable
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/install-test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.relocatable PROPERTIES LABELS install TIMEOUT 300)
endif()

# The one X server of the whole run (tools/test.sh) keeps its state between clients (-noreset): the
# Gl* tests connect to it one after another from two parallel jobs (tests/display/no-reset-test.sh).
if(KINEMA_BUILD_UI AND NOT KINEMA_SANITIZE)
  add_test(NAME display.noResetBetweenClients COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/display/no-reset-test.sh)
  set_tests_properties(display.noResetBetweenClients PROPERTIES LABELS display TIMEOUT 60)
endif()

# The suit's real hidapi code path without hardware (docs/suit-protocol.md): io/SuitHid.cpp over Debian's
# libhidapi-hidraw, whose open(), ioctl() and udev_* calls bind to tests/hid/FakeHidraw.cpp's definitions
# (symbol interposition in this executable only, hence its own suite; label "hid"). Not built under a
# sanitizer: the sanitizers interpose open() and ioctl() themselves (tools/test.sh runs the sanitizer
# suites by label, which leaves "hid" out anyway).
if(KINEMA_SANITIZE STREQUAL "" OR KINEMA_SANITIZE STREQUAL "OFF")
  # kinema_cli (over kinema_io): `kinema devices` with a suit plugged in.
  kinema_test_suite(hid LIBS kinema_cli ${CMAKE_DL_LIBS} FILES
    FakeHidraw.h FakeHidraw.cpp HidDevicesCliTest.cpp HidImportTest.cpp HidTransportTest.cpp)
endif()
