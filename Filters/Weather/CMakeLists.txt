# MiniBay::Weather: forecast grids (GRIB2, netCDF) read with GDAL onto the scene frame, and
# the marine layer baked from their cloud cover.
set(weather_classes
  vtkMiniBayWeatherReader
  vtkMiniBayWeatherCloudSource)
# The plain-C++ cover-to-density rule (installed, not wrapped).
set(weather_nowrap_headers
  MiniBayWeatherLayer.h)
set(weather_sources
  MiniBayWeatherLayer.cxx)

vtk_module_find_package(PACKAGE GDAL)

vtk_module_add_module(MiniBay::Weather
  CLASSES ${weather_classes}
  SOURCES ${weather_sources}
  NOWRAP_HEADERS ${weather_nowrap_headers})

vtk_module_link(MiniBay::Weather PRIVATE GDAL::GDAL)
vtk_module_compile_options(MiniBay::Weather PRIVATE ${MINIBAY_WARNING_FLAGS})
