# The `minibay` command on good and bad input: each bad case must end with a
# one-line error naming the file and field, exit code 1 (2 for usage), and no
# PNG (nor temporary file) left behind.
set(_mb "$<TARGET_FILE:minibay>")
set(_scenes "${MINIBAY_TEST_INPUT_DIR}/scenes")
set(_tmp "${MINIBAY_TEST_TEMP_DIR}/cli")
file(MAKE_DIRECTORY "${_tmp}")

add_test(NAME MiniBay::CliMakeTruncatedDem
  COMMAND "${CMAKE_COMMAND}" "-DDEM_DIR=${MINIBAY_DEM_DIR}" "-DOUT_DIR=${_tmp}/truncated"
    -P "${PROJECT_SOURCE_DIR}/Testing/MakeBadDems.cmake")
set_tests_properties(MiniBay::CliMakeTruncatedDem PROPERTIES
  FIXTURES_SETUP truncated_dem LABELS "cli")

# Success: the small scene renders; a missing DEM is a warning that says where
# it looked and which quads to get, and the rest of the scene still renders.
minibay_add_cli_test(CliRenderSmall FILE "${_tmp}/small.png"
  COMMAND ${_mb} render "${_scenes}/small.json" -o "${_tmp}/small.png" --size 320x240 -q)
minibay_add_cli_test(CliMissingDemWarns FILE "${_tmp}/nodem.png"
  REGEX "warning: terrain: DEM not found: .*/nowhere/sf_north.dem.*SAN FRANCISCO NORTH"
  COMMAND ${_mb} render "${_scenes}/small.json" -o "${_tmp}/nodem.png" --size 160x120
    --dem-dir "${_tmp}/nowhere")
minibay_add_cli_test(CliFrames FILE "${_tmp}/anim_0002.png"
  COMMAND ${_mb} render "${_scenes}/small.json" -o "${_tmp}/anim.png" --size 160x120
    --frames 3 --fps 2 -q)

# Scene-file errors name the file and the field.
minibay_add_cli_failure_test(CliSyntaxError NO_FILE "${_tmp}/out.png"
  REGEX "bad_syntax.json:3:[0-9]+: JSON syntax error"
  COMMAND ${_mb} render "${_scenes}/bad_syntax.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliWrongType NO_FILE "${_tmp}/out.png"
  REGEX "bad_type.json: camera.fov: expected a number, got string"
  COMMAND ${_mb} render "${_scenes}/bad_type.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliUnknownKey NO_FILE "${_tmp}/out.png"
  REGEX "unknown_key.json: terrian: unknown key"
  COMMAND ${_mb} render "${_scenes}/unknown_key.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliUnknownNestedKey NO_FILE "${_tmp}/out.png"
  REGEX "unknown_nested_key.json: sun.elevaton: unknown key"
  COMMAND ${_mb} render "${_scenes}/unknown_nested_key.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliLatitudeOutOfRange NO_FILE "${_tmp}/out.png"
  REGEX "bad_latitude.json: origin.lat: latitude 86.* beyond Web Mercator"
  COMMAND ${_mb} render "${_scenes}/bad_latitude.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliColorOutOfRange NO_FILE "${_tmp}/out.png"
  REGEX "bad_color.json: background.top\\[2\\]: color components must lie in \\[0, 1\\]"
  COMMAND ${_mb} render "${_scenes}/bad_color.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliNotAnObject NO_FILE "${_tmp}/out.png"
  REGEX "not_an_object.json: \\(top level\\): expected an object, got array"
  COMMAND ${_mb} render "${_scenes}/not_an_object.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliMissingScene NO_FILE "${_tmp}/out.png"
  REGEX "no_such_scene.json: cannot open scene file"
  COMMAND ${_mb} render "${_scenes}/no_such_scene.json" -o "${_tmp}/out.png")
# A truncated DEM is an error (not a warning): file and record named.
minibay_add_cli_failure_test(CliTruncatedDem NO_FILE "${_tmp}/out.png"
  REGEX "terrain: .*truncated/sf_north.dem: Record B profile [0-9]+ of 370"
  FIXTURES truncated_dem
  COMMAND ${_mb} render "${_scenes}/small.json" -o "${_tmp}/out.png" --dem-dir "${_tmp}/truncated")
# Outputs that cannot be written; an existing file survives a failed render.
minibay_add_cli_failure_test(CliOutputFolderMissing NO_FILE "${_tmp}/missing/out.png"
  REGEX "missing/out.png: output image: folder '.*missing' does not exist"
  COMMAND ${_mb} render "${_scenes}/small.json" -o "${_tmp}/missing/out.png" --size 64x64)
minibay_add_cli_failure_test(CliOutputIsFolder
  REGEX "output image: is a folder"
  COMMAND ${_mb} render "${_scenes}/small.json" -o "${_tmp}" --size 64x64)
minibay_add_cli_failure_test(CliKeepsExistingOutput
  KEEP_FILE "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline/TestMiniBayTerrainRender.png"
  REGEX "bad_type.json: camera.fov"
  COMMAND ${_mb} render "${_scenes}/bad_type.json"
    -o "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline/TestMiniBayTerrainRender.png")
# Usage errors.
minibay_add_cli_failure_test(CliBadSize NO_FILE "${_tmp}/out.png"
  REGEX "--size: expected WxH"
  COMMAND ${_mb} render "${_scenes}/small.json" -o "${_tmp}/out.png" --size big)
minibay_add_cli_failure_test(CliNoSubcommand REGEX "subcommand"
  COMMAND ${_mb})
# Without an X server: a clear error instead of VTK's abort.
minibay_add_cli_failure_test(CliNoDisplay NO_FILE "${_tmp}/nodisplay.png"
  REGEX "cannot open the X display"
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY
    ${_mb} render "${_scenes}/small.json" -o "${_tmp}/nodisplay.png")
minibay_add_cli_failure_test(CliNumberOverflow NO_FILE "${_tmp}/out.png"
  REGEX "number_overflow.json: JSON .*(number|overflow)"
  COMMAND ${_mb} render "${_scenes}/number_overflow.json" -o "${_tmp}/out.png")

# The atmosphere's keys (haze, clouds.shadows).
minibay_add_cli_failure_test(CliHazeType NO_FILE "${_tmp}/out.png"
  REGEX "bad_haze_type.json: haze: expected true, false or an object"
  COMMAND ${_mb} render "${_scenes}/bad_haze_type.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliHazeDensity NO_FILE "${_tmp}/out.png"
  REGEX "bad_haze_density.json: haze.density: .*"
  COMMAND ${_mb} render "${_scenes}/bad_haze_density.json" -o "${_tmp}/out.png")
minibay_add_cli_failure_test(CliShadowStrength NO_FILE "${_tmp}/out.png"
  REGEX "bad_shadow_strength.json: clouds.shadows.strength: .*"
  COMMAND ${_mb} render "${_scenes}/bad_shadow_strength.json" -o "${_tmp}/out.png")

# The scene library's headers: every declaration inside its include guard,
# and MiniBayScene.h's list of top-level keys the keys the scene accepts.
add_test(NAME MiniBay::SceneHeaderGuards
  COMMAND "${CMAKE_COMMAND}" -DMODE=guards "-DDIR=${PROJECT_SOURCE_DIR}/Filters/Scene"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/SceneHeaderCheck.cmake")
add_test(NAME MiniBay::SceneHeaderKeys
  COMMAND "${CMAKE_COMMAND}" -DMODE=keys "-DHEADER=${PROJECT_SOURCE_DIR}/Filters/Scene/MiniBayScene.h"
    "-DMINIBAY=$<TARGET_FILE:minibay>" "-DSCENE=${_scenes}/unknown_key.json" "-DOUT=${_tmp}/keys.png"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/SceneHeaderCheck.cmake")
# The libraries' messages name scene keys and properties, never the command's flags.
add_test(NAME MiniBay::LibraryMessagesNoFlags
  COMMAND "${CMAKE_COMMAND}" -DMODE=flags "-DDIR=${PROJECT_SOURCE_DIR}/Filters"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/SceneHeaderCheck.cmake")
set_tests_properties(MiniBay::SceneHeaderGuards MiniBay::SceneHeaderKeys MiniBay::LibraryMessagesNoFlags PROPERTIES
  LABELS "scene" ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}")

# minibay.scene takes every display value from the reader's description, no
# defaults of its own (plain Python, no ParaView).
find_package(Python3 COMPONENTS Interpreter QUIET)
if (Python3_Interpreter_FOUND)
  add_test(NAME MiniBay::SceneDescriptionDefaults
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/Python/TestSceneDescriptionDefaults.py"
      "${PROJECT_SOURCE_DIR}/Filters/Scene/scene.py")
  set_tests_properties(MiniBay::SceneDescriptionDefaults PROPERTIES LABELS "scene;plugin")
endif ()
