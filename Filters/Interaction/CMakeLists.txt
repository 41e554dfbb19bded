# MiniBay::Interaction: interactor styles (wrapped for Python, so that
# pvpython and other VTK applications can use them too).
set(classes
  vtkMiniBayFlightStyle)

vtk_module_add_module(MiniBay::Interaction
  CLASSES ${classes})
vtk_module_compile_options(MiniBay::Interaction PRIVATE ${MINIBAY_WARNING_FLAGS})
