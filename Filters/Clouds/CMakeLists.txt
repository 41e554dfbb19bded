# MiniBay::Clouds: the cloud model, cloud sources and OpenVDB I/O.
set(classes
  vtkMiniBayCloudSource
  vtkMiniBayCloudFieldSource
  vtkMiniBayVDBReader
  vtkMiniBayVDBWriter)
# Plain-C++ cores (installed, not wrapped): noise, the density model, grids.
set(nowrap_headers
  MiniBayCloudGrid.h
  MiniBayCloudModel.h
  MiniBayCloudNoise.h
  MiniBayCloudNoiseSettings.h
  MiniBayCloudParameters.h)
set(private_headers
  MiniBayVDBCheck.h)
set(sources
  MiniBayCloudGrid.cxx
  MiniBayCloudModel.cxx
  MiniBayVDBCheck.cxx)

vtk_module_add_module(MiniBay::Clouds
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})

vtk_module_compile_options(MiniBay::Clouds PRIVATE ${MINIBAY_WARNING_FLAGS})
# OpenVDB (with TBB) is public, for the C++-only GetGrid() accessors.
vtk_module_find_package(PACKAGE OpenVDB)
vtk_module_link(MiniBay::Clouds PUBLIC OpenVDB::openvdb)
vtk_module_definitions(MiniBay::Clouds PRIVATE "MINIBAY_CLOUDS_VERSION=\"${PROJECT_VERSION}\"")
