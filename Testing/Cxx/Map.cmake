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

# City images through the scene library (test scenes in Testing/Data/Input/map/).
minibay_add_cxx_tests(MiniBayMapSceneTests
  RENDER_TESTS
    TestMiniBayCityDowntown
    TestMiniBayCityParkEdge
    TestMiniBayCityPiers
  LIBS MiniBayScene MiniBay::Map MiniBay::Filters MiniBay::Rendering VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::IOImage VTK::CommonSystem
  LABELS map)

# The proxies from pvpython (Plugin.cmake defines minibay_add_plugin_test).
if (COMMAND minibay_add_plugin_test AND MINIBAY_PVPYTHON)
  list(APPEND _plugin_env "MINIBAY_OSM_DIR=${MINIBAY_OSM_DIR}")
  minibay_add_plugin_test(PluginMap SCRIPT TestPluginMap.py)
  set_property(TEST "MiniBay::PluginMap" APPEND PROPERTY LABELS map)
endif ()
