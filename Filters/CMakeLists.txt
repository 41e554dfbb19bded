# MiniBay::Filters: data-side classes. Each area keeps its own block.

# Scene frame, geolocation, terrain.
set(frame_classes
  vtkMiniBayFrame
  vtkMiniBayGeolocate
  vtkMiniBayTerrainSource)
set(frame_private_headers
  MiniBayGeodesy.h
  MiniBayUSGSDEM.h)
# Plain C++ headers for every MiniBay library: Web Mercator (its latitude
# limit included) and atomic file output.
set(frame_public_headers
  MiniBayAtomicFile.h
  MiniBayMercator.h)
set(frame_sources
  MiniBayAtomicFile.cxx
  MiniBayGeodesy.cxx
  MiniBayUSGSDEM.cxx)



# Models, scene catalog, trains.
set(model_classes
  vtkMiniBayGLBWriter
  vtkMiniBayGLTFModelReader
  vtkMiniBayModelPlacement
  vtkMiniBaySceneCatalog
  vtkMiniBayTrainCars
  vtkMiniBayTrainSource)
set(model_private_headers
  MiniBayGLTFCheck.h
  MiniBayTrainMotion.h)
set(model_sources
  MiniBayGLTFCheck.cxx
  MiniBayTrainMotion.cxx)



# Clouds and OpenVDB I/O.
set(cloud_classes
  vtkMiniBayCloudSource
  vtkMiniBayCloudFieldSource
  vtkMiniBayVDBReader
  vtkMiniBayVDBWriter)
set(cloud_private_headers
  MiniBayCloudGrid.h
  MiniBayCloudModel.h
  MiniBayCloudNoise.h
  MiniBayVDBCheck.h)
set(cloud_sources
  MiniBayCloudGrid.cxx
  MiniBayCloudModel.cxx
  MiniBayVDBCheck.cxx)



vtk_module_find_package(PACKAGE GeographicLib)

vtk_module_add_module(MiniBay::Filters
  CLASSES ${frame_classes} ${model_classes} ${cloud_classes}
  SOURCES ${frame_sources} ${model_sources} ${cloud_sources}
  NOWRAP_HEADERS ${frame_public_headers}
  PRIVATE_HEADERS ${frame_private_headers} ${model_private_headers} ${cloud_private_headers})

vtk_module_include(MiniBay::Filters PRIVATE ${GeographicLib_INCLUDE_DIRS})
vtk_module_link(MiniBay::Filters PRIVATE ${GeographicLib_LIBRARIES})
vtk_module_compile_options(MiniBay::Filters PRIVATE ${MINIBAY_WARNING_FLAGS})

# Extra external packages per area go below.

# Models: glTF checks and writing use nlohmann-json.
vtk_module_find_package(PACKAGE nlohmann_json)
vtk_module_link(MiniBay::Filters PRIVATE nlohmann_json::nlohmann_json)

# Clouds: OpenVDB (with TBB) is public, for the C++-only GetGrid() accessors.
vtk_module_find_package(PACKAGE OpenVDB)
vtk_module_link(MiniBay::Filters PUBLIC OpenVDB::openvdb)
vtk_module_definitions(MiniBay::Filters PRIVATE "MINIBAY_FILTERS_VERSION=\"${PROJECT_VERSION}\"")



