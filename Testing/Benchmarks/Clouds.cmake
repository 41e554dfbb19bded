# Cloud bake throughput and sparse-grid memory (Google Benchmark).
add_executable(MiniBayCloudBenchmark "${CMAKE_CURRENT_LIST_DIR}/MiniBayCloudBenchmark.cxx")
target_include_directories(MiniBayCloudBenchmark PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core" "${PROJECT_SOURCE_DIR}/Filters/Terrain" "${PROJECT_SOURCE_DIR}/Filters/Models" "${PROJECT_SOURCE_DIR}/Filters/Clouds")
target_link_libraries(MiniBayCloudBenchmark PRIVATE MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds benchmark::benchmark)
target_compile_options(MiniBayCloudBenchmark PRIVATE ${MINIBAY_WARNING_FLAGS})
