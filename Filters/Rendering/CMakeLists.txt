# MiniBay::Rendering. Each area keeps its own block.

# Shared.
set(common_classes
  vtkMiniBaySun vtkMiniBayCarLOD)
# The sun at a date, time and place (NOAA's algorithm, plain C++).
set(common_private_headers
  MiniBaySolarPosition.h)
set(common_sources
  MiniBaySolarPosition.cxx)

# The air: cloud shadows on surfaces, haze.
set(atmosphere_classes
  vtkMiniBayAtmosphere
  vtkMiniBayCloudShadowMap)
# The haze's parameter table (installed, not wrapped).
set(atmosphere_nowrap_headers
  MiniBayAtmosphereParameters.h)



# Stylized surface shading.
set(stylized_classes
  vtkMiniBayStylizedMapper
  vtkMiniBayStylizedShading)
set(stylized_private_headers)
set(stylized_sources)
# The mappers' hooks into VTK, a template over the mapper base, and the
# parameter table (not wrapped).
set(stylized_nowrap_headers
  MiniBayStylizedParameters.h
  vtkMiniBayStylizedHooks.h)



# Labels: billboard and placed text, one class for the command line and ParaView.
set(labels_classes
  vtkMiniBayLabels)
# Its text settings' parameter table (not wrapped).
set(labels_nowrap_headers
  MiniBayLabelsParameters.h)



# Cloud volume rendering.
set(cloud_classes
  vtkMiniBayCloudMapper)
# Plain-C++ cores (installed, not wrapped): the march and the parameter table.
set(cloud_nowrap_headers
  MiniBayCloudMapperParameters.h
  MiniBayCloudMarch.h)
set(cloud_private_headers
  MiniBayBlueNoise.h)
set(cloud_sources
  MiniBayBlueNoise.cxx
  MiniBayCloudMarch.cxx)



vtk_module_add_module(MiniBay::Rendering
  CLASSES ${common_classes} ${atmosphere_classes} ${stylized_classes} ${labels_classes} ${cloud_classes}
  SOURCES ${common_sources} ${stylized_sources} ${cloud_sources}
  NOWRAP_HEADERS ${atmosphere_nowrap_headers} ${stylized_nowrap_headers} ${labels_nowrap_headers} ${cloud_nowrap_headers}
  PRIVATE_HEADERS ${common_private_headers} ${stylized_private_headers} ${cloud_private_headers})
vtk_module_compile_options(MiniBay::Rendering PRIVATE ${MINIBAY_WARNING_FLAGS})
# Embedded GLSL (see Shaders/CMakeLists.txt): generated headers live here.
vtk_module_include(MiniBay::Rendering PRIVATE "${MINIBAY_SHADER_INCLUDE_DIR}")
if (TARGET MiniBayShaders)
  vtk_module_link(MiniBay::Rendering PRIVATE MiniBayShaders)
endif ()
