# MiniBay::Terrain: USGS DEMs to a terrain mesh; the terrain probe.
set(classes
  vtkMiniBayTerrainSource)
# Plain-C++ cores (installed, not wrapped): the DEM parser and the probe
# used by model placement, trains, buildings and roads.
set(nowrap_headers
  MiniBayTerrainProbe.h
  MiniBayUSGSDEM.h)
set(sources
  MiniBayTerrainProbe.cxx
  MiniBayUSGSDEM.cxx)

vtk_module_add_module(MiniBay::Terrain
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers})

vtk_module_compile_options(MiniBay::Terrain PRIVATE ${MINIBAY_WARNING_FLAGS})
