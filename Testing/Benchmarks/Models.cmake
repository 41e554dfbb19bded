# Models benchmarks: the trains section's instanced frame vs separate actors, scene-catalog updates.
add_executable(BenchmarkMiniBayModels
  "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayModels.cxx")
target_link_libraries(BenchmarkMiniBayModels PRIVATE MiniBay::Scene MiniBay::Core MiniBay::Models benchmark::benchmark
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersGeneral
  VTK::CommonTransforms VTK::CommonDataModel)
target_include_directories(BenchmarkMiniBayModels PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_compile_definitions(BenchmarkMiniBayModels PRIVATE
  "MINIBAY_SOURCE_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}\"")
target_compile_options(BenchmarkMiniBayModels PRIVATE ${MINIBAY_WARNING_FLAGS})
vtk_module_autoinit(TARGETS BenchmarkMiniBayModels MODULES VTK::RenderingOpenGL2 MiniBay::Rendering)
