# kinema_io: file formats, devices and reports on top of kinema_core.
# Sources are listed, not globbed: a new file is added here.
add_library(kinema_io STATIC
  AtomicFile.h AtomicFile.cpp
  Bvh.h
  BvhLexer.h
  BvhReader.cpp
  BvhWriter.cpp
  CurveSetFile.h CurveSetFile.cpp
  DemoGaits.h DemoGaits.cpp
  GaitBandFile.h GaitBandFile.cpp
  GaitEventsFile.h GaitEventsFile.cpp
  GaitSession.h GaitSession.cpp
  ImageFile.h ImageFile.cpp
  JointMappingFile.h JointMappingFile.cpp
  JsonText.h JsonText.cpp
  Libraries.h Libraries.cpp
  NormSetFile.h NormSetFile.cpp
  ResourcePaths.h ResourcePaths.cpp
  SuitTransport.h
  SuitHid.cpp
  SuitEmulatedTransport.cpp
  SuitRawLog.h SuitRawLog.cpp
  SuitReplay.cpp
  SuitDemoTrack.h SuitDemoTrack.cpp
  SuitAcquisition.h SuitAcquisition.cpp
  SuitRecorder.h SuitRecorder.cpp
  SuitSession.h SuitSession.cpp
  SuitUhid.h SuitUhid.cpp)
target_include_directories(kinema_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_io PUBLIC kinema_core nlohmann_json::nlohmann_json PRIVATE FastFloat::fast_float PkgConfig::OIIO PkgConfig::HIDAPI Boost::headers kinema_warnings)
# Built-in data (norm sets, demo curve sets, gait bands, translations, the user guide) is read at run time,
# not compiled in: io/ResourcePaths.cpp finds it ($KINEMA_RESOURCE_DIR, else <bin>/../share/kinema when
# installed, else this source tree's resources/ for a program in this build tree). Only that file gets the
# paths, so moving or installing the build changes nothing else.
file(RELATIVE_PATH KINEMA_INSTALLED_RESOURCE_DIR "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/kinema")
set_property(SOURCE ResourcePaths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  KINEMA_BUILD_DIR="${PROJECT_BINARY_DIR}"
  KINEMA_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  KINEMA_INSTALLED_RESOURCE_DIR="${KINEMA_INSTALLED_RESOURCE_DIR}")
# Help > About names the libraries' versions; fast_float's header has none, its CMake package has.
set_property(SOURCE Libraries.cpp APPEND PROPERTY COMPILE_DEFINITIONS KINEMA_FAST_FLOAT_VERSION="${FastFloat_VERSION}")
