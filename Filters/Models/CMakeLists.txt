# MiniBay::Models: glTF models, their placement, the scene catalog, trains.
set(classes
  vtkMiniBayGLBWriter
  vtkMiniBayGLTFModelReader
  vtkMiniBayModelPlacement
  vtkMiniBaySceneCatalog
  vtkMiniBayTimedTrainSource
  vtkMiniBayTrainCars
  vtkMiniBayTrainSource)
# The train motion and car placement cores are shared with MiniBay::Transit;
# a model's parts in scene axes (the trains' cars, the scene's glyph cars);
# the parameter table (installed, not wrapped).
set(nowrap_headers
  MiniBayCarPlacement.h
  MiniBayModelParts.h
  MiniBayModelsParameters.h
  MiniBayTrainMotion.h)
set(private_headers
  MiniBayGLTFCheck.h
  MiniBayImageCheck.h)
set(sources
  MiniBayCarPlacement.cxx
  MiniBayGLTFCheck.cxx
  MiniBayImageCheck.cxx
  MiniBayModelParts.cxx
  MiniBayTrainMotion.cxx)

vtk_module_add_module(MiniBay::Models
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})

vtk_module_compile_options(MiniBay::Models PRIVATE ${MINIBAY_WARNING_FLAGS})

# glTF checks and GLB writing use nlohmann-json.
vtk_module_find_package(PACKAGE nlohmann_json)
vtk_module_link(MiniBay::Models PRIVATE nlohmann_json::nlohmann_json)
