# The whole-Bay world in scene files (the `world` section, Data/scenes/bay.json
# and golden-gate.json): still frames complete and the same on every run, land
# and water where they are, the Headlands beyond the USGS quads, bad data and
# bad keys. Tests that need the SRTM, USGS and OSM data skip (125) without it.
minibay_add_cxx_tests(MiniBayWorldSceneTests
  TESTS
    TestMiniBayWorldSceneGoldenGate
    TestMiniBayWorldSceneDeterminism
  RENDER_TESTS
    TestMiniBayWorldSceneBay
  LIBS MiniBayApp MiniBay::Scene MiniBay::World MiniBay::Core MiniBay::Terrain MiniBay::Models
    MiniBay::Clouds MiniBay::Rendering VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage
    VTK::CommonSystem
  LABELS world)

# The command line: missing data folders are one warning each and the scene
# still renders (exit 0); a bad key and terrain + world fail naming the field.
set(_world_in "${MINIBAY_TEST_INPUT_DIR}/world")
set(_world_tmp "${MINIBAY_TEST_TEMP_DIR}/world")
file(MAKE_DIRECTORY "${_world_tmp}")
minibay_add_cli_test(WorldSceneMissingData
  REGEX "warning: world\\.terrain: not found in .*no_srtm_folder: N37W123\\.hgt.*warning: world\\.terrain: not found in .*no_dem_folder: sf_north\\.dem.*warning: world\\.tiles: folder .*no_tiles_folder not found.*warning: world\\.land: not found in .*no_coast_folder: gshhg_land_bayarea\\.geojson"
  FILE "${_world_tmp}/missing_data.png"
  COMMAND $<TARGET_FILE:minibay> render "${_world_in}/missing_data.json"
    -o "${_world_tmp}/missing_data.png" --size 64x36)
minibay_add_cli_test(WorldSceneMissingTiles
  REGEX "warning: world\\.tiles: folder .*no_tiles_folder not found.*warning: world\\.land: not found in .*no_coast_folder.*minibay: world: [1-9][0-9]* tiles"
  FILE "${_world_tmp}/missing_tiles.png"
  COMMAND $<TARGET_FILE:minibay> render "${_world_in}/missing_tiles.json"
    -o "${_world_tmp}/missing_tiles.png" --size 64x36)
minibay_add_cli_failure_test(WorldSceneUnknownKey
  REGEX "bad_key\\.json: world\\.tilez: unknown key"
  NO_FILE "${_world_tmp}/bad_key.png"
  COMMAND $<TARGET_FILE:minibay> render "${_world_in}/bad_key.json" -o "${_world_tmp}/bad_key.png")
minibay_add_cli_failure_test(WorldSceneBadError
  REGEX "bad_error\\.json: world\\.maxScreenError: 0\\.1 is outside \\[0\\.25, 1000\\]"
  NO_FILE "${_world_tmp}/bad_error.png"
  COMMAND $<TARGET_FILE:minibay> render "${_world_in}/bad_error.json" -o "${_world_tmp}/bad_error.png")
minibay_add_cli_failure_test(WorldSceneWithTerrain
  REGEX "with_terrain\\.json: world: cannot be used with terrain"
  NO_FILE "${_world_tmp}/with_terrain.png"
  COMMAND $<TARGET_FILE:minibay> render "${_world_in}/with_terrain.json" -o "${_world_tmp}/with_terrain.png")
foreach (_t IN ITEMS WorldSceneMissingData WorldSceneMissingTiles WorldSceneUnknownKey
    WorldSceneBadError WorldSceneWithTerrain)
  set_property(TEST "MiniBay::${_t}" APPEND PROPERTY LABELS world)
endforeach ()
