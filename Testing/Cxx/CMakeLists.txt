# One driver per area; each area's tests are listed in its own .cmake file.
minibay_add_cxx_tests(MiniBayFiltersTests
  TESTS
    TestMiniBayAtomicFile
    TestMiniBayInputFile
    TestMiniBayTime
    TestMiniBayFrame
    TestMiniBayGeolocate
    TestMiniBayTerrainAccuracy
    TestMiniBayTerrainSeam
    TestMiniBayTerrainBadInput
    TestMiniBayDEMMosaic
  LIBS MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::FiltersCore VTK::FiltersGeneral VTK::CommonDataModel
  LABELS filters)
target_link_libraries(MiniBayFiltersTests PRIVATE ${GeographicLib_LIBRARIES})
target_include_directories(MiniBayFiltersTests PRIVATE ${GeographicLib_INCLUDE_DIRS})


include(SceneCommandTests.cmake)
include(HostileInput.cmake)

# Areas that add their own drivers and tests.
foreach (_area IN ITEMS Models Stylized Clouds CloudMapper Atmosphere Plugin PluginWorld Transit TrainsLOD Map Elevation World CityTiles WorldObject WorldScene Weather FuzzRegressions Parameters Web)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_area}.cmake")
    include("${CMAKE_CURRENT_SOURCE_DIR}/${_area}.cmake")
  endif ()
endforeach ()

minibay_add_cxx_tests(MiniBaySceneTests
  TESTS
    TestMiniBayTerrainColors
  RENDER_TESTS
    TestMiniBayTerrainRender
  LIBS MiniBayApp MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage
  LABELS scene)

# The interactive window (`minibay view`).
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/View.cmake")
  include("${CMAKE_CURRENT_SOURCE_DIR}/View.cmake")
endif ()
