# MiniBay::Representations: ParaView representations (built with the plugin only).
set(classes
  vtkMiniBayCloudVolumeRepresentation
  vtkMiniBayLabelsRepresentation
  vtkMiniBaySceneBlock
  vtkMiniBaySceneRepresentation
  vtkMiniBayStylizedCompositeMapper
  vtkMiniBayStylizedRepresentation
  vtkSMMiniBaySceneRepresentationProxy)

vtk_module_find_package(PACKAGE nlohmann_json)

vtk_module_add_module(MiniBay::Representations
  CLASSES ${classes})
vtk_module_link(MiniBay::Representations PRIVATE nlohmann_json::nlohmann_json)
vtk_module_compile_options(MiniBay::Representations PRIVATE ${MINIBAY_WARNING_FLAGS})
