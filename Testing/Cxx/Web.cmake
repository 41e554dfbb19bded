# The web door (MiniBay::Web): a scene's tiled world as OGC 3D Tiles 1.1.
# TestMiniBayWebExport writes Testing/Temporary/web/downtown (fixture
# web_export), which the node tests of Testing/Web then check with other
# people's code (the Khronos glTF validator, loaders.gl, three.js in
# Chromium). Label web; the export needs the world's data (skip 125).
find_package(GeographicLib REQUIRED)
find_package(nlohmann_json REQUIRED)
minibay_add_cxx_tests(MiniBayWebTests
  TESTS
    TestMiniBayWebExport
    TestMiniBayWebExportBadInput
    TestMiniBayWebExportCommand
    TestMiniBayWebExportTransit
    TestMiniBayWebExportClouds
    TestMiniBayWebRenderMasks
  LIBS MiniBayApp MiniBay::Web MiniBay::Scene MiniBay::World MiniBay::Core VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::IOImage nlohmann_json::nlohmann_json ${GeographicLib_LIBRARIES}
  LABELS web)
target_include_directories(MiniBayWebTests PRIVATE ${GeographicLib_INCLUDE_DIRS}
  "${PROJECT_SOURCE_DIR}/Apps/minibay")
set_tests_properties(MiniBay::TestMiniBayWebExport PROPERTIES FIXTURES_SETUP web_export TIMEOUT 120)
set_tests_properties(MiniBay::TestMiniBayWebRenderMasks PROPERTIES FIXTURES_SETUP web_render TIMEOUT 120)
set_tests_properties(MiniBay::TestMiniBayWebExportClouds PROPERTIES FIXTURES_SETUP web_clouds TIMEOUT 120)
# BART's feed (MINIBAY_GTFS_DIR, Transit.cmake's cache entry).
set_tests_properties(MiniBay::TestMiniBayWebExportTransit PROPERTIES FIXTURES_SETUP web_transit TIMEOUT 120)
set_property(TEST MiniBay::TestMiniBayWebExportTransit APPEND PROPERTY ENVIRONMENT
  "MINIBAY_GTFS_DIR=${MINIBAY_GTFS_DIR}")

# The node tests: skip (125) when Apps/web/node_modules is missing (npm ci).
find_program(MINIBAY_NODE node)
set(_web_dir "${PROJECT_SOURCE_DIR}/Apps/web")
set(_web_out "${MINIBAY_TEST_TEMP_DIR}/web/downtown")
if (MINIBAY_NODE)
  foreach (_t IN ITEMS ValidateGLB LoadTileset)
    add_test(NAME "MiniBay::TestMiniBayWeb${_t}"
      COMMAND "${MINIBAY_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/../Web/${_t}.mjs" "${_web_out}")
    set_tests_properties("MiniBay::TestMiniBayWeb${_t}" PROPERTIES
      ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT};MINIBAY_WEB_DIR=${_web_dir}"
      SKIP_RETURN_CODE 125 LABELS web FIXTURES_REQUIRED web_export TIMEOUT 120)
  endforeach ()
  # The transit export's GLBs (transit.glb among them) through the validator.
  add_test(NAME MiniBay::TestMiniBayWebValidateTransit
    COMMAND "${MINIBAY_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/../Web/ValidateGLB.mjs"
      "${MINIBAY_TEST_TEMP_DIR}/web/transit" 1)
  set_tests_properties(MiniBay::TestMiniBayWebValidateTransit PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT};MINIBAY_WEB_DIR=${_web_dir}"
    SKIP_RETURN_CODE 125 LABELS web FIXTURES_REQUIRED web_transit TIMEOUT 120)
  # The clouds ray-marched by the page (Chromium).
  add_test(NAME MiniBay::TestMiniBayWebClouds
    COMMAND "${MINIBAY_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/../Web/PageClouds.mjs"
      "${MINIBAY_TEST_TEMP_DIR}/web/clouds" "${MINIBAY_TEST_TEMP_DIR}/web/clouds.png")
  set_tests_properties(MiniBay::TestMiniBayWebClouds PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT};MINIBAY_WEB_DIR=${_web_dir}"
    SKIP_RETURN_CODE 125 LABELS web FIXTURES_REQUIRED "web_clouds;web_page" TIMEOUT 120)
  # The page's bundle (esbuild), rebuilt from Apps/web/src for the page test.
  add_test(NAME MiniBay::WebPageBuild COMMAND "${MINIBAY_NODE}" build.mjs WORKING_DIRECTORY "${_web_dir}")
  set_tests_properties(MiniBay::WebPageBuild PROPERTIES
    SKIP_RETURN_CODE 125 LABELS web FIXTURES_SETUP web_page TIMEOUT 60)
  # The page in Chromium against `minibay render` (needs chromium).
  add_test(NAME MiniBay::TestMiniBayWebPage
    COMMAND "${MINIBAY_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/../Web/PageScreenshot.mjs" "${_web_out}"
      "${MINIBAY_TEST_TEMP_DIR}/web/page.png" "${MINIBAY_TEST_TEMP_DIR}/web/render.png")
  set_tests_properties(MiniBay::TestMiniBayWebPage PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT};MINIBAY_WEB_DIR=${_web_dir}"
    SKIP_RETURN_CODE 125 LABELS web FIXTURES_REQUIRED "web_export;web_render;web_page" TIMEOUT 180)
endif ()

# The exporter from pvpython (the Python-wrapped class).
find_program(MINIBAY_PVPYTHON pvpython)
if (MINIBAY_PVPYTHON AND MINIBAY_ENABLE_PYTHON)
  add_test(NAME MiniBay::TestMiniBayWebPython
    COMMAND "${MINIBAY_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/../Web/TestMiniBayWebPython.py")
  set_tests_properties(MiniBay::TestMiniBayWebPython PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" SKIP_RETURN_CODE 125 LABELS web TIMEOUT 120)
endif ()

# `minibay export` on the command line: a scene without a world is one error
# line and exit 1, and no folder is left behind.
minibay_add_cli_failure_test(WebExportNoWorld
  REGEX "bart\\.json: no world section: only a scene with a tiled world exports"
  NO_FILE "${MINIBAY_TEST_TEMP_DIR}/web-export-no-world"
  COMMAND $<TARGET_FILE:minibay> export "${PROJECT_SOURCE_DIR}/Data/scenes/bart.json"
    --web "${MINIBAY_TEST_TEMP_DIR}/web-export-no-world")
set_property(TEST "MiniBay::WebExportNoWorld" APPEND PROPERTY LABELS "web;cli")
