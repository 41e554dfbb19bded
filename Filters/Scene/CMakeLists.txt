# MiniBay::Scene: scene files. One parser and validation (MiniBayJson), one
# section per top-level key, the Scene that builds them into a renderer, and
# vtkMiniBaySceneReader, the same scene as pipeline objects for ParaView.
set(classes
  vtkMiniBaySceneReader)
# The scene library (plain C++ over the VTK modules; installed, not wrapped).
set(nowrap_headers
  MiniBayBuildingsSection.h
  MiniBayCarGlyphs.h
  MiniBayClock.h
  MiniBayCloudRendering.h
  MiniBayCloudsSection.h
  MiniBayHazeSection.h
  MiniBayImageOutput.h
  MiniBayJson.h
  MiniBayMapSection.h
  MiniBayModelsSection.h
  MiniBayScene.h
  MiniBayStyle.h
  MiniBayStyleSection.h
  MiniBayTerrainSection.h
  MiniBayTrainsSection.h
  MiniBayTransitSection.h
  MiniBayWorldSection.h)
set(sources
  MiniBayBuildingsSection.cxx
  MiniBayCarGlyphs.cxx
  MiniBayClock.cxx
  MiniBayCloudRendering.cxx
  MiniBayCloudsSection.cxx
  MiniBayHazeSection.cxx
  MiniBayImageOutput.cxx
  MiniBayJson.cxx
  MiniBayMapSection.cxx
  MiniBayModelsSection.cxx
  MiniBayScene.cxx
  MiniBaySceneSections.cxx
  MiniBayStyle.cxx
  MiniBayStyleSection.cxx
  MiniBayTerrainSection.cxx
  MiniBayTrainsSection.cxx
  MiniBayTransitSection.cxx
  MiniBayUpdate.cxx
  MiniBayWorldSection.cxx)

vtk_module_find_package(PACKAGE nlohmann_json)
vtk_module_find_package(PACKAGE date)

vtk_module_add_module(MiniBay::Scene
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers})

vtk_module_link(MiniBay::Scene
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE date::date-tz)
vtk_module_compile_options(MiniBay::Scene PRIVATE ${MINIBAY_WARNING_FLAGS})
vtk_module_definitions(MiniBay::Scene
  PRIVATE
    "MINIBAY_DEFAULT_DEM_DIR=\"${MINIBAY_DEM_DIR}\""
    "MINIBAY_DEFAULT_OSM_DIR=\"${MINIBAY_OSM_DIR}\""
    "MINIBAY_DEFAULT_SRTM_DIR=\"${MINIBAY_SRTM_DIR}\""
    "MINIBAY_DEFAULT_COAST_DIR=\"${MINIBAY_COAST_DIR}\""
    "MINIBAY_VERSION=\"${PROJECT_VERSION}\""
  PUBLIC
    "MINIBAY_VERSION_STRING=\"${PROJECT_VERSION}\"")
