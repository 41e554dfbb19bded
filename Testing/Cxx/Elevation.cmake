# The elevation model (any GDAL raster and the USGS DEMs, blended) and the
# Web Mercator terrain tiles. Tests that need the DEMs (MINIBAY_DEM_DIR) or
# the SRTM tiles (MINIBAY_SRTM_DIR) skip (125) without them.
find_package(GDAL REQUIRED)

minibay_add_cxx_tests(MiniBayElevationTests
  TESTS
    TestMiniBayElevationQuads
    TestMiniBayElevationBlend
    TestMiniBayElevationSRTM
    TestMiniBayElevationBadInput
    TestMiniBayElevationProjected
    TestMiniBayTerrainTile
    TestMiniBayTerrainTileBadInput
  LIBS MiniBay::Terrain MiniBay::Core VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
    VTK::FiltersCore GDAL::GDAL
  LABELS terrain)
