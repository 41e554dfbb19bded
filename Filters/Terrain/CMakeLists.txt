# MiniBay::Terrain: USGS DEMs to a terrain mesh, its coarse stand-in; any
# GDAL raster and the DEMs blended in one elevation model, its Web Mercator
# tiles; the terrain probe.
set(classes
  vtkMiniBayTerrainLOD
  vtkMiniBayTerrainSource
  vtkMiniBayTerrainTileSource)
# Plain-C++ cores (installed, not wrapped): the DEM parser, the DEM mosaic,
# the elevation model, the parameter table and the probe every ground clamp
# uses (model placement, trains, transit, buildings, roads, the command line).
set(nowrap_headers
  MiniBayDEMMosaic.h
  MiniBayElevationModel.h
  MiniBayTerrainParameters.h
  MiniBayTerrainProbe.h
  MiniBayUSGSDEM.h)
set(sources
  MiniBayDEMMosaic.cxx
  MiniBayElevationModel.cxx
  MiniBayTerrainProbe.cxx
  MiniBayUSGSDEM.cxx)

vtk_module_find_package(PACKAGE GDAL)

vtk_module_add_module(MiniBay::Terrain
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers})

vtk_module_link(MiniBay::Terrain PRIVATE GDAL::GDAL)
vtk_module_compile_options(MiniBay::Terrain PRIVATE ${MINIBAY_WARNING_FLAGS})
