# `minibay view`'s frame budget: fps of Data/scenes/sf.json while interacting and while
# time runs, against today's path (docs/interactive.md).
# Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayView
add_executable(BenchmarkMiniBayView "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayView.cxx")
target_link_libraries(BenchmarkMiniBayView PRIVATE MiniBayApp benchmark::benchmark)
target_compile_options(BenchmarkMiniBayView PRIVATE ${MINIBAY_WARNING_FLAGS})
target_compile_definitions(BenchmarkMiniBayView PRIVATE
  "MINIBAY_BENCH_DEM_DIR=\"${MINIBAY_DEM_DIR}\""
  "MINIBAY_BENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
