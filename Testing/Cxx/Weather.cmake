# Weather: forecast grids onto the scene frame and the marine layer from
# their cloud cover (label `weather`). Tests that need the weather files
# skip (125) without them (MINIBAY_WEATHER_DIR).
find_package(GDAL REQUIRED)
minibay_add_cxx_tests(MiniBayWeatherTests
  TESTS
    TestMiniBayWeatherReader
    TestMiniBayWeatherLevels
    TestMiniBayWeatherCloudSource
    TestMiniBayWeatherBadInput
  LIBS MiniBay::Weather MiniBay::Clouds MiniBay::Core GDAL::GDAL VTK::CommonSystem
  LABELS weather)
target_include_directories(MiniBayWeatherTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core"
  "${PROJECT_SOURCE_DIR}/Filters/Clouds" "${PROJECT_SOURCE_DIR}/Filters/Weather")

# The scene file's clouds.weather: a regression image of the marine layer
# over San Francisco (terrain and weather data needed).
minibay_add_cxx_tests(MiniBayWeatherSceneTests
  RENDER_TESTS
    TestMiniBayWeatherScene
  LIBS MiniBayApp MiniBay::Weather
  LABELS weather)

# Bad scene files: one line naming clouds.weather.<key>, nothing written.
set(_tmp "${MINIBAY_TEST_TEMP_DIR}")
foreach (_name IN ITEMS top box file key altitudes)
  set(_regex_top "weather_bad_top.json: clouds.weather.top: must be above clouds.weather.base")
  set(_regex_box "weather_bad_box.json: clouds.weather.box: expected \\[west, south, east, north\\]")
  set(_regex_file "weather_bad_file.json: clouds.weather.file: .*no-such-forecast.grib2")
  set(_regex_key "weather_bad_key.json: clouds.weather.*ceiling")
  set(_regex_altitudes "weather_bad_altitudes.json: clouds.weather.altitudes: expected \\[low, high\\]")
  minibay_add_cli_failure_test(WeatherBadScene_${_name}
    REGEX "${_regex_${_name}}"
    NO_FILE "${_tmp}/weather_bad_${_name}.vdb"
    COMMAND $<TARGET_FILE:minibay> bake "${MINIBAY_TEST_INPUT_DIR}/weather/weather_bad_${_name}.json"
      -o "${_tmp}/weather_bad_${_name}.vdb")
  set_property(TEST MiniBay::WeatherBadScene_${_name} APPEND PROPERTY LABELS weather)
endforeach ()

# `minibay bake` of a weather layer writes the grid and reports its voxels
# (the summary read the base class's grid, null for the weather source).
minibay_add_cli_test(WeatherBake
  FILE "${_tmp}/weather_marine_layer.vdb"
  REGEX "wrote .*weather_marine_layer.vdb: grid 'density'.*[1-9][0-9]* active voxels"
  COMMAND $<TARGET_FILE:minibay> bake "${MINIBAY_TEST_INPUT_DIR}/weather/marine_layer.json"
    -o "${_tmp}/weather_marine_layer.vdb")
set_property(TEST MiniBay::WeatherBake APPEND PROPERTY LABELS weather)
