# MiniBay::Representations: ParaView representations (built with the plugin only).
set(classes
  vtkMiniBayCloudVolumeRepresentation
  vtkMiniBayLabelsRepresentation
  vtkMiniBayStylizedCompositeMapper
  vtkMiniBayStylizedRepresentation
  vtkMiniBayTimedTrainSource)

vtk_module_add_module(MiniBay::Representations
  CLASSES ${classes})
vtk_module_compile_options(MiniBay::Representations PRIVATE ${MINIBAY_WARNING_FLAGS})
