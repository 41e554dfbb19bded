# Models benchmarks: instanced vs separate-actor frames, scene-catalog updates.
add_executable(BenchmarkMiniBayModels
  "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayModels.cxx")
target_link_libraries(BenchmarkMiniBayModels PRIVATE MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds benchmark::benchmark
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersGeneral
  VTK::CommonTransforms VTK::CommonDataModel)
target_compile_definitions(BenchmarkMiniBayModels PRIVATE
  "MINIBAY_SOURCE_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}\"")
target_compile_options(BenchmarkMiniBayModels PRIVATE ${MINIBAY_WARNING_FLAGS})
vtk_module_autoinit(TARGETS BenchmarkMiniBayModels MODULES VTK::RenderingOpenGL2)
