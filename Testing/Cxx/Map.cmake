# The city from OpenStreetMap: map layers, buildings, the ground map, draped
# roads, labels. Tests that need the OSM data skip (125) without it.
list(APPEND MINIBAY_TEST_ENVIRONMENT "MINIBAY_OSM_DIR=${MINIBAY_OSM_DIR}")

minibay_add_cxx_tests(MiniBayMapTests
  TESTS
    TestMiniBayMapLayerReader
    TestMiniBayMapLayerReaderBadInput
    TestMiniBayBuildings
    TestMiniBayBuildingsOnTerrain
    TestMiniBayGroundMap
  LIBS MiniBay::Map MiniBay::Filters VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::CommonSystem
    VTK::CommonDataModel
  LABELS map)
