# MiniBay::Transit: GTFS feeds. Plain-C++ cores (feed parsing, schedule and
# motion) wrapped by one reader, and the network's lines ready to draw.
set(classes
  vtkMiniBayGTFSReader
  vtkMiniBayTransitLines)
# The parameter tables (installed, not wrapped).
set(nowrap_headers
  MiniBayTransitLinesParameters.h
  MiniBayTransitParameters.h)
set(private_headers
  MiniBayGTFSFeed.h
  MiniBayGTFSSchedule.h
  MiniBayGTFSServiceDay.h
  MiniBayTransitSharedTrack.h)
set(sources
  MiniBayGTFSFeed.cxx
  MiniBayGTFSSchedule.cxx
  MiniBayGTFSServiceDay.cxx
  MiniBayTransitSharedTrack.cxx)

vtk_module_add_module(MiniBay::Transit
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})

vtk_module_compile_options(MiniBay::Transit PRIVATE ${MINIBAY_WARNING_FLAGS})

# Zip archives (libzip), RFC 4180 CSV (libcsv), time zones (date-tz, system tzdata).
# (Debian's libzip CMake package needs the zip tools installed: find the library directly.)
find_path(MINIBAY_LIBZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(MINIBAY_LIBZIP_LIBRARY zip REQUIRED)
vtk_module_include(MiniBay::Transit PRIVATE "${MINIBAY_LIBZIP_INCLUDE_DIR}")
vtk_module_link(MiniBay::Transit PRIVATE "${MINIBAY_LIBZIP_LIBRARY}")
find_path(MINIBAY_LIBCSV_INCLUDE_DIR csv.h REQUIRED)
find_library(MINIBAY_LIBCSV_LIBRARY csv REQUIRED)
vtk_module_include(MiniBay::Transit PRIVATE "${MINIBAY_LIBCSV_INCLUDE_DIR}")
vtk_module_link(MiniBay::Transit PRIVATE "${MINIBAY_LIBCSV_LIBRARY}")
vtk_module_find_package(PACKAGE date)
vtk_module_link(MiniBay::Transit PRIVATE date::date-tz)
