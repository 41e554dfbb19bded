# The city as Web Mercator tiles (vtkMiniBayCityTileSource): one tile's
# ground map, buildings and roads from the zoom-14 vector tiles. Tests that
# need the OSM data skip (125) without it.
minibay_add_cxx_tests(MiniBayCityTileTests
  TESTS
    TestMiniBayCityTileDowntown
    TestMiniBayCityTileChildren
    TestMiniBayCityTileCut
    TestMiniBayCityTileBadData
    TestMiniBayCityTileCoarse
    TestMiniBayCityTileDeep
    TestMiniBayCityTileThreads
  LIBS MiniBay::Map MiniBay::Core VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  LABELS map)

# On the world's terrain tiles (the USGS and SRTM DEMs) and the ground map's
# land color modes against the terrain's own colors: a program of its own,
# so the tests above build without the terrain sources.
minibay_add_cxx_tests(MiniBayCityTileTerrainTests
  TESTS
    TestMiniBayCityTileOnTerrain
    TestMiniBayCityTileCoverageEdge
    TestMiniBayGroundMapTerrainColors
  LIBS MiniBay::Map MiniBay::Terrain MiniBay::Core VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  LABELS map)
