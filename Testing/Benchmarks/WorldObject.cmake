# vtkMiniBayWorld over the whole Bay: opening it, cold still frames, and a
# warm Update() against rendering what it shows (the peer), at 1280x720.
# Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayWorld
add_executable(BenchmarkMiniBayWorld "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayWorld.cxx")
target_link_libraries(BenchmarkMiniBayWorld PRIVATE
  MiniBay::World MiniBay::Core MiniBay::Terrain VTK::RenderingCore VTK::RenderingOpenGL2 benchmark::benchmark)
target_compile_options(BenchmarkMiniBayWorld PRIVATE ${MINIBAY_WARNING_FLAGS})
target_compile_definitions(BenchmarkMiniBayWorld PRIVATE
  "MINIBAY_BENCH_DEM_DIR=\"${MINIBAY_DEM_DIR}\"" "MINIBAY_BENCH_SRTM_DIR=\"${MINIBAY_SRTM_DIR}\""
  "MINIBAY_BENCH_OSM_DIR=\"${MINIBAY_OSM_DIR}\"" "MINIBAY_BENCH_COAST_DIR=\"${MINIBAY_COAST_DIR}\"")
vtk_module_autoinit(TARGETS BenchmarkMiniBayWorld MODULES VTK::RenderingOpenGL2 MiniBay::World)
