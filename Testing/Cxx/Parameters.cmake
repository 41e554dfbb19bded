# The components' parameter tables (MiniBay*Parameters.h) against the
# ParaView XML, read from the source tree (MiniBayParameterXMLCheck.h), and
# the classes' defaults and clamps. The clouds' tables are checked by
# TestMiniBayCloudParameters (CloudMapper.cmake); TestMiniBayParameterCoverage
# checks that no proxy with range domains is left out.
minibay_add_cxx_tests(MiniBayParameterTableTests
  TESTS
    TestMiniBayMapParameters
    TestMiniBayModelsParameters
    TestMiniBayParameterCoverage
    TestMiniBayStylizedParameters
    TestMiniBayTerrainParameters
    TestMiniBayTransitParameters
  LIBS MiniBay::Core MiniBay::Map MiniBay::Models MiniBay::Terrain MiniBay::Transit MiniBay::Rendering VTK::IOXMLParser VTK::CommonCore
  LABELS parameters)
target_compile_definitions(MiniBayParameterTableTests PRIVATE
  "MINIBAY_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
