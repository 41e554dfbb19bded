# MiniBay::Core: the scene frame and geodesy, which every other module uses.
set(classes
  vtkMiniBayFrame
  vtkMiniBayGeolocate)
# Plain-C++ cores shared with the other modules (installed, not wrapped):
# geodesy, Web Mercator (its latitude limit included), atomic file output,
# checked input files, printable message text, clock times and dates.
set(nowrap_headers
  MiniBayAtomicFile.h
  MiniBayGeodesy.h
  MiniBayInputFile.h
  MiniBayMessage.h
  MiniBayMercator.h
  MiniBayParameter.h
  MiniBayTime.h)
set(sources
  MiniBayAtomicFile.cxx
  MiniBayGeodesy.cxx
  MiniBayInputFile.cxx
  MiniBayMessage.cxx
  MiniBayTime.cxx)

vtk_module_find_package(PACKAGE GeographicLib)
vtk_module_find_package(PACKAGE date)

vtk_module_add_module(MiniBay::Core
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers})

vtk_module_include(MiniBay::Core PRIVATE ${GeographicLib_INCLUDE_DIRS})
vtk_module_link(MiniBay::Core PRIVATE ${GeographicLib_LIBRARIES} date::date)
vtk_module_compile_options(MiniBay::Core PRIVATE ${MINIBAY_WARNING_FLAGS})
