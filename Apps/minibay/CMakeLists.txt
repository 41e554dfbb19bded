find_package(CLI11 REQUIRED)
find_package(X11 REQUIRED)

# The command line's own pieces: `minibay view` (the viewer; its interactor
# style is MiniBay::Interaction's), `minibay bake` and `minibay export`. Everything a scene
# means lives in MiniBay::Scene and the modules below it.
add_library(MiniBayApp
  MiniBayBake.cxx
  MiniBayDisplay.cxx
  MiniBayExport.cxx
  MiniBayFrameRate.cxx
  MiniBayViewer.cxx)
target_include_directories(MiniBayApp PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MiniBayApp
  PUBLIC
    MiniBay::Scene
    MiniBay::Rendering
    MiniBay::Interaction
    VTK::InteractionStyle
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2
    VTK::RenderingFreeType
  PRIVATE
    MiniBay::Clouds
    MiniBay::Terrain
    MiniBay::Web
    VTK::IOImage
    X11::X11)
target_compile_options(MiniBayApp PRIVATE ${MINIBAY_WARNING_FLAGS})
vtk_module_autoinit(TARGETS MiniBayApp MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle VTK::RenderingFreeType MiniBay::Rendering)
set_target_properties(MiniBayApp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

add_executable(minibay minibay.cxx)
target_link_libraries(minibay PRIVATE MiniBayApp CLI11::CLI11)
target_compile_options(minibay PRIVATE ${MINIBAY_WARNING_FLAGS})
vtk_module_autoinit(TARGETS minibay MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle VTK::RenderingFreeType MiniBay::Rendering)

install(TARGETS MiniBayApp minibay
  EXPORT MiniBayApps
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
