# Transit: frame time of the GTFS scene (BART's feed, a 2,200-train synthetic
# feed) against the same frame without transit, reader updates, feed loading.
# Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayTransit  (see docs/transit.md)
if (TARGET MiniBay::Transit)
  add_executable(BenchmarkMiniBayTransit "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayTransit.cxx")
  target_include_directories(BenchmarkMiniBayTransit PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx"
    "${MINIBAY_LIBZIP_INCLUDE_DIR}")
  target_link_libraries(BenchmarkMiniBayTransit PRIVATE MiniBayApp MiniBay::Transit
    "${MINIBAY_LIBZIP_LIBRARY}" VTK::RenderingFreeType VTK::RenderingOpenGL2 benchmark::benchmark)
  target_compile_definitions(BenchmarkMiniBayTransit PRIVATE
    "MINIBAY_SOURCE_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}\""
    "MINIBAY_GTFS_DIR_DEFAULT=\"${PROJECT_SOURCE_DIR}/../shared/data/gtfs\""
    "MINIBAY_DEM_DIR_DEFAULT=\"${MINIBAY_DEM_DIR}\"")
  target_compile_options(BenchmarkMiniBayTransit PRIVATE ${MINIBAY_WARNING_FLAGS})
  vtk_module_autoinit(TARGETS BenchmarkMiniBayTransit MODULES VTK::RenderingOpenGL2
    VTK::RenderingFreeType MiniBay::Rendering)
endif ()
