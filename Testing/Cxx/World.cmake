# The whole-Bay world's core: tile selection by screen-space error, what to
# draw while tiles load, the tile cache (workers, LRU budget). Synthetic
# worlds, no data needed.
minibay_add_cxx_tests(MiniBayWorldTests
  TESTS
    TestMiniBayTileSelection
    TestMiniBayTileChooseDrawn
    TestMiniBayTileCache
  LIBS MiniBay::World VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonDataModel VTK::CommonCore
  LABELS world)
