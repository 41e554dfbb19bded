# The whole-Bay world's bookkeeping per frame: tile selection against a plain
# recursive refinement, ChooseDrawn against the selection, the tile cache's
# lookups against a plain map (synthetic Bay, no data needed).
# Run: build/bin/BenchmarkMiniBayTileSelection
if (TARGET MiniBay::World)
  add_executable(BenchmarkMiniBayTileSelection "${CMAKE_CURRENT_LIST_DIR}/BenchmarkMiniBayTileSelection.cxx")
  target_link_libraries(BenchmarkMiniBayTileSelection PRIVATE
    MiniBay::World MiniBay::Core VTK::RenderingCore benchmark::benchmark)
  target_compile_options(BenchmarkMiniBayTileSelection PRIVATE ${MINIBAY_WARNING_FLAGS})
endif ()
