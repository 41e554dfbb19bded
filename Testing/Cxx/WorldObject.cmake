# vtkMiniBayWorld, the object that keeps a renderer's tile actors: tile
# selection in a real renderer, seams between levels, the memory budget
# after a flight, stand-ins while tiles load, bad input, the city over it
# (skipped without MINIBAY_OSM_DIR). Small synthetic
# worlds (GeoTIFFs written with GDAL into the temporary folder).
find_package(GDAL REQUIRED)
minibay_add_cxx_tests(MiniBayWorldObjectTests
  TESTS
    TestMiniBayWorldSelection
    TestMiniBayWorldBudget
    TestMiniBayWorldStandIn
    TestMiniBayWorldBadInput
    TestMiniBayWorldCity
  RENDER_TESTS
    TestMiniBayWorldSeams
  LIBS MiniBay::World MiniBay::Core MiniBay::Terrain VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::CommonSystem GDAL::GDAL
  LABELS world)
