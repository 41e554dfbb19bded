# Clouds and OpenVDB I/O (label `clouds`).
minibay_add_cxx_tests(MiniBayCloudTests
  TESTS
    TestMiniBayCloudNoise
    TestMiniBayCloudSource
    TestMiniBayCloudField
    TestMiniBayCloudLimits
    TestMiniBayVDBRoundTrip
    TestMiniBayVDBReaderBadInput
  LIBS MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds
  LABELS clouds)
target_include_directories(MiniBayCloudTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core" "${PROJECT_SOURCE_DIR}/Filters/Terrain" "${PROJECT_SOURCE_DIR}/Filters/Models" "${PROJECT_SOURCE_DIR}/Filters/Clouds")

# The scene file's `clouds` section.
minibay_add_cxx_tests(MiniBayCloudSceneTests
  RENDER_TESTS
    TestMiniBayCloudsScene
  LIBS MiniBayApp
  LABELS clouds)

# The scene reader computes each object once per scene time (a cloud scene:
# the cloud moves with the time).
minibay_add_cxx_tests(MiniBaySceneReaderTests
  TESTS
    TestMiniBaySceneReaderCache
  LIBS MiniBayApp
  LABELS scene)

# `minibay bake`: a scene's cloud field, and one cloud from options.
set(_tmp "${MINIBAY_TEST_TEMP_DIR}")
minibay_add_cli_test(CloudsBakeField
  FILE "${_tmp}/clouds_field.vdb"
  COMMAND $<TARGET_FILE:minibay> bake "${MINIBAY_TEST_INPUT_DIR}/clouds_field.json"
    -o "${_tmp}/clouds_field.vdb")
minibay_add_cli_test(CloudsBakeSingle
  FILE "${_tmp}/clouds_single.vdb"
  REGEX "wrote .*clouds_single.vdb: grid 'density', 1 cloud"
  COMMAND $<TARGET_FILE:minibay> bake --lon -122.44 --lat 37.765 --alt 1500 --radius 600
    --voxel-size 25 --seed 3 -o "${_tmp}/clouds_single.vdb")
# A field at 85.03 degrees north, inside Web Mercator (85.0511): accepted.
minibay_add_cli_test(CloudsBakeFieldNorth
  FILE "${_tmp}/clouds_field_north.vdb"
  REGEX "wrote .*clouds_field_north.vdb: grid 'density', 3 clouds"
  COMMAND $<TARGET_FILE:minibay> bake "${MINIBAY_TEST_INPUT_DIR}/clouds_field_north.json"
    -o "${_tmp}/clouds_field_north.vdb")
set_property(TEST MiniBay::CloudsBakeFieldNorth APPEND PROPERTY LABELS clouds)
set_tests_properties(MiniBay::CloudsBakeField PROPERTIES FIXTURES_SETUP clouds_field_vdb)
set_tests_properties(MiniBay::CloudsBakeSingle PROPERTIES FIXTURES_SETUP clouds_single_vdb)
set_property(TEST MiniBay::CloudsBakeField MiniBay::CloudsBakeSingle APPEND PROPERTY LABELS clouds)

# Bad input: one line naming the option or field, exit 1 or 2, no file left behind.
set(_bake $<TARGET_FILE:minibay> bake --lon -122.44 --lat 37.765 --alt 1500)
function(_minibay_clouds_bad name regex)
  minibay_add_cli_failure_test(CloudsBakeBad_${name}
    REGEX "${regex}"
    NO_FILE "${_tmp}/clouds_bad_${name}.vdb"
    COMMAND ${_bake} ${ARGN} -o "${_tmp}/clouds_bad_${name}.vdb")
  set_property(TEST MiniBay::CloudsBakeBad_${name} APPEND PROPERTY LABELS clouds)
endfunction ()
_minibay_clouds_bad(radius_zero "--radius: 0 m must be positive" --radius 0)
_minibay_clouds_bad(radius_nan "--radius: nan m must be positive" --radius nan)
_minibay_clouds_bad(voxel_zero "--voxel-size: 0 m must be positive" --voxel-size 0)
_minibay_clouds_bad(voxel_inf "--voxel-size: inf m must be positive" --voxel-size inf)
_minibay_clouds_bad(octaves "--octaves: 13 is outside 1-12" --octaves 13)
_minibay_clouds_bad(octaves_zero "--octaves: 0 is outside 1-12" --octaves 0)
_minibay_clouds_bad(falloff "--falloff-start: 1.3 must be below --falloff-end" --falloff-start 1.3)
_minibay_clouds_bad(budget "MemoryBudget: .* over the budget of 16 MiB" --voxel-size 2 --memory-budget 16)
minibay_add_cli_failure_test(CloudsBakeBad_no_center
  REGEX "--lon/--lat: give a scene file or the cloud's center"
  NO_FILE "${_tmp}/clouds_bad_no_center.vdb"
  COMMAND $<TARGET_FILE:minibay> bake --radius 500 -o "${_tmp}/clouds_bad_no_center.vdb")
set_property(TEST MiniBay::CloudsBakeBad_no_center APPEND PROPERTY LABELS clouds)
foreach (_name IN ITEMS both octaves falloff radius budget north)
  set(_regex_north "clouds_bad_north.json: clouds.field.lat: values must lie within \\[-85.0511, 85.0511\\]")
  set(_regex_both "clouds_bad_both.json: clouds: expected exactly one of 'cloud'")
  set(_regex_octaves "clouds_bad_octaves.json: clouds.octaves: ")
  set(_regex_falloff "clouds_bad_falloff.json: clouds.falloffStart: must be below")
  set(_regex_radius "clouds_bad_radius.json: clouds.cloud.radius: ")
  set(_regex_budget "clouds_bad_budget.json: clouds: MemoryBudget: ")
  minibay_add_cli_failure_test(CloudsBakeBadScene_${_name}
    REGEX "${_regex_${_name}}"
    NO_FILE "${_tmp}/clouds_bad_scene_${_name}.vdb"
    COMMAND $<TARGET_FILE:minibay> bake "${MINIBAY_TEST_INPUT_DIR}/clouds_bad_${_name}.json"
      -o "${_tmp}/clouds_bad_scene_${_name}.vdb")
  set_property(TEST MiniBay::CloudsBakeBadScene_${_name} APPEND PROPERTY LABELS clouds)
endforeach ()
# An unwritable output: clean error, nothing written.
minibay_add_cli_failure_test(CloudsBakeBad_unwritable
  REGEX "/nonexistent-dir/clouds.vdb: cannot write"
  COMMAND ${_bake} -o /nonexistent-dir/clouds.vdb)
# A failed bake over an existing file leaves it as it was.
minibay_add_cli_failure_test(CloudsBakeBad_keeps_old
  REGEX "--radius: "
  KEEP_FILE "${_tmp}/clouds_single.vdb"
  FIXTURES clouds_single_vdb
  COMMAND ${_bake} --radius=-3 -o "${_tmp}/clouds_single.vdb")
set_property(TEST MiniBay::CloudsBakeBad_unwritable MiniBay::CloudsBakeBad_keeps_old
  APPEND PROPERTY LABELS clouds)

# Hostile outputs and budgets (each a clean one-line error, exit 1):
# the largest budget over real memory (4.6 TiB dense), refused before allocating;
_minibay_clouds_bad(memory "MemoryBudget: .* exceeds this process's memory"
  --radius 4500 --voxel-size 1 --memory-budget 1e7)
# a write that fails half way (a file size limit of 16 KiB, SIGXFSZ ignored,
# as a full disk): an error, and the previous file byte for byte;
minibay_add_cli_failure_test(CloudsBakeBad_write_fails
  REGEX "clouds_single.vdb: cannot write: File too large"
  KEEP_FILE "${_tmp}/clouds_single.vdb"
  FIXTURES clouds_single_vdb
  COMMAND /bin/bash -c "trap '' XFSZ && ulimit -f 16 && exec \"$0\" \"$@\""
    ${_bake} --radius 600 --voxel-size 25 -o "${_tmp}/clouds_single.vdb")
# a FIFO or a device as the output, refused before the bake (and never opened);
minibay_add_cli_failure_test(CloudsBakeBad_fifo
  REGEX "clouds_bad_fifo.vdb: cannot write: is a FIFO"
  COMMAND /bin/bash -c "trap 'rm -f \"$1\"' EXIT && rm -f \"$1\" && mkfifo \"$1\" && \"$0\" bake --lon -122.44 --lat 37.765 -o \"$1\""
    $<TARGET_FILE:minibay> "${_tmp}/clouds_bad_fifo.vdb")
minibay_add_cli_failure_test(CloudsBakeBad_device
  REGEX "/dev/null: cannot write: is a device"
  COMMAND ${_bake} -o /dev/null)
# the scene file itself as the output: refused, the scene kept.
minibay_add_cli_failure_test(CloudsBakeBad_output_is_scene
  REGEX "clouds_self.json: cannot write: it is an input of the bake"
  COMMAND /bin/bash -c "cp \"$1\" \"$2\" && trap 'cmp -s \"$1\" \"$2\" || exit 99' EXIT && \"$0\" bake \"$2\" -o \"$2\""
    $<TARGET_FILE:minibay> "${MINIBAY_TEST_INPUT_DIR}/clouds_field.json" "${_tmp}/clouds_self.json")
# 100,000 clouds over the globe at 100 km voxels, every value in range: baked in bounded time.
minibay_add_cli_test(CloudsBakeGlobe
  FILE "${_tmp}/clouds_globe.vdb"
  REGEX "wrote .*clouds_globe.vdb: grid 'density', 100000 clouds"
  COMMAND $<TARGET_FILE:minibay> bake "${MINIBAY_TEST_INPUT_DIR}/clouds_globe.json"
    -o "${_tmp}/clouds_globe.vdb")
set_property(TEST MiniBay::CloudsBakeBad_write_fails MiniBay::CloudsBakeBad_fifo
  MiniBay::CloudsBakeBad_device MiniBay::CloudsBakeBad_output_is_scene MiniBay::CloudsBakeGlobe
  APPEND PROPERTY LABELS clouds)
set_tests_properties(MiniBay::CloudsBakeGlobe PROPERTIES TIMEOUT 120)

# Interoperability of the baked files: vdb_print, python3-openvdb, Blender.
find_program(MINIBAY_VDB_PRINT vdb_print)
if (MINIBAY_VDB_PRINT)
  add_test(NAME MiniBay::CloudsVdbPrint
    COMMAND "${CMAKE_COMMAND}" "-DVDB_PRINT=${MINIBAY_VDB_PRINT}"
      "-DFILE=${_tmp}/clouds_field.vdb" -DVOXEL=50
      -P "${PROJECT_SOURCE_DIR}/Testing/Clouds/CheckVdbPrint.cmake")
  set_tests_properties(MiniBay::CloudsVdbPrint PROPERTIES
    LABELS "clouds;interop" FIXTURES_REQUIRED clouds_field_vdb)
endif ()
set(MINIBAY_SYSTEM_PYTHON "/usr/bin/python3" CACHE FILEPATH
  "Debian's python3, which has python3-openvdb (pyopenvdb) and ParaView's vtkmodules")
if (MINIBAY_ENABLE_PYTHON) # it also reads the file back through the wrapped reader
  add_test(NAME MiniBay::CloudsPyOpenVDB
    COMMAND "${MINIBAY_SYSTEM_PYTHON}" "${PROJECT_SOURCE_DIR}/Testing/Python/TestMiniBayVDBPython.py"
      "${_tmp}/clouds_single.vdb")
  set_tests_properties(MiniBay::CloudsPyOpenVDB PROPERTIES ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}"
    LABELS "clouds;interop" FIXTURES_REQUIRED clouds_single_vdb)
endif ()
add_test(NAME MiniBay::CloudsBlender
  COMMAND "${MINIBAY_SYSTEM_PYTHON}" "${PROJECT_SOURCE_DIR}/Testing/Python/TestMiniBayVDBBlenderRun.py"
    "${_tmp}/clouds_field.vdb")
set_tests_properties(MiniBay::CloudsBlender PROPERTIES ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}"
  LABELS "clouds;interop" FIXTURES_REQUIRED clouds_field_vdb SKIP_RETURN_CODE 125 TIMEOUT 300)
