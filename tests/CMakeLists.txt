find_package(GTest REQUIRED)
include(GoogleTest)

# Where the real captures and Blender's reference positions live (never copied into the repo).
set(KINEMA_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "shared/data with bvh/ and reference/")
get_filename_component(KINEMA_SHARED_DATA_DIR "${KINEMA_SHARED_DATA_DIR}" ABSOLUTE)

# One test executable per folder; the folder name is its CTest label.
function(kinema_test_suite folder)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
  if(NOT sources)
    return()
  endif()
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
    gtest_discover_tests(${target} TEST_FILTER "-Gl*" DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS "ui" ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    gtest_discover_tests(${target} TEST_FILTER "Gl*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "ui-gl")
    return()
  endif()
  # One label per suite: a list value would be split by the discovery script.
  set(label ${folder})
  if(ARG_LABELS)
    set(label ${ARG_LABELS})
  endif()
  gtest_discover_tests(${target} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
endfunction()

kinema_test_suite(core LIBS kinema_core)
kinema_test_suite(io LIBS kinema_io)
kinema_test_suite(cli LIBS kinema_cli)
kinema_test_suite(realdata LIBS kinema_cli LABELS real-data)
if(KINEMA_BUILD_UI)
  # OpenImageIO through pkg-config (its CMake config names a missing /usr/include/opencv4).
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  # kinema_cli: the program's table is checked against `kinema analyze` run in-process.
  kinema_test_suite(ui LIBS kinema_ui kinema_cli)
endif()
