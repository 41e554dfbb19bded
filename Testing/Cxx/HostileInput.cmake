# Hostile input through the `minibay` command (Testing/Python/TestHostileInput.py):
# FIFOs, devices, sparse files of gigabytes, format strings in -o, outputs that
# are inputs or FIFOs, degenerate cameras, absurd times, NULs in names, huge
# keys. One test per case; each must end in a clean error (or the documented
# success), within its time and memory limits.
find_package(Python3 COMPONENTS Interpreter QUIET)
if (Python3_Interpreter_FOUND AND TARGET minibay)
  set(_script "${PROJECT_SOURCE_DIR}/Testing/Python/TestHostileInput.py")
  execute_process(COMMAND "${Python3_EXECUTABLE}" "${_script}" --list
    OUTPUT_VARIABLE _cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if (NOT _rc EQUAL 0)
    message(FATAL_ERROR "TestHostileInput.py --list failed (${_rc})")
  endif ()
  string(REPLACE "\n" ";" _cases "${_cases}")
  foreach (_case IN LISTS _cases)
    add_test(NAME MiniBay::Hostile.${_case}
      COMMAND "${Python3_EXECUTABLE}" "${_script}" --minibay "$<TARGET_FILE:minibay>"
        --temp "${MINIBAY_TEST_TEMP_DIR}" --dem-dir "${MINIBAY_DEM_DIR}" ${_case})
    set_tests_properties(MiniBay::Hostile.${_case} PROPERTIES
      LABELS "cli;hostile" SKIP_RETURN_CODE 125 TIMEOUT 300
      ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}")
  endforeach ()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_script}")
endif ()
