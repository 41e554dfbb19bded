# Cloud shadows and haze: frame time of Data/scenes/sf.json with and without them (docs/atmosphere.md).
# Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayAtmosphere
add_executable(BenchmarkMiniBayAtmosphere "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayAtmosphere.cxx")
target_link_libraries(BenchmarkMiniBayAtmosphere PRIVATE MiniBayApp benchmark::benchmark)
target_compile_options(BenchmarkMiniBayAtmosphere PRIVATE ${MINIBAY_WARNING_FLAGS})
target_compile_definitions(BenchmarkMiniBayAtmosphere PRIVATE
  "MINIBAY_BENCH_DEM_DIR=\"${MINIBAY_DEM_DIR}\""
  "MINIBAY_BENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
