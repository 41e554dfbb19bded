# MiniBay's tests. Every test runs under Xvfb when started through
# scripts/run-tests.sh (ctest itself does not start an X server).
set(MINIBAY_TESTING_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(MINIBAY_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(MINIBAY_TEST_INPUT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Input")
set(MINIBAY_TEST_TEMP_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${MINIBAY_TEST_TEMP_DIR}")

set(MINIBAY_TEST_ENVIRONMENT
  "MINIBAY_DEM_DIR=${MINIBAY_DEM_DIR}"
  "MINIBAY_SRTM_DIR=${MINIBAY_SRTM_DIR}"
  "MINIBAY_COAST_DIR=${MINIBAY_COAST_DIR}"
  "MINIBAY_OSM_DIR=${MINIBAY_OSM_DIR}"
  "MINIBAY_WEATHER_DIR=${MINIBAY_WEATHER_DIR}"
  "MINIBAY_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "MINIBAY_TEST_INPUT_DIR=${MINIBAY_TEST_INPUT_DIR}"
  "MINIBAY_TEST_TEMP_DIR=${MINIBAY_TEST_TEMP_DIR}"
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
  "VTK_DEFAULT_OPENGL_WINDOW=vtkXOpenGLRenderWindow")

#[==[
minibay_add_cxx_tests(<driver>
  [TESTS <TestA> ...]          # plain tests: TestA.cxx defines int TestA(int, char*[])
  [RENDER_TESTS <TestB> ...]   # regression-image tests: compared with Data/Baseline/TestB.png
  [LIBS <targets> ...]
  [LABELS <labels> ...])
One driver executable holds every test of a group (fewer links, faster builds).
A test returns 0 on success, 125 to skip (for example when the DEMs are absent).
#]==]
function(minibay_add_cxx_tests driver)
  cmake_parse_arguments(arg "" "" "TESTS;RENDER_TESTS;LIBS;LABELS" ${ARGN})
  set(_files)
  foreach (_t IN LISTS arg_TESTS arg_RENDER_TESTS)
    list(APPEND _files "${_t}.cxx")
  endforeach ()
  create_test_sourcelist(_srcs "${driver}.cxx" ${_files})
  add_executable(${driver} ${_srcs})
  target_include_directories(${driver} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${driver} PRIVATE ${arg_LIBS} VTK::TestingCore VTK::TestingRendering)
  target_compile_options(${driver} PRIVATE ${MINIBAY_WARNING_FLAGS})
  set(_modules VTK::RenderingOpenGL2)
  foreach (_lib IN LISTS arg_LIBS)
    if (_lib MATCHES "^(VTK|MiniBay)::")
      list(APPEND _modules ${_lib})
    endif ()
  endforeach ()
  vtk_module_autoinit(TARGETS ${driver} MODULES ${_modules})
  foreach (_t IN LISTS arg_TESTS)
    add_test(NAME "MiniBay::${_t}"
      COMMAND ${driver} ${_t} -D "${MINIBAY_DEM_DIR}" -T "${MINIBAY_TEST_TEMP_DIR}")
    set_tests_properties("MiniBay::${_t}" PROPERTIES
      ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" SKIP_RETURN_CODE 125 LABELS "${arg_LABELS}")
  endforeach ()
  foreach (_t IN LISTS arg_RENDER_TESTS)
    add_test(NAME "MiniBay::${_t}"
      COMMAND ${driver} ${_t} -D "${MINIBAY_DEM_DIR}" -T "${MINIBAY_TEST_TEMP_DIR}"
        -V "${MINIBAY_BASELINE_DIR}/${_t}.png")
    set_tests_properties("MiniBay::${_t}" PROPERTIES
      ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" SKIP_RETURN_CODE 125 LABELS "render;${arg_LABELS}")
  endforeach ()
endfunction ()

#[==[
minibay_add_cli_failure_test(<name> REGEX <regex> [NO_FILE <path>] [KEEP_FILE <path>]
  [FIXTURES <fixture>...] COMMAND <args>...)
Runs a command that must fail cleanly: exit code 1 or 2 (a crash fails),
stderr matching REGEX, no file (nor temporary) at NO_FILE afterwards, and
KEEP_FILE unchanged.
minibay_add_cli_test(<name> [REGEX <regex>] [FILE <path>] [FIXTURES ...] COMMAND <args>...)
Runs a command that must succeed (exit 0) and write FILE.
#]==]
function(_minibay_add_run_test name expect)
  cmake_parse_arguments(arg "" "REGEX;NO_FILE;KEEP_FILE;FILE" "COMMAND;FIXTURES" ${ARGN})
  add_test(NAME "MiniBay::${name}"
    COMMAND "${CMAKE_COMMAND}"
      "-DCOMMAND=${arg_COMMAND}" "-DREGEX=${arg_REGEX}" "-DNO_FILE=${arg_NO_FILE}"
      "-DKEEP_FILE=${arg_KEEP_FILE}" "-DFILE=${arg_FILE}" "-DEXPECT=${expect}"
      -P "${MINIBAY_TESTING_DIR}/RunCommand.cmake")
  set_tests_properties("MiniBay::${name}" PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" LABELS "cli")
  if (arg_FIXTURES)
    set_tests_properties("MiniBay::${name}" PROPERTIES FIXTURES_REQUIRED "${arg_FIXTURES}")
  endif ()
endfunction ()
function(minibay_add_cli_failure_test name)
  _minibay_add_run_test(${name} fail ${ARGN})
endfunction ()
function(minibay_add_cli_test name)
  _minibay_add_run_test(${name} success ${ARGN})
endfunction ()

add_subdirectory(Cxx)

# Installation: another project finds MiniBay with find_package(MiniBay).
add_test(NAME MiniBay::InstallFindPackage
  COMMAND "${CMAKE_COMMAND}" "-DBUILD=${CMAKE_BINARY_DIR}"
    "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/Install" "-DWORK=${MINIBAY_TEST_TEMP_DIR}/install"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake")
set_tests_properties(MiniBay::InstallFindPackage PROPERTIES LABELS "install" TIMEOUT 600)
