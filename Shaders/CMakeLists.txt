# GLSL sources, embedded at build time with vtk_encode_string into a static
# library (MiniBayShaders) that MiniBay::Rendering links privately. Each
# shader Foo.glsl becomes the C string `Foo` declared in the generated Foo.h.
set(MINIBAY_SHADER_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL "")

# Stylized surface shading.
set(stylized_shaders
  MiniBayStylizedDec
  MiniBayStylizedImpl
  MiniBayStylizedScreenFS)



# Cloud volume rendering.
set(cloud_shaders
  MiniBayCloudVS
  MiniBayCloudFS
  MiniBayCloudUpsampleFS)



set(_shader_sources)
foreach (_shader IN LISTS stylized_shaders cloud_shaders)
  vtk_encode_string(
    INPUT "${_shader}.glsl"
    HEADER_OUTPUT _header
    SOURCE_OUTPUT _source)
  list(APPEND _shader_sources "${_source}")
endforeach ()
if (_shader_sources)
  add_library(MiniBayShaders STATIC ${_shader_sources})
  set_target_properties(MiniBayShaders PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(MiniBayShaders PUBLIC "${CMAKE_CURRENT_BINARY_DIR}")
  # The generated headers include vtkABINamespace.h.
  target_link_libraries(MiniBayShaders PUBLIC VTK::CommonCore)
endif ()
