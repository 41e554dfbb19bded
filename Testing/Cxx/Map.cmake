# The city from OpenStreetMap: map layers, buildings, the ground map, draped
# roads, labels. Tests that need the OSM data skip (125) without it.
list(APPEND MINIBAY_TEST_ENVIRONMENT "MINIBAY_OSM_DIR=${MINIBAY_OSM_DIR}")

minibay_add_cxx_tests(MiniBayMapTests
  TESTS
    TestMiniBayMapLayerReader
    TestMiniBayMapLayerReaderBadInput
    TestMiniBayMapHostileInput
    TestMiniBayBuildings
    TestMiniBayBuildingsHostileInput
    TestMiniBayBuildingsOnTerrain
    TestMiniBayGroundMap
    TestMiniBayMapLabels
    TestMiniBayRoadsLOD
    TestMiniBayTerrainLOD
  LIBS MiniBay::Map MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::CommonSystem
    VTK::CommonDataModel VTK::zlib
  LABELS map)

# City images through the scene library (test scenes in Testing/Data/Input/map/).
minibay_add_cxx_tests(MiniBayMapSceneTests
  RENDER_TESTS
    TestMiniBayCityDowntown
    TestMiniBayCityParkEdge
    TestMiniBayCityPiers
  LIBS MiniBayApp MiniBay::Map MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds MiniBay::Rendering VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::IOImage VTK::CommonSystem
  LABELS map)

# The proxies from pvpython (Plugin.cmake defines minibay_add_plugin_test).
if (COMMAND minibay_add_plugin_test AND MINIBAY_PVPYTHON)
  list(APPEND _plugin_env "MINIBAY_OSM_DIR=${MINIBAY_OSM_DIR}")
  minibay_add_plugin_test(PluginMap SCRIPT TestPluginMap.py)
  set_property(TEST "MiniBay::PluginMap" APPEND PROPERTY LABELS map)
endif ()

# The scene file: bad keys fail with one line naming the field; absent OSM
# data renders the rest of the scene with a warning.
function(minibay_map_bad_input name regex)
  minibay_add_cli_failure_test(MapBadInput_${name}
    REGEX "${regex}"
    NO_FILE "${MINIBAY_TEST_TEMP_DIR}/MapBadInput_${name}.png"
    COMMAND $<TARGET_FILE:minibay> render "${MINIBAY_TEST_INPUT_DIR}/map/bad_${name}.json"
      -o "${MINIBAY_TEST_TEMP_DIR}/MapBadInput_${name}.png" --size 64x64 -q)
  set_property(TEST "MiniBay::MapBadInput_${name}" APPEND PROPERTY LABELS map)
endfunction ()
minibay_map_bad_input(roads_key "bad_roads_key\\.json: map\\.roads\\.clases: unknown key")
minibay_map_bad_input(box "bad_box\\.json: buildings\\.box: expected \\[west, south, east, north\\]")
minibay_map_bad_input(label_layer "bad_label_layer\\.json: map\\.labels\\.layers\\[1\\]: expected place, mountain_peak or poi")
# The label size takes its range from the labels' table (MiniBayLabelsParameters.h).
minibay_map_bad_input(label_size "bad_label_size\\.json: map\\.labels\\.size: 513 is outside \\[1, 512\\]")
# A NUL in a file name would open a different file (the name cut at the NUL).
minibay_map_bad_input(file_nul "bad_file_nul\\.json: buildings\\.file: holds a NUL character")
minibay_add_cli_test(MapMissingData
  REGEX "map: OpenStreetMap data not found in .*no_such_osm_folder.*buildings: .*no_such_osm_folder/sf/building\\.geojson\\.gz not found"
  FILE "${MINIBAY_TEST_TEMP_DIR}/MapMissingData.png"
  COMMAND $<TARGET_FILE:minibay> render "${MINIBAY_TEST_INPUT_DIR}/map/missing_osm.json"
    -o "${MINIBAY_TEST_TEMP_DIR}/MapMissingData.png" --size 64x64)
set_property(TEST "MiniBay::MapMissingData" APPEND PROPERTY LABELS map)
