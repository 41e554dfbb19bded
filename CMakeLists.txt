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

set(MINIBAY_SRTM_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/srtm3" CACHE PATH
  "Folder holding the Bay's 3-arc-second terrain (N37W123.hgt ...); MINIBAY_SRTM_DIR in the environment overrides it at run time")

set(MINIBAY_COAST_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/coast" CACHE PATH
  "Folder holding the Bay's shoreline (gshhg_land_bayarea.geojson); MINIBAY_COAST_DIR in the environment overrides it at run time")

set(MINIBAY_WEATHER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/weather" CACHE PATH
  "Folder holding the weather grids (nbm-multilevel-tcdc.grib2 ...); MINIBAY_WEATHER_DIR in the environment overrides it at run time")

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

# One VTK module per folder; the folders read as the system:
#   Filters/Core      the scene frame and geodesy
#   Filters/Terrain   USGS DEMs to the terrain mesh, the terrain probe
#   Filters/Models    glTF models, placement, the scene catalog, trains
#   Filters/Clouds    the cloud model, cloud sources, OpenVDB I/O
#   Filters/Transit   GTFS feeds
#   Filters/Map       the city from OpenStreetMap
#   Filters/Weather   weather grids (GRIB, netCDF) read into the scene frame, clouds from them
#   Filters/World     the whole Bay as streamed tiles (quadtree, selection, cache)
#   Filters/Rendering  the sun, the atmosphere, the stylized and cloud mappers
#   Filters/Interaction  the interactor style (orbit and flight over the terrain)
#   Filters/Scene      scene files: parser, sections, vtkMiniBaySceneReader
#   Filters/Web        the tiled world as OGC 3D Tiles 1.1 + glTF for web viewers
#   Plugin/Representations  ParaView's representations (with the plugin only)
set(minibay_module_dirs
  Filters/Core
  Filters/Terrain
  Filters/Models
  Filters/Clouds
  Filters/Transit
  Filters/Map
  Filters/Rendering
  Filters/Weather
  Filters/World
  Filters/Interaction
  Filters/Scene
  Filters/Web)
set(minibay_module_files)
set(minibay_request_modules)
foreach (_dir IN LISTS minibay_module_dirs)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/vtk.module")
    list(APPEND minibay_module_files "${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/vtk.module")
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/vtk.module" _name LIMIT_COUNT 2)
    list(GET _name 1 _name)
    string(STRIP "${_name}" _name)
    list(APPEND minibay_request_modules "${_name}")
  endif ()
endforeach ()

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
    CONTENT "\"\"\"MiniBay: San Francisco in 3D on VTK. One module per area: minibay.MiniBayCore (frame, geodesy), MiniBayTerrain, MiniBayModels, MiniBayClouds, MiniBayTransit, MiniBayMap, MiniBayRendering, MiniBayInteraction (the interactor style), MiniBayScene.\"\"\"\n")
  # minibay.MiniBayFilters, the single data module of MiniBay 0.1, re-exports
  # the data-side modules so that older scripts keep working.
  file(GENERATE
    OUTPUT "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay/MiniBayFilters.py"
    CONTENT "\"\"\"MiniBay 0.1's data module, now split by area (kept for older scripts).\"\"\"\nfrom .MiniBayCore import *\nfrom .MiniBayTerrain import *\nfrom .MiniBayModels import *\nfrom .MiniBayClouds import *\n")
  # The GUI macro that runs OpenScene on a scene opened with File > Open.
  install(FILES Filters/Scene/MiniBayOpenScene.py DESTINATION "${CMAKE_INSTALL_DATADIR}/minibay")
  # minibay.scene: OpenScene(), a scene file as a ParaView pipeline.
  configure_file(Filters/Scene/scene.py
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay/scene.py" COPYONLY)
  install(FILES "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay/__init__.py"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay/MiniBayFilters.py"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/minibay/scene.py"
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
