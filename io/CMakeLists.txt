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
  NormSetFile.h NormSetFile.cpp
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
# Built-in data (norm sets, demo curve sets) is read at run time from this source tree's resources/ (or from
# $KINEMA_NORMS_DIR and $KINEMA_DEMOS_DIR); it is not compiled in.
target_compile_definitions(kinema_io PUBLIC KINEMA_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
