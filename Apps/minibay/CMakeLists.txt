find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(X11 REQUIRED)

# The scene library: scene-file parsing and the VTK scene, shared by the
# `minibay` command and the tests.
add_library(MiniBayScene
  MiniBayJson.cxx
  MiniBayScene.cxx
  MiniBayTerrainSection.cxx
  MiniBayModelsSection.cxx
  MiniBayTrainsSection.cxx
  MiniBayImageOutput.cxx
  MiniBaySceneSections.cxx
  MiniBayStyle.cxx
  MiniBayStyleSection.cxx
  MiniBayUpdate.cxx
  MiniBayCloudsSection.cxx
  MiniBayHazeSection.cxx
  MiniBayCloudRendering.cxx
  MiniBayBake.cxx
  MiniBayDisplay.cxx
  MiniBayMapSection.cxx
  MiniBayBuildingsSection.cxx
  MiniBayViewer.cxx
  vtkMiniBayFlightStyle.cxx)
# Transit: the `transit` section (GTFS feeds).
target_sources(MiniBayScene PRIVATE MiniBayTransitSection.cxx MiniBayClock.cxx)
find_package(date REQUIRED)
target_link_libraries(MiniBayScene PUBLIC MiniBay::Transit
  PRIVATE VTK::FiltersModeling VTK::RenderingFreeType date::date-tz)
target_include_directories(MiniBayScene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MiniBayScene
  PUBLIC
    MiniBay::Filters
    MiniBay::Rendering
    nlohmann_json::nlohmann_json
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::InteractionStyle
    VTK::RenderingFreeType
  PRIVATE
    VTK::IOImage
    VTK::FiltersCore
    VTK::FiltersSources
    VTK::CommonColor
    VTK::RenderingVolumeOpenGL2
    X11::X11)
# The city from OpenStreetMap (map and buildings sections).
target_link_libraries(MiniBayScene PUBLIC MiniBay::Map PRIVATE VTK::RenderingLabel)
target_compile_definitions(MiniBayScene PRIVATE "MINIBAY_DEFAULT_OSM_DIR=\"${MINIBAY_OSM_DIR}\"")
target_compile_definitions(MiniBayScene PRIVATE
  "MINIBAY_DEFAULT_DEM_DIR=\"${MINIBAY_DEM_DIR}\""
  "MINIBAY_VERSION=\"${PROJECT_VERSION}\"")
target_compile_definitions(MiniBayScene PUBLIC "MINIBAY_VERSION_STRING=\"${PROJECT_VERSION}\"")
target_compile_options(MiniBayScene PRIVATE ${MINIBAY_WARNING_FLAGS})
vtk_module_autoinit(TARGETS MiniBayScene MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType MiniBay::Rendering)
set_target_properties(MiniBayScene PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

add_executable(minibay minibay.cxx)
target_link_libraries(minibay PRIVATE MiniBayScene CLI11::CLI11)
target_compile_options(minibay PRIVATE ${MINIBAY_WARNING_FLAGS})

install(TARGETS MiniBayScene minibay
  EXPORT MiniBayApps
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
