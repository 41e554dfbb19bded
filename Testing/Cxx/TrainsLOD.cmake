# Transit at scale: the cars' levels of detail by their size on screen and the
# screen-size floor (vtkMiniBayCarLOD), station labels decluttered on screen
# (vtkMiniBayLabels' ScreenDeclutter). Synthetic cars and labels, the
# project's tiny feed; no external data.
if (NOT TARGET MiniBay::Transit)
  return ()
endif ()
minibay_add_cxx_tests(MiniBayTrainsLODTests
  TESTS
    TestMiniBayCarLOD
    TestMiniBayLabelsScreen
  LIBS MiniBayApp MiniBay::Transit MiniBay::Core MiniBay::Models MiniBay::Rendering VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::CommonDataModel
  LABELS transit)
