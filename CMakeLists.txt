cmake_minimum_required(VERSION 3.16)
project(MiniBay VERSION 0.1.0 LANGUAGES C CXX)

# ParaView's VTK::mpi needs MPI::MPI_C, hence C above; plugins need shared libs.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
include(CTest)

option(MINIBAY_ENABLE_PYTHON "Wrap MiniBay's VTK modules for Python (pvpython)" ON)
option(MINIBAY_ENABLE_PLUGIN "Build the ParaView plugin" ON)
option(MINIBAY_ENABLE_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MINIBAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MINIBAY_FUZZ "Build the libFuzzer targets of Testing/Fuzz (clang; -fsanitize=fuzzer,address,undefined)" OFF)

set(MINIBAY_DEM_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/usgs" CACHE PATH
  "Folder holding the USGS DEMs (sf_north.dem, sf_south.dem); MINIBAY_DEM_DIR in the environment overrides it at run time")

set(MINIBAY_OSM_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/osm" CACHE PATH
  "Folder holding the OpenStreetMap data (sf/*.geojson, tiles/); MINIBAY_OSM_DIR in the environment overrides it at run time")

find_program(CCACHE_PROGRAM ccache)
if (CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif ()

if (MINIBAY_SANITIZE)
  # Undefined behaviour fails the program, as an ASan report does.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()
# Fuzzing: every MiniBay object is instrumented for coverage and sanitized;
# only the fuzz targets link libFuzzer's main (Testing/Fuzz).
if (MINIBAY_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MINIBAY_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif ()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
    -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif ()

list(APPEND CMAKE_MODULE_PATH
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake"
  "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB"
  "/usr/share/cmake/geographiclib")

find_package(ParaView 5.11 REQUIRED)

# Warnings apply to our code only (ParaView's headers are system headers).
set(MINIBAY_WARNING_FLAGS -Wall -Wextra)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};${CMAKE_INSTALL_FULL_LIBDIR}")

# GLSL sources under Shaders/ are embedded at build time (vtk_encode_string).
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Shaders/CMakeLists.txt")
  add_subdirectory(Shaders)
endif ()

set(minibay_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module")
set(minibay_request_modules MiniBay::Filters)
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/Rendering/vtk.module")
  list(APPEND minibay_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/Rendering/vtk.module")
  list(APPEND minibay_request_modules MiniBay::Rendering)
endif ()

# Transit: GTFS feeds (network, stations, trains on their timetable).
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Transit/vtk.module")
  list(APPEND minibay_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Transit/vtk.module")
  list(APPEND minibay_request_modules MiniBay::Transit)
endif ()
# The city from OpenStreetMap.
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Map/vtk.module")
  list(APPEND minibay_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Map/vtk.module")
  list(APPEND minibay_request_modules MiniBay::Map)
endif ()

# ParaView representations: only with the plugin (they link ParaView's remoting).
if (MINIBAY_ENABLE_PLUGIN AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/Representations/vtk.module")
  list(APPEND minibay_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/Representations/vtk.module")
  list(APPEND minibay_request_modules MiniBay::Representations)
endif ()

vtk_module_scan(
  MODULE_FILES ${minibay_module_files}
  REQUEST_MODULES ${minibay_request_modules}
  PROVIDES_MODULES minibay_modules
  ENABLE_TESTS OFF)

vtk_module_build(
  MODULES ${minibay_modules}
  INSTALL_EXPORT MiniBay
  PACKAGE MiniBay
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/minibay"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MiniBay"
  VERSION "${PROJECT_VERSION}"
  SOVERSION 0)

if (MINIBAY_ENABLE_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
  # The representations are ParaView-side only (used through the plugin).
  set(minibay_python_modules ${minibay_modules})
  list(REMOVE_ITEM minibay_python_modules MiniBay::Representations)
  vtk_module_wrap_python(
    MODULES ${minibay_python_modules}
    PYTHON_PACKAGE minibay
    MODULE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
    BUILD_STATIC OFF
    INSTALL_EXPORT MiniBayPython
    TARGET MiniBay::MiniBayPython
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MiniBay"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    WRAPPED_MODULES minibay_wrapped_modules)
  # The package's __init__.py
  file(GENERATE
    OUTPUT "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay/__init__.py"
    CONTENT "\"\"\"MiniBay: San Francisco in 3D on VTK. Import classes from minibay.MiniBayFilters and minibay.MiniBayRendering.\"\"\"\n")
  install(FILES "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay/__init__.py"
    DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay")
endif ()

add_subdirectory(Apps)

if (MINIBAY_ENABLE_PLUGIN AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/CMakeLists.txt")
  add_subdirectory(Plugin)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

# Fuzz targets: libFuzzer binaries under MINIBAY_FUZZ, corpus-replay tests otherwise.
if (BUILD_TESTING OR MINIBAY_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()

if (MINIBAY_ENABLE_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # Each area keeps its benchmarks in Testing/Benchmarks/<Area>.cmake.
  file(GLOB _bench_lists "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Benchmarks/*.cmake")
  foreach (_b IN LISTS _bench_lists)
    include("${_b}")
  endforeach ()
endif ()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/MiniBayConfig.cmake.in
  "${CMAKE_BINARY_DIR}/MiniBayConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MiniBay")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/MiniBayConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/MiniBayConfig.cmake"
  "${CMAKE_BINARY_DIR}/MiniBayConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MiniBay")
