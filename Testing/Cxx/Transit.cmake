# Transit: GTFS feeds. Synthetic feeds the tests write themselves, and BART's
# real feed from ../shared/data/gtfs (skipped when absent).
if (NOT TARGET MiniBay::Transit)
  return ()
endif ()
set(MINIBAY_GTFS_DIR "${PROJECT_SOURCE_DIR}/../shared/data/gtfs" CACHE PATH
  "Folder holding bart-2018.zip (BART's GTFS feed); MINIBAY_GTFS_DIR in the environment overrides it")

minibay_add_cxx_tests(MiniBayTransitTests
  TESTS
    TestMiniBayGTFSFeed
    TestMiniBayGTFSBadInput
    TestMiniBayGTFSHostileInput
    TestMiniBayGTFSReaderBART
    TestMiniBayGTFSReaderMaxSpeed
    TestMiniBayGTFSDaylightSaving
    TestMiniBayGTFSFrequencies
    TestMiniBayTransitLines
    TestMiniBayTransitLinesSharedTrack
  LIBS MiniBay::Transit MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::CommonDataModel VTK::CommonCore
  LABELS transit)
# The tests use the plain-C++ cores (private headers) and write zips with libzip.
target_include_directories(MiniBayTransitTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Core" "${PROJECT_SOURCE_DIR}/Filters/Terrain" "${PROJECT_SOURCE_DIR}/Filters/Models" "${PROJECT_SOURCE_DIR}/Filters/Clouds" "${PROJECT_SOURCE_DIR}/Filters/Transit" "${MINIBAY_LIBZIP_INCLUDE_DIR}")
target_link_libraries(MiniBayTransitTests PRIVATE "${MINIBAY_LIBZIP_LIBRARY}")
foreach (_t IN ITEMS TestMiniBayGTFSFeed TestMiniBayGTFSBadInput TestMiniBayGTFSReaderBART
    TestMiniBayTransitLinesSharedTrack)
  set_property(TEST "MiniBay::${_t}" APPEND PROPERTY ENVIRONMENT "MINIBAY_GTFS_DIR=${MINIBAY_GTFS_DIR}")
endforeach ()

# The transit scene section on BART's feed over the DEMs: regression images;
# the sun at the scene's date and time. The station labels' decluttering
# (vtkMiniBayLabels' DeclutterDistance) on synthetic points.
minibay_add_cxx_tests(MiniBayTransitSceneTests
  TESTS
    TestMiniBayLabelsDeclutter
    TestMiniBaySolarPosition
    TestMiniBayTransitScene
  RENDER_TESTS
    TestMiniBayTransitNetwork
    TestMiniBayTransitStation
    TestMiniBayTransitLinesSideBySide
  LIBS MiniBayApp MiniBay::Transit MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds MiniBay::Rendering VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::CommonDataModel VTK::IOImage VTK::FiltersSources
  LABELS transit)
target_include_directories(MiniBayTransitSceneTests PRIVATE "${MINIBAY_LIBZIP_INCLUDE_DIR}")
target_link_libraries(MiniBayTransitSceneTests PRIVATE "${MINIBAY_LIBZIP_LIBRARY}")
foreach (_t IN ITEMS TestMiniBayTransitNetwork TestMiniBayTransitStation TestMiniBayTransitLinesSideBySide)
  set_property(TEST "MiniBay::${_t}" APPEND PROPERTY ENVIRONMENT "MINIBAY_GTFS_DIR=${MINIBAY_GTFS_DIR}")
endforeach ()

# The transit section from the command line on the project's tiny feed: a
# clean render, and bad input as one line naming the file and field, exit 1, no image.
minibay_add_cli_test(TransitTinyRender
  FILE "${MINIBAY_TEST_TEMP_DIR}/TransitTiny.png"
  COMMAND $<TARGET_FILE:minibay> render "${MINIBAY_TEST_INPUT_DIR}/transit/tiny.json"
    -o "${MINIBAY_TEST_TEMP_DIR}/TransitTiny.png" --size 64x64 --time 08:03:00 -q)
set_property(TEST "MiniBay::TransitTinyRender" APPEND PROPERTY LABELS transit)
function(minibay_transit_bad_input name regex)
  minibay_add_cli_failure_test(TransitBadInput_${name}
    REGEX "${regex}"
    NO_FILE "${MINIBAY_TEST_TEMP_DIR}/TransitBadInput_${name}.png"
    COMMAND $<TARGET_FILE:minibay> render "${MINIBAY_TEST_INPUT_DIR}/transit/bad_${name}.json"
      -o "${MINIBAY_TEST_TEMP_DIR}/TransitBadInput_${name}.png" --size 64x64 -q)
  set_property(TEST "MiniBay::TransitBadInput_${name}" APPEND PROPERTY LABELS transit)
endfunction ()
minibay_transit_bad_input(missing "bad_missing\\.json: transit\\.feed: .*no_such_feed\\.zip: no such file or folder")
minibay_transit_bad_input(outside "ServiceDate 2030-01-01 is outside the feed's service \\(2024-01-01 to 2024-12-31\\)")
minibay_transit_bad_input(badtime "badtime: stop_times\\.txt:3: column 'arrival_time': malformed time '25:61:00'")
minibay_transit_bad_input(servicedate "bad_servicedate\\.json: transit\\.serviceDate: expected YYYY-MM-DD")
minibay_transit_bad_input(timezone "bad_timezone\\.json: time\\.timeZone: unknown time zone \"Mars/Olympus\"")
minibay_transit_bad_input(clock "bad_clock\\.json: time\\.start: expected seconds or a clock time")
minibay_add_cli_failure_test(TransitBadInput_cliTime
  REGEX "--time: expected seconds or HH:MM:SS, got '8h'"
  NO_FILE "${MINIBAY_TEST_TEMP_DIR}/TransitBadInput_cliTime.png"
  COMMAND $<TARGET_FILE:minibay> render "${MINIBAY_TEST_INPUT_DIR}/transit/tiny.json"
    -o "${MINIBAY_TEST_TEMP_DIR}/TransitBadInput_cliTime.png" --size 64x64 --time 8h -q)
set_property(TEST "MiniBay::TransitBadInput_cliTime" APPEND PROPERTY LABELS transit)

# Routes on shared track side by side from the scene file: the key reaches
# the lines and the trains, its range is the lines' table.
minibay_transit_bad_input(sharedtrack "bad_sharedtrack\\.json: transit\\.lines\\.sharedTrackSpacing: 5000 is outside \\[0, 1000\\]")
