# MiniBay::World: the tiled, streamed world (tile keys, selection by
# screen-space error, the tile cache and its workers, the world object that
# keeps a renderer's tile actors).
set(classes
  vtkMiniBayWorld vtkMiniBayWorldSource)
# Plain-C++ cores (installed, not wrapped).
set(nowrap_headers
  MiniBayTileCache.h
  MiniBayTileKey.h
  MiniBayTileSelection.h)
set(sources
  MiniBayTileCache.cxx
  MiniBayTileSelection.cxx
  MiniBayWorldLayout.cxx MiniBayWorldTileBuilder.cxx)

find_package(Threads REQUIRED)

vtk_module_add_module(MiniBay::World
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${nowrap_headers})

vtk_module_link(MiniBay::World PRIVATE Threads::Threads)
vtk_module_compile_options(MiniBay::World PRIVATE ${MINIBAY_WARNING_FLAGS})
