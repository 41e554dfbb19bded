# Stylized shading: frame time of each style vs VTK's stock vtkOpenGLPolyDataMapper.
# Run: xvfb-run -a -s "-screen 0 1920x1080x24" build/bin/BenchStylized  (see docs/stylized.md)
add_executable(BenchStylized "${CMAKE_CURRENT_LIST_DIR}/BenchStylized.cxx")
target_link_libraries(BenchStylized PRIVATE
  MiniBay::Rendering MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::FiltersSources VTK::RenderingOpenGL2
  benchmark::benchmark)
target_compile_options(BenchStylized PRIVATE ${MINIBAY_WARNING_FLAGS})
target_compile_definitions(BenchStylized PRIVATE "MINIBAY_BENCH_DEM_DIR=\"${MINIBAY_DEM_DIR}\"")
vtk_module_autoinit(TARGETS BenchStylized MODULES VTK::RenderingOpenGL2 MiniBay::Rendering)
