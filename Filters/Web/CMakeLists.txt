# MiniBay::Web: the tiled world as OGC 3D Tiles 1.1 for web viewers (three.js,
# CesiumJS, loaders.gl).
set(classes
  vtkMiniBayWebExporter)
# Plain-C++ cores (installed, not wrapped).
set(nowrap_headers
  MiniBayWebFrame.h
  MiniBayWebGLB.h)
set(sources
  MiniBayWebFrame.cxx
  MiniBayWebGLB.cxx
  MiniBayWebTiles.cxx)

vtk_module_find_package(PACKAGE GeographicLib)
vtk_module_find_package(PACKAGE nlohmann_json)
find_package(Threads REQUIRED)

vtk_module_add_module(MiniBay::Web
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS MiniBayWebTiles.h)

vtk_module_include(MiniBay::Web PRIVATE ${GeographicLib_INCLUDE_DIRS})
vtk_module_link(MiniBay::Web PRIVATE ${GeographicLib_LIBRARIES} nlohmann_json::nlohmann_json Threads::Threads)
vtk_module_compile_options(MiniBay::Web PRIVATE ${MINIBAY_WARNING_FLAGS})
