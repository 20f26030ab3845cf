find_package(benchmark REQUIRED)
# Each benchmark is one Google Benchmark executable, kinema_bench_<name>, from bench/<name>.cpp (listed, not
# globbed: a new benchmark is added here). RenderBench, EditBench and ChartBench measure the 3D scene, the chart and the document's
# undo stack, so they need the desktop program's library.
set(KINEMA_BENCHMARKS AnglesBench BakeBench BvhBench CurveBench FkBench GaitBench SuitBench SuitPipelineBench)
set(KINEMA_UI_BENCHMARKS RenderBench EditBench ChartBench ReportBench ExportBench)  # with bench/QtBenchmarkMain.h
if(KINEMA_BUILD_UI)
  list(APPEND KINEMA_BENCHMARKS ${KINEMA_UI_BENCHMARKS})
endif()
foreach(name ${KINEMA_BENCHMARKS})
  add_executable(kinema_bench_${name} ${name}.cpp)
  target_include_directories(kinema_bench_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(kinema_bench_${name} PRIVATE kinema_cli benchmark::benchmark kinema_warnings)
  target_compile_definitions(kinema_bench_${name} PRIVATE KINEMA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  if(name IN_LIST KINEMA_UI_BENCHMARKS)
    target_link_libraries(kinema_bench_${name} PRIVATE kinema_ui)
  endif()
  if(name STREQUAL "ReportBench")
    target_link_libraries(kinema_bench_${name} PRIVATE kinema_cli_render)  # loads a motion as `kinema report` does
  endif()
endforeach()
