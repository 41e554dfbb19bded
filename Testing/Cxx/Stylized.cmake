# Stylized surface shading (vtkMiniBayStylizedMapper, vtkMiniBayStylizedShading).
minibay_add_cxx_tests(MiniBayStylizedTests
  TESTS
    TestStylizedSwitching
    TestStylizedBadShader
  RENDER_TESTS
    TestStylizedBlinnPhong
    TestStylizedCel
    TestStylizedEdge
    TestStylizedOutline
    TestStylizedPixel
    TestStylizedMixed
  LIBS MiniBay::Rendering VTK::FiltersSources VTK::FiltersCore VTK::CommonDataModel VTK::RenderingOpenGL2
  LABELS stylized)

# Scene files: the style parser and the stylized San Francisco scene.
minibay_add_cxx_tests(MiniBayStylizedSceneTests
  TESTS
    TestStylizedSceneStyle
  RENDER_TESTS
    TestStylizedSFScene
  LIBS MiniBayApp MiniBay::Rendering
  LABELS stylized)

# `minibay render` rejects bad styles with one line naming the field, and writes nothing.
foreach (_case IN ITEMS unknown_style pixel_size thresholds_order)
  set(_regex_unknown_style "stylized_unknown_style.json: terrain.style.name: unknown style 'watercolor'")
  set(_regex_pixel_size "stylized_pixel_size.json: style.size: ")
  set(_regex_thresholds_order "stylized_thresholds_order.json: terrain.style.thresholds: thresholds out of order")
  minibay_add_cli_failure_test(StylizedBad_${_case}
    REGEX "${_regex_${_case}}"
    NO_FILE "${MINIBAY_TEST_TEMP_DIR}/stylized_${_case}.png"
    COMMAND $<TARGET_FILE:minibay> render "${MINIBAY_TEST_INPUT_DIR}/stylized_${_case}.json"
      -o "${MINIBAY_TEST_TEMP_DIR}/stylized_${_case}.png" -q)
  set_property(TEST "MiniBay::StylizedBad_${_case}" APPEND PROPERTY LABELS stylized)
endforeach ()

# From pvpython (the wrapped module).
find_program(MINIBAY_STYLIZED_PVPYTHON pvpython)
if (MINIBAY_ENABLE_PYTHON AND MINIBAY_STYLIZED_PVPYTHON)
  add_test(NAME "MiniBay::TestStylizedPython"
    COMMAND "${MINIBAY_STYLIZED_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/../Python/TestStylizedPython.py")
  set_tests_properties("MiniBay::TestStylizedPython" PROPERTIES
    ENVIRONMENT "${MINIBAY_TEST_ENVIRONMENT}" LABELS "stylized;python")
endif ()

# The shading reused by the Representations module's composite mapper
# (built with MINIBAY_ENABLE_PLUGIN).
if (TARGET MiniBay::Representations)
  minibay_add_cxx_tests(MiniBayStylizedCompositeTests
    RENDER_TESTS
      TestStylizedComposite
    LIBS MiniBay::Representations MiniBay::Rendering VTK::FiltersSources VTK::FiltersCore
      VTK::CommonDataModel VTK::RenderingOpenGL2
    LABELS stylized)
endif ()
