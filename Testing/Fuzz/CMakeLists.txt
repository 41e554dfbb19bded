# Fuzz targets: one libFuzzer entry point (LLVMFuzzerTestOneInput) per parser.
#
# With MINIBAY_FUZZ (clang), each target is a libFuzzer binary bin/fuzz_<name>
# (-fsanitize=fuzzer,address,undefined); scripts/fuzz.sh <name> <minutes> runs
# a session. In the normal build each target is linked with MiniBayFuzzReplay.cxx
# instead, a main() that runs it over every file of its corpus, and registered
# as the test MiniBay::Fuzz<Name>Replay (label `fuzz`), so every input that
# once crashed stays fixed. docs/fuzzing.md describes both.
set(MINIBAY_FUZZ_DATA_DIR "${PROJECT_SOURCE_DIR}/Testing/Data/Fuzz")

#[==[
minibay_add_fuzz_target(<name> SOURCES <files>... [LIBS <targets>...])
<name> is the corpus folder Testing/Data/Fuzz/<name>/ (seeds and minimized
crashers, with Testing/Data/Fuzz/<name>.dict beside it).
#]==]
function(minibay_add_fuzz_target name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  set(_modules)
  foreach (_lib IN LISTS arg_LIBS)
    if (_lib MATCHES "^(VTK|MiniBay)::")
      list(APPEND _modules ${_lib})
    endif ()
  endforeach ()
  if (MINIBAY_FUZZ)
    set(_exe "fuzz_${name}")
    add_executable(${_exe} ${arg_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/MiniBayFuzzUtilities.cxx")
    target_link_options(${_exe} PRIVATE -fsanitize=fuzzer)
  else ()
    set(_exe "MiniBayFuzzReplay_${name}")
    add_executable(${_exe} ${arg_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/MiniBayFuzzUtilities.cxx"
      "${CMAKE_CURRENT_SOURCE_DIR}/MiniBayFuzzReplay.cxx")
    string(SUBSTRING "${name}" 0 1 _first)
    string(TOUPPER "${_first}" _first)
    string(SUBSTRING "${name}" 1 -1 _rest)
    add_test(NAME "MiniBay::Fuzz${_first}${_rest}Replay"
      COMMAND ${_exe} "${MINIBAY_FUZZ_DATA_DIR}/${name}")
    set_tests_properties("MiniBay::Fuzz${_first}${_rest}Replay" PROPERTIES
      LABELS "fuzz" TIMEOUT 600
      ENVIRONMENT "MINIBAY_DEM_DIR=${MINIBAY_DEM_DIR}")
  endif ()
  target_include_directories(${_exe} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/Filters/Core" "${PROJECT_SOURCE_DIR}/Filters/Terrain" "${PROJECT_SOURCE_DIR}/Filters/Models" "${PROJECT_SOURCE_DIR}/Filters/Clouds")
  target_link_libraries(${_exe} PRIVATE ${arg_LIBS})
  target_compile_options(${_exe} PRIVATE ${MINIBAY_WARNING_FLAGS})
  if (_modules)
    vtk_module_autoinit(TARGETS ${_exe} MODULES ${_modules})
  endif ()
endfunction ()

# One line per parser.
minibay_add_fuzz_target(dem SOURCES FuzzDEM.cxx LIBS MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::CommonDataModel)
minibay_add_fuzz_target(gltf SOURCES FuzzGLTF.cxx LIBS MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::CommonDataModel)
minibay_add_fuzz_target(vdb SOURCES FuzzVDB.cxx LIBS MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::CommonDataModel)
minibay_add_fuzz_target(scene SOURCES FuzzScene.cxx LIBS MiniBayApp)
if (TARGET MiniBay::Transit)
  minibay_add_fuzz_target(gtfs SOURCES FuzzGTFS.cxx LIBS MiniBay::Transit)
endif ()
if (TARGET MiniBay::Map)
  minibay_add_fuzz_target(map SOURCES FuzzMap.cxx LIBS MiniBay::Map VTK::FiltersSources)
endif ()
if (TARGET MiniBay::Map)
  minibay_add_fuzz_target(tile SOURCES FuzzMapTile.cxx LIBS MiniBay::Map VTK::FiltersSources)
endif ()
minibay_add_fuzz_target(image SOURCES FuzzImage.cxx LIBS MiniBay::Models VTK::IOImage)
