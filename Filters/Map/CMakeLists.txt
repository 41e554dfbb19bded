# MiniBay::Map: the city from OpenStreetMap (layers read with GDAL/OGR,
# buildings, draped roads, the ground map, labels).
set(map_classes
  vtkMiniBayMapLayerReader
  vtkMiniBayBuildings
  vtkMiniBayBuildingsLOD
  vtkMiniBayDrape
  vtkMiniBayGroundMap
  vtkMiniBayMapLabels
  vtkMiniBayRoadsLOD
  vtkMiniBayCityTileSource)
# The parameter table (installed, not wrapped).
set(map_nowrap_headers
  MiniBayMapParameters.h)
set(map_private_headers
  MiniBayPolygonMask.h
  MiniBayTiles.h)
set(map_sources
  MiniBayPolygonMask.cxx)

vtk_module_find_package(PACKAGE GDAL)

vtk_module_add_module(MiniBay::Map
  CLASSES ${map_classes}
  SOURCES ${map_sources}
  NOWRAP_HEADERS ${map_nowrap_headers}
  PRIVATE_HEADERS ${map_private_headers})

vtk_module_link(MiniBay::Map PRIVATE GDAL::GDAL)
vtk_module_compile_options(MiniBay::Map PRIVATE ${MINIBAY_WARNING_FLAGS})
