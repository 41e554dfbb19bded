# The city: load + extrude the whole of San Francisco's buildings (vs the read
# alone), its triangles and memory (vs the terrain), and the frame time at
# 1280x720 of terrain + buildings + roads vs terrain alone, stock and cel.
# Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayCity (see docs/city.md)
add_executable(BenchmarkMiniBayCity "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayCity.cxx")
target_link_libraries(BenchmarkMiniBayCity PRIVATE
  MiniBay::Map MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds MiniBay::Rendering VTK::RenderingOpenGL2 VTK::CommonSystem
  benchmark::benchmark)
target_compile_options(BenchmarkMiniBayCity PRIVATE ${MINIBAY_WARNING_FLAGS})
target_compile_definitions(BenchmarkMiniBayCity PRIVATE
  "MINIBAY_BENCH_DEM_DIR=\"${MINIBAY_DEM_DIR}\"" "MINIBAY_BENCH_OSM_DIR=\"${MINIBAY_OSM_DIR}\"")
vtk_module_autoinit(TARGETS BenchmarkMiniBayCity MODULES VTK::RenderingOpenGL2 MiniBay::Rendering)
