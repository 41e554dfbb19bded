# Every class of bad input the fuzzers found, through the entry points users
# meet: `minibay render` (DEM, glTF, scene file), `minibay bake` (scene file)
# and the .vdb reader from Python. Each must end with exit code 1, one line
# naming the file and the field (or byte offset), and no output left behind.
# The inputs are the regression files of Testing/Data/Fuzz (also replayed by
# the fuzz targets, label `fuzz`).
set(_mb "$<TARGET_FILE:minibay>")
set(_fuzz "${PROJECT_SOURCE_DIR}/Testing/Data/Fuzz")
set(_ftmp "${MINIBAY_TEST_TEMP_DIR}/fuzz-cli")
file(MAKE_DIRECTORY "${_ftmp}")
set(_camera [=["camera": { "eye": { "lon": -122.43, "lat": 37.70, "alt": 6000 },
    "lookAt": { "lon": -122.44, "lat": 37.79, "alt": 0 } }]=])

# DEMs: a scene whose terrain is the bad DEM (resolved in --dem-dir).
foreach (_case IN ITEMS
    "scattered-profiles|Record B profile positions span a mosaic of 14867 x 193737 posts for the 8 posts present"
    "easting-overflow|Record B profile 1 of 2 first post \\(byte 1049\\).*outside UTM's easting"
    "corner-overflow|Record A corner \\(byte 547\\).*outside UTM's easting"
    "tiny-spacing|Record A spatial resolution \\(byte 817\\).*is outside 0.01-100000 m"
    "huge-profile|Record B profile 1 of 2 \\(byte 1037\\): 100000 elevations need 603520 bytes.*truncated")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _regex)
  file(WRITE "${_ftmp}/dem-${_name}.json"
    "{ \"terrain\": { \"dems\": [\"regression-${_name}.dem\"] }, ${_camera} }\n")
  minibay_add_cli_failure_test(CliFuzzDem-${_name} NO_FILE "${_ftmp}/out.png"
    REGEX "^minibay: error: [^\n]*dem-${_name}.json: terrain: [^\n]*regression-${_name}.dem: ${_regex}[^\n]*\n$"
    COMMAND ${_mb} render "${_ftmp}/dem-${_name}.json" -o "${_ftmp}/out.png" --size 64x64
      --dem-dir "${_fuzz}/dem")
endforeach ()

# glTF models: a scene placing the bad model.
foreach (_case IN ITEMS
    "accessor-past-view.gltf|accessors\\[0\\]: 1000000 elements of 12 bytes.*bufferViews\\[0\\] has 36"
    "accessor-offset-past-view.gltf|accessors\\[1\\]: 3 elements of 12 bytes from byte 2147483644"
    "no-buffer-views.gltf|accessors\\[0\\].bufferView: index 0 but bufferViews has 0 entries"
    "glb-without-bin.glb|buffers\\[0\\]: no uri, and only buffers\\[0\\] of a .glb may use its BIN chunk"
    "deep-extensions.gltf|JSON nested deeper than 64 levels"
    "missing-component-type.gltf|accessors\\[0\\].componentType: required key missing"
    "channel-without-target.gltf|animations\\[0\\].channels\\[0\\].target: required key missing"
    "buffer-not-object.gltf|buffers\\[0\\]: expected an object"
    "node-cycle.gltf|nodes\\[0\\]: lies on a cycle of children"
    "index-past-vertices.gltf|mesh 0 has a vertex index 7 outside its 3 vertices"
    "material-without-pbr.gltf|materials\\[0\\].pbrMetallicRoughness: required key missing")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _regex)
  file(WRITE "${_ftmp}/gltf-${_name}.json"
    "{ \"models\": [ { \"id\": \"m\", \"file\": \"${_fuzz}/gltf/regression-${_name}\", "
    "\"lon\": -122.44, \"lat\": 37.75 } ], ${_camera} }\n")
  minibay_add_cli_failure_test(CliFuzzGltf-${_name} NO_FILE "${_ftmp}/out.png"
    REGEX "^minibay: error: [^\n]*gltf-${_name}.json: models\\[0\\].file: [^\n]*regression-${_name}: corrupt glTF: ${_regex}[^\n]*\n$"
    COMMAND ${_mb} render "${_ftmp}/gltf-${_name}.json" -o "${_ftmp}/out.png" --size 64x64)
endforeach ()

# Scene files: nesting beyond the bound, for render and bake.
string(REPEAT "[" 100000 _open)
string(REPEAT "]" 100000 _close)
file(WRITE "${_ftmp}/deep.json" "{ \"description\": ${_open}${_close} }\n")
minibay_add_cli_failure_test(CliFuzzSceneDeep NO_FILE "${_ftmp}/out.png"
  REGEX "^minibay: error: [^\n]*deep.json: JSON nested deeper than 64 levels\n$"
  COMMAND ${_mb} render "${_ftmp}/deep.json" -o "${_ftmp}/out.png" --size 64x64)
minibay_add_cli_failure_test(CliFuzzBakeDeep NO_FILE "${_ftmp}/out.vdb"
  REGEX "^minibay: error: [^\n]*deep.json: JSON nested deeper than 64 levels\n$"
  COMMAND ${_mb} bake "${_ftmp}/deep.json" -o "${_ftmp}/out.vdb")

# .vdb files through the reader in Python (Debian's python3 with ParaView's vtkmodules).
if (MINIBAY_ENABLE_PYTHON)
  set(MINIBAY_SYSTEM_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Debian's python3, which has python3-openvdb (pyopenvdb) and ParaView's vtkmodules")
  add_test(NAME MiniBay::PythonFuzzVDB
    COMMAND "${MINIBAY_SYSTEM_PYTHON}" "${PROJECT_SOURCE_DIR}/Testing/Python/TestFuzzVDBPython.py"
      "${_fuzz}/vdb")
  set_tests_properties(MiniBay::PythonFuzzVDB PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" LABELS "python;clouds" TIMEOUT 300)
endif ()
