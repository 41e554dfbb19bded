# `minibay view`: recorded interaction (camera, clock, style, pick, screenshot)
# and its bad input (a bad scene opens no window; no display is a clear error).
minibay_add_cxx_tests(MiniBayViewTests
  TESTS
    TestMiniBayFrameRate
    TestMiniBayView
    TestMiniBayViewClouds
    TestMiniBayViewCity
  LIBS MiniBayApp MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds MiniBay::Map
    MiniBay::Rendering VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage VTK::InteractionStyle
    VTK::CommonSystem
  LABELS view)

set(_mb "$<TARGET_FILE:minibay>")
set(_scenes "${MINIBAY_TEST_INPUT_DIR}/scenes")
set(_tmp "${MINIBAY_TEST_TEMP_DIR}/view")
file(MAKE_DIRECTORY "${_tmp}")
# The whole command: the recorded session, its status line and screenshot.
minibay_add_cli_test(CliViewEvents FILE "${_tmp}/shot_0000.png"
  REGEX "08:30:05 \\|\\| x2 .*picked terrain \\[cel\\]"
  COMMAND ${_mb} view "${_scenes}/small.json" --size 320x240
    --events "${MINIBAY_TEST_INPUT_DIR}/view/flight.log" --screenshot "${_tmp}/shot.png")
# A scene that fails to load: the usual one-line error, no window, no screenshot.
minibay_add_cli_failure_test(CliViewBadScene NO_FILE "${_tmp}/bad_0000.png"
  REGEX "bad_type.json: camera.fov: expected a number, got string"
  COMMAND ${_mb} view "${_scenes}/bad_type.json"
    --events "${MINIBAY_TEST_INPUT_DIR}/view/flight.log" --screenshot "${_tmp}/bad.png")
minibay_add_cli_failure_test(CliViewNoDisplay NO_FILE "${_tmp}/nodisplay_0000.png"
  REGEX "cannot open the X display"
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY
    ${_mb} view "${_scenes}/small.json" --screenshot "${_tmp}/nodisplay.png")
minibay_add_cli_failure_test(CliViewMissingEvents
  REGEX "no_such.log: --events: cannot open event file"
  COMMAND ${_mb} view "${_scenes}/small.json" --events "${_tmp}/no_such.log")

# The interactor style from pvpython (minibay.MiniBayInteraction).
find_program(MINIBAY_PVPYTHON pvpython)
if (MINIBAY_ENABLE_PYTHON AND MINIBAY_PVPYTHON)
  add_test(NAME MiniBay::ViewFlightStylePython
    COMMAND "${MINIBAY_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/../Python/TestFlightStylePython.py")
  set_tests_properties(MiniBay::ViewFlightStylePython PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" LABELS "view;python")
endif ()
