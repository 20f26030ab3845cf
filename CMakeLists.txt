cmake_minimum_required(VERSION 3.22)
# C is needed by VTK's MPI dependency (Debian's VTK 9.1 config asks for MPI::MPI_C).
project(Kinema VERSION 0.1.0 LANGUAGES C CXX)

# Installed in the usual places (bin, share/kinema, share/doc/kinema, ...): packaging/CMakeLists.txt.
include(GNUInstallDirs)
# The program's licence as Help > About, the Debian copyright file and the AppStream metainfo state it. The
# authors have not chosen one yet (the repository has no licence file): until they do, no licence is granted.
set(KINEMA_LICENCE "No licence has been chosen yet: all rights reserved by the Kinema authors.")
set(KINEMA_LICENCE_SPDX "LicenseRef-proprietary")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KINEMA_BUILD_UI "Build the Qt/VTK desktop program and its tests" ON)
option(KINEMA_BUILD_TESTS "Build the tests" ON)
option(KINEMA_BUILD_BENCH "Build the benchmarks" ON)
option(KINEMA_WERROR "Treat warnings as errors" OFF)
# "address": AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer included); "thread": ThreadSanitizer.
# The two cannot be combined. ON (the former boolean) means "address".
set(KINEMA_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, address (ASan+UBSan) or thread (TSan)")
set_property(CACHE KINEMA_SANITIZE PROPERTY STRINGS "" address thread)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_library(kinema_warnings INTERFACE)
target_compile_options(kinema_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${KINEMA_WERROR}>:-Werror>)

if(KINEMA_SANITIZE STREQUAL "address" OR KINEMA_SANITIZE STREQUAL "ON")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(KINEMA_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(KINEMA_SANITIZE AND NOT KINEMA_SANITIZE STREQUAL "OFF")
  message(FATAL_ERROR "KINEMA_SANITIZE must be empty, address or thread (is \"${KINEMA_SANITIZE}\")")
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO through pkg-config (its CMake config names a missing /usr/include/opencv4): io writes images
# with it, the image tests read them back.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# The suit's USB transport: hidapi's hidraw backend (io/SuitHid.cpp is the only file that includes it), and
# Boost.Lockfree's single-producer ring between the acquisition thread and its consumer (headers only).
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
find_package(Boost 1.74 REQUIRED)

enable_testing()

add_subdirectory(core)
add_subdirectory(io)
if(KINEMA_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(KINEMA_BUILD_UI)
  # The translations (.ts to .qm, target kinema_translations) and their completeness test.
  add_subdirectory(translations)
endif()
# Install rules, the Debian package (CPack), desktop integration and the man page.
add_subdirectory(packaging)
if(KINEMA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(KINEMA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
