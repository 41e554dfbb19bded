# The air: cloud shadows on surfaces (vtkMiniBayCloudShadowMap) and haze (vtkMiniBayAtmosphere).
minibay_add_cxx_tests(MiniBayAtmosphereTests
  TESTS
    TestMiniBayHaze
  RENDER_TESTS
    TestMiniBayCloudShadows
  LIBS MiniBay::Rendering MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2
    VTK::RenderingVolume VTK::FiltersSources VTK::CommonDataModel
  LABELS atmosphere)

# The scene file's clouds.shadows on the city.
minibay_add_cxx_tests(MiniBayAtmosphereSceneTests
  RENDER_TESTS
    TestMiniBayCloudShadowsScene
  LIBS MiniBayApp
  LABELS atmosphere)
