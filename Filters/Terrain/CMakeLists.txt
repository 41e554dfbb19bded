# MiniBay::Terrain: USGS DEMs to a terrain mesh, its coarse stand-in; the terrain probe.
set(classes
  vtkMiniBayTerrainLOD
  vtkMiniBayTerrainSource)
# Plain-C++ cores (installed, not wrapped): the DEM parser, the DEM mosaic,
# the parameter table and the probe every ground clamp uses (model placement, trains, transit,
# buildings, roads, the command line).
set(nowrap_headers
  MiniBayDEMMosaic.h
  MiniBayTerrainParameters.h
  MiniBayTerrainProbe.h
  MiniBayUSGSDEM.h)
set(sources
  MiniBayDEMMosaic.cxx
  MiniBayTerrainProbe.cxx
  MiniBayUSGSDEM.cxx)

vtk_module_add_module(MiniBay::Terrain
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers})

vtk_module_compile_options(MiniBay::Terrain PRIVATE ${MINIBAY_WARNING_FLAGS})
