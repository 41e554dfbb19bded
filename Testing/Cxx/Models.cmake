# Models, scene catalog, trains.
minibay_add_cxx_tests(MiniBayModelsTests
  TESTS
    TestMiniBayCarPlacement
    TestMiniBayGLTFModelReader
    TestMiniBayGLTFModelReaderBadInput
    TestMiniBayModelPlacement
    TestMiniBayModelPlacementBadValues
    TestMiniBaySceneCatalog
    TestMiniBayTimedTrainSource
    TestMiniBayTrainSource
    TestMiniBayTrainSourceBadInput
  LIBS MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::FiltersSources VTK::FiltersCore VTK::CommonTransforms
    VTK::CommonDataModel
  LABELS models)

# Hostile files and content around a glTF model (FIFOs, devices, sparse
# files, deep or huge hierarchies, textures, non-finite values).
minibay_add_cxx_tests(MiniBayModelsHostileTests
  TESTS
    TestMiniBayGLTFHostileContent
    TestMiniBayGLTFHostileFiles
  LIBS MiniBay::Core MiniBay::Models VTK::CommonDataModel VTK::IOCore VTK::IOImage
  LABELS models)

# Scene-level tests: the BART scene on the DEMs (skipped without them).
minibay_add_cxx_tests(MiniBayModelsSceneTests
  RENDER_TESTS
    TestMiniBayBartCarCloseUp
    TestMiniBayModelsScene
    TestMiniBayTrainsOnTerrain
    TestMiniBayTrainsStylized
  LIBS MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonDataModel VTK::IOImage
  LABELS models)
target_link_libraries(MiniBayModelsSceneTests PRIVATE MiniBayApp)

# Bad input through the command line: one clear line naming file and field, exit 1, no image.
function(minibay_models_bad_input name regex)
  minibay_add_cli_failure_test(ModelsBadInput_${name}
    REGEX "${regex}"
    NO_FILE "${MINIBAY_TEST_TEMP_DIR}/ModelsBadInput_${name}.png"
    COMMAND $<TARGET_FILE:minibay> render "${MINIBAY_TEST_INPUT_DIR}/models/bad_${name}.json"
      -o "${MINIBAY_TEST_TEMP_DIR}/ModelsBadInput_${name}.png" --size 64x64 -q)
  set_property(TEST "MiniBay::ModelsBadInput_${name}" APPEND PROPERTY LABELS models)
endfunction ()
minibay_models_bad_input(missing "models\\[0\\]\\.file: .*no_such_model\\.glb: glTF file not found")
minibay_models_bad_input(truncated "models\\[0\\]\\.file: .*truncated\\.glb: truncated \\.glb")
minibay_models_bad_input(corrupt "models\\[0\\]\\.file: .*corrupt\\.gltf: corrupt glTF")
minibay_models_bad_input(unsupported "models\\[0\\]\\.file: .*requires glTF extension 'KHR_draco_mesh_compression'")
minibay_models_bad_input(scale "bad_scale\\.json: models\\[0\\]\\.scale: must be > 0")
minibay_models_bad_input(latitude "bad_latitude\\.json: models\\[0\\]\\.lat: 91 is outside")
minibay_models_bad_input(heading "bad_heading\\.json: models\\[0\\]\\.heading")
minibay_models_bad_input(duplicate "models\\[1\\]\\.id: duplicate id 'm'")
minibay_models_bad_input(route "trains\\.lines\\[0\\]\\.route: needs at least 2 points, got 1")
minibay_models_bad_input(timetable "trains\\.lines\\[0\\]\\.trains\\[0\\]\\.stops\\[1\\]: timetable out of order")
minibay_models_bad_input(unknownid "bad_unknownid\\.json: trains\\.model: unknown id 'tram-car'")
minibay_models_bad_input(offterrain "bad_offterrain\\.json: trains\\.lines\\[0\\]: .*route: \\(-122\\.3[0-9]*, 37\\.76[0-9]*\\) is outside the terrain.*\"altitude\": \"absolute\"")

# Hostile model files through the command line: a FIFO (refused before it is
# opened, so nothing blocks; the timeout fails a regression fast) and a 3 GiB
# sparse .glb (refused from its size, nothing read). Made at configure time.
set(_mh "${MINIBAY_TEST_TEMP_DIR}/models-hostile")
file(MAKE_DIRECTORY "${_mh}")
if (NOT EXISTS "${_mh}/fifo.glb")
  execute_process(COMMAND mkfifo "${_mh}/fifo.glb")
endif ()
file(WRITE "${_mh}/huge.glb" "glTF")
execute_process(COMMAND truncate -s 3G "${_mh}/huge.glb")
foreach (_case IN ITEMS "fifo|is a FIFO, not a regular file" "huge|is 3.0 GiB, more than the 1.0 GiB")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _regex)
  file(WRITE "${_mh}/${_name}.json"
    "{ \"models\": [ { \"id\": \"m\", \"file\": \"${_name}.glb\", \"lon\": -122.44, \"lat\": 37.75 } ] }\n")
  minibay_add_cli_failure_test(ModelsBadInput_${_name}
    REGEX "${_name}\\.json: models\\[0\\]\\.file: [^\n]*${_name}\\.glb: glTF file ${_regex}"
    NO_FILE "${_mh}/${_name}.png"
    COMMAND $<TARGET_FILE:minibay> render "${_mh}/${_name}.json" -o "${_mh}/${_name}.png" --size 64x64 -q)
  set_tests_properties("MiniBay::ModelsBadInput_${_name}" PROPERTIES TIMEOUT 60)
  set_property(TEST "MiniBay::ModelsBadInput_${_name}" APPEND PROPERTY LABELS models)
endforeach ()

# The committed BART car is what minibay-bart-car generates, and it reads back.
add_test(NAME MiniBay::ModelsBartCarGenerate
  COMMAND minibay-bart-car "${MINIBAY_TEST_TEMP_DIR}/bart_car.glb")
set_tests_properties(MiniBay::ModelsBartCarGenerate PROPERTIES
  LABELS models FIXTURES_SETUP bart_car_glb)
add_test(NAME MiniBay::ModelsBartCarUpToDate
  COMMAND "${CMAKE_COMMAND}" -E compare_files
    "${MINIBAY_TEST_TEMP_DIR}/bart_car.glb" "${PROJECT_SOURCE_DIR}/Data/models/bart_car.glb")
set_tests_properties(MiniBay::ModelsBartCarUpToDate PROPERTIES
  LABELS models FIXTURES_REQUIRED bart_car_glb)

# The classes from pvpython.
find_program(MINIBAY_PVPYTHON pvpython)
if (MINIBAY_PVPYTHON AND MINIBAY_ENABLE_PYTHON)
  add_test(NAME MiniBay::PythonModels
    COMMAND "${MINIBAY_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/../Python/TestModelsPython.py")
  set_tests_properties(MiniBay::PythonModels PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" LABELS "models;python")
endif ()
