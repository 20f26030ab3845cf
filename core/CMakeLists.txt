# kinema_core: C++17, GLM and header-only Boost.CRC only (no Qt, no VTK, no hidapi; tests/core/LayerRuleTest checks it).
# Sources are listed, not globbed: a new file is added here.
add_library(kinema_core STATIC
  Bezier.h Bezier.cpp
  ClinicalAnalysis.h ClinicalAnalysis.cpp
  ClinicalAngles.h ClinicalAngles.cpp
  ClinicalEdit.h ClinicalEdit.cpp
  ColumnRanges.h ColumnRanges.cpp
  Curve.h Curve.cpp
  CurveAnalysis.cpp
  CurveBake.h CurveBake.cpp
  CurveEdit.h CurveEdit.cpp
  CurveFit.h CurveFit.cpp
  CurveSet.h CurveSet.cpp
  DefaultSkeleton.h DefaultSkeleton.cpp
  DeviationAnalysis.h DeviationAnalysis.cpp
  EditLayer.h EditLayer.cpp
  Error.h
  Escape.h Escape.cpp
  ForwardKinematics.h ForwardKinematics.cpp
  FrameRanges.h FrameRanges.cpp
  Gait.h Gait.cpp
  GaitCycles.h GaitCycles.cpp
  GaitEvents.h GaitEvents.cpp GaitEventsDetail.h
  GaitAnalysis.h GaitAnalysis.cpp
  GaitBand.h GaitBand.cpp
  GaitDeviation.h GaitDeviation.cpp
  GaitKinematics.h GaitKinematics.cpp
  GaitScores.h GaitScores.cpp
  GaitSynthesis.h GaitSynthesis.cpp
  HugePages.h HugePages.cpp
  JointRoleShape.h JointRoleShape.cpp
  JointRoles.h JointRoles.cpp
  Motion.h
  MotionAnalysis.h MotionAnalysis.cpp
  MotionCalibration.cpp CalibrationMath.h
  MotionFit.h MotionFit.cpp
  NormSet.h NormSet.cpp
  Platform.h Platform.cpp
  Rotation.h Rotation.cpp
  Rounding.h
  SegmentFrames.h SegmentFrames.cpp
  ShoulderIsb.h ShoulderIsb.cpp
  Skeleton.h Skeleton.cpp
  SkeletonMetrics.h SkeletonMetrics.cpp
  SuitProtocol.h SuitProtocol.cpp
  SuitFrames.h SuitFrames.cpp
  SuitEmulator.h SuitEmulator.cpp
  SuitBody.h SuitBody.cpp
  SuitTrack.h SuitTrack.cpp
  SuitCalibration.h SuitCalibration.cpp
  SuitSolver.h SuitSolver.cpp
  Translate.h Translate.cpp
  Version.h)
target_include_directories(kinema_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
# Boost: header-only Boost.CRC for the suit protocol's checksum (core/SuitProtocol.cpp).
target_link_libraries(kinema_core PUBLIC glm::glm Threads::Threads PRIVATE Boost::headers kinema_warnings)
# The version is written once, in project() at the top level (core/Version.h).
target_compile_definitions(kinema_core PUBLIC GLM_FORCE_XYZW_ONLY KINEMA_VERSION="${PROJECT_VERSION}")
