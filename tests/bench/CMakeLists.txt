# flutterlab_bench: Google Benchmark (Debian's libbenchmark-dev). The speed targets of the lab
# (loop marching, U-g sweep, database and report throughput) are measured here, never asserted
# in tests. Results and machine: BENCHMARKS.md.
# Own main() (BenchMain.cpp), not benchmark_main: the report renderers need a QApplication.
find_package(benchmark REQUIRED)
file(GLOB FLUTTERLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FLUTTERLAB_BUILD_UI)
  # The synthetic plots and report of the UI tests (synthetic numbers, not data).
  list(APPEND FLUTTERLAB_BENCH_SOURCES ${PROJECT_SOURCE_DIR}/tests/ui/support/SamplePlots.cpp
       ${PROJECT_SOURCE_DIR}/tests/ui/support/SampleReport.cpp)
endif()
add_executable(flutterlab_bench ${FLUTTERLAB_BENCH_SOURCES})
target_include_directories(flutterlab_bench PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(flutterlab_bench PRIVATE ${FLUTTERLAB_TEST_DEFS})
target_link_libraries(flutterlab_bench PRIVATE flutter_db flutter_core benchmark::benchmark)
if(FLUTTERLAB_BUILD_UI)
  target_compile_definitions(flutterlab_bench PRIVATE FLUTTERLAB_BENCH_UI=1)
  target_link_libraries(flutterlab_bench PRIVATE flutter_ui)
endif()
set_target_properties(flutterlab_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(TARGET flutter_daq)  # AcquisitionBench.cpp: live acquisition (libsigrok's demo device)
  target_compile_definitions(flutterlab_bench PRIVATE FLUTTERLAB_BENCH_DAQ=1)
  target_link_libraries(flutterlab_bench PRIVATE flutter_daq)
endif()
