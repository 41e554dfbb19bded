# Transit: GTFS feeds. Synthetic feeds the tests write themselves, and BART's
# real feed from ../shared/data/gtfs (skipped when absent).
if (NOT TARGET MiniBay::Transit)
  return ()
endif ()
set(MINIBAY_GTFS_DIR "${PROJECT_SOURCE_DIR}/../shared/data/gtfs" CACHE PATH
  "Folder holding bart-2018.zip (BART's GTFS feed); MINIBAY_GTFS_DIR in the environment overrides it")

minibay_add_cxx_tests(MiniBayTransitTests
  TESTS
    TestMiniBayGTFSFeed
    TestMiniBayGTFSBadInput
    TestMiniBayGTFSReaderBART
  LIBS MiniBay::Transit MiniBay::Filters VTK::CommonDataModel VTK::CommonCore
  LABELS transit)
# The tests use the plain-C++ cores (private headers) and write zips with libzip.
target_include_directories(MiniBayTransitTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Filters/Transit" "${MINIBAY_LIBZIP_INCLUDE_DIR}")
target_link_libraries(MiniBayTransitTests PRIVATE "${MINIBAY_LIBZIP_LIBRARY}")
foreach (_t IN ITEMS TestMiniBayGTFSFeed TestMiniBayGTFSBadInput TestMiniBayGTFSReaderBART)
  set_property(TEST "MiniBay::${_t}" APPEND PROPERTY ENVIRONMENT "MINIBAY_GTFS_DIR=${MINIBAY_GTFS_DIR}")
endforeach ()

# The transit scene section on BART's feed over the DEMs: regression images;
# the sun at the scene's date and time.
minibay_add_cxx_tests(MiniBayTransitSceneTests
  TESTS
    TestMiniBaySolarPosition
  RENDER_TESTS
    TestMiniBayTransitNetwork
    TestMiniBayTransitStation
  LIBS MiniBayScene MiniBay::Transit MiniBay::Filters MiniBay::Rendering VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::CommonDataModel VTK::IOImage
  LABELS transit)
target_include_directories(MiniBayTransitSceneTests PRIVATE "${MINIBAY_LIBZIP_INCLUDE_DIR}")
target_link_libraries(MiniBayTransitSceneTests PRIVATE "${MINIBAY_LIBZIP_LIBRARY}")
foreach (_t IN ITEMS TestMiniBayTransitNetwork TestMiniBayTransitStation)
  set_property(TEST "MiniBay::${_t}" APPEND PROPERTY ENVIRONMENT "MINIBAY_GTFS_DIR=${MINIBAY_GTFS_DIR}")
endforeach ()
