# Cloud volume rendering: vtkMiniBayCloudMapper and its blue-noise mask.
minibay_add_cxx_tests(MiniBayCloudMapperTests
  TESTS
    TestMiniBayBlueNoise
    TestMiniBayCloudMapperBadInput
    TestMiniBayCloudMapperReference
    TestMiniBayCloudMapperSameFrame
    TestMiniBayCloudMapperSeveral
    TestMiniBayCloudMapperUpdate
  RENDER_TESTS
    TestMiniBayCloudMapperDithering
    TestMiniBayCloudMapperFrameBudget
    TestMiniBayCloudMapperInside
    TestMiniBayCloudMapperLightingModes
    TestMiniBayCloudMapperModel
    TestMiniBayCloudMapperSideLit
    TestMiniBayCloudMapperTerrain
  LIBS MiniBay::Rendering MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2
    VTK::RenderingVolume VTK::FiltersSources VTK::CommonDataModel VTK::opengl
  LABELS cloudmapper)

# The march's plain C++ core and the cloud parameter tables (against the
# shaders and the ParaView XML, read from the source tree).
minibay_add_cxx_tests(MiniBayCloudParameterTests
  TESTS
    TestMiniBayCloudMarch
    TestMiniBayCloudParameters
  LIBS MiniBay::Rendering MiniBay::Core MiniBay::Clouds VTK::IOXMLParser VTK::CommonMath
  LABELS cloudmapper)
target_compile_definitions(MiniBayCloudParameterTests PRIVATE
  "MINIBAY_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

# The wrapped mapper from pvpython.
find_program(MINIBAY_PVPYTHON pvpython)
if (MINIBAY_PVPYTHON AND MINIBAY_ENABLE_PYTHON)
  add_test(NAME MiniBay::PythonCloudMapper
    COMMAND "${MINIBAY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/../Python/TestCloudMapper.py")
  set_tests_properties(MiniBay::PythonCloudMapper PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" LABELS "cloudmapper;python")
  # Pieces of one grid drawn apart and blended, as in a parallel render.
  add_test(NAME MiniBay::PythonCloudMapperPieces
    COMMAND "${MINIBAY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/../Python/TestCloudMapperPieces.py")
  set_tests_properties(MiniBay::PythonCloudMapperPieces PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" LABELS "cloudmapper;python;render")
endif ()
