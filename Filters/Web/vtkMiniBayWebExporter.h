// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayWebExporter
 * @brief   writes a scene's tiled world as OGC 3D Tiles 1.1 (a tileset.json
 *          and one binary glTF per tile) with the scene's camera and sun for
 *          the web page (Apps/web)
 *
 * The scene file (SceneFile) must have a `world` section. The exporter
 * walks the world's quadtree (vtkMiniBayWorld's roots, geometric errors and
 * leaves: the error model its renderer selects tiles by) down to MaxZoom
 * over LonLatBox (all zero: the whole world) and writes, in
 * OutputDirectory:
 *
 * - `tileset.json`: asset.version "1.1"; a root without content whose
 *   `transform` is the east-north-up frame at the scene origin on the WGS84
 *   ellipsoid (column-major, to ECEF), refine REPLACE, the world's root
 *   tiles as its children and every tile's four children below it, each
 *   with its geometric error (meters), an oriented `box` in the root's ENU
 *   meters holding its content and its children's, and `content.uri`;
 * - `tiles/Z/X/Y.glb`: the tile's ground (vertex colors, COLOR_0), buildings
 *   and roads, as the world draws them (MiniBayWebGLB.h), positions relative
 *   to the tile's centre;
 * - `transit.glb` where the scene has `transit`: its lines (the section's
 *   ribbons or tubes on the world's ground, route colors as COLOR_0), a
 *   child of the root with geometric error 0 (the trains are left out);
 * - `clouds.bin` where the scene has `clouds`: the baked density, one byte
 *   a voxel (x fastest), its ENU box in scene.json (up to 2^26 voxels);
 * - `scene.json`: the scene's origin, camera, sun, background, time and
 *   styles, with the camera and sun also in the root's ENU frame, and the
 *   size the page draws at (ImageSize).
 *
 * The folder is written under a temporary name beside OutputDirectory and
 * renamed at the end: a failed export leaves nothing, and an earlier export
 * in OutputDirectory is replaced only by a complete one (a folder that is not
 * empty and holds no tileset.json is refused). Write() returns false with
 * one line naming the file or parameter in GetErrorMessage() (also reported
 * through vtkErrorMacro).
 *
 * @sa vtkMiniBayWorld, MiniBayWebFrame.h, docs/web.md
 */
#ifndef vtkMiniBayWebExporter_h
#define vtkMiniBayWebExporter_h

#include "MiniBayWebModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For the error message

class MINIBAYWEB_EXPORT vtkMiniBayWebExporter : public vtkObject
{
public:
  static vtkMiniBayWebExporter* New();
  vtkTypeMacro(vtkMiniBayWebExporter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The scene file (.json) with a `world` section. Default none.
  vtkSetStringMacro(SceneFile);
  vtkGetStringMacro(SceneFile);
  ///@}

  ///@{
  /// The folder written (replaced when it holds an earlier export). Default none.
  vtkSetStringMacro(OutputDirectory);
  vtkGetStringMacro(OutputDirectory);
  ///@}

  ///@{
  /// Deepest zoom exported, 0..MaximumZoom (a larger value fails Write()). Default 13.
  vtkSetMacro(MaxZoom, int);
  vtkGetMacro(MaxZoom, int);
  ///@}

  /// The deepest zoom MaxZoom may name (vtkMiniBayWorld's deepest leaves).
  static constexpr int MaximumZoom = 16;

  ///@{
  /// Most tiles written; more fails Write() (lower MaxZoom or set a box). Default 4096, clamped to [1, 1000000].
  vtkSetClampMacro(MaxTiles, int, 1, 1000000);
  vtkGetMacro(MaxTiles, int);
  ///@}

  ///@{
  /// The part of the world exported (west, south, east, north, degrees); all zero (default): all of it.
  vtkSetVector4Macro(LonLatBox, double);
  vtkGetVector4Macro(LonLatBox, double);
  ///@}

  ///@{
  /// The size the page draws the scene's camera at (scene.json), pixels. Default 1280 x 720.
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// Threads building tiles; 0 (default): the machine's cores. Clamped to [0, 64].
  vtkSetClampMacro(NumberOfThreads, int, 0, 64);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// Export; false with GetErrorMessage() set on failure.
  bool Write();

  /// The last failure's one-line message (empty after a success).
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }

  ///@{
  /// What the last Write() wrote: tiles, bytes of the folder, warnings (one line each).
  int GetNumberOfTiles() const { return this->NumberOfTiles; }
  double GetNumberOfBytes() const { return this->NumberOfBytes; }
  int GetNumberOfWarnings() const;
  const char* GetWarning(int i) const;
  ///@}

protected:
  vtkMiniBayWebExporter();
  ~vtkMiniBayWebExporter() override;

private:
  vtkMiniBayWebExporter(const vtkMiniBayWebExporter&) = delete;
  void operator=(const vtkMiniBayWebExporter&) = delete;

  char* SceneFile = nullptr;
  char* OutputDirectory = nullptr;
  int MaxZoom = 13;
  int MaxTiles = 4096;
  double LonLatBox[4] = { 0, 0, 0, 0 };
  int ImageSize[2] = { 1280, 720 };
  int NumberOfThreads = 0;
  std::string ErrorMessage;
  int NumberOfTiles = 0;
  double NumberOfBytes = 0;

  struct Internals;
  Internals* Impl;
  void Export();
};

#endif
