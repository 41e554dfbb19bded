// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBaySceneReader
 * @brief   a MiniBay scene file as pipeline data: its objects and how to draw them
 *
 * Reads a scene file (the files of `Data/scenes`, docs/scene-format.md) with the
 * same parser, validation and sections as `minibay render`, builds the scene
 * once, and hands out its objects: the terrain, the models and trains (by
 * catalog id, e.g. `BART-12`), the city's layers, the transit network, the
 * clouds. With ObjectName empty the output is a vtkMultiBlockDataSet, one
 * block per object named by its id; with ObjectName set it is that object
 * alone (vtkPolyData, or vtkImageData for a cloud field), which is what
 * ParaView's Stylized Surface and Cloud Volume representations take.
 *
 * GetSceneDescription() is a JSON document (available after
 * UpdateInformation) with everything a view needs to draw the scene as
 * `minibay render` does: for each object its id, kind ("surface" or
 * "cloud"), style and display settings (color, material, coloring array;
 * the cloud mapper's settings); the sun (direction, color, intensity), the
 * ambient light, the camera, the background, the haze and cloud shadows,
 * the time range, and the decorations the file draws that are not data
 * (attribution text, labels; a text decoration carries every setting of the
 * command line's text actor: font, size, colors, its background box and
 * opacity, justification and normalized viewport position). The Python function `minibay.scene.OpenScene`
 * (pvpython and ParaView's Python shell) turns it into a pipeline, one
 * source per object with the right representation.
 *
 * The scene's time range ("time": {"start", "end"}, seconds) is advertised
 * as TIME_RANGE; each update moves trains, the sun and the clouds to the
 * requested time, as `minibay render --time`.
 *
 * Readers of the same file (DEM folder and view size) share one built
 * scene, so a pipeline of one reader per object loads the file once (the
 * scene is released with the last reader that uses it); each
 * object's data is computed once per scene time (kept until the time
 * changes), however many requests and readers ask for it. Bad input is the
 * CLI's one-line error (file, section and field) through vtkErrorMacro and a
 * failed request; a scene whose DEMs are missing opens without the terrain
 * and warns naming the missing quads.
 *
 * A scene with a `world` (streamed tiles, MiniBayWorldSection.h) is a
 * snapshot here: the tiles of the scene's own camera at ViewSize, all
 * loaded, merged into one object per layer (`world` the ground,
 * `world-1` the buildings, `world-2` the roads). It is the picture of
 * `minibay render` from the scene's camera; it does not refine when a
 * view's camera moves away from it.
 *
 * @sa minibay::Scene
 */
#ifndef vtkMiniBaySceneReader_h
#define vtkMiniBaySceneReader_h

#include "MiniBaySceneModule.h" // For export macro
#include "vtkDataObjectAlgorithm.h"

#include <memory> // for std::shared_ptr
#include <string> // for std::string

class MINIBAYSCENE_EXPORT vtkMiniBaySceneReader : public vtkDataObjectAlgorithm
{
public:
  static vtkMiniBaySceneReader* New();
  vtkTypeMacro(vtkMiniBaySceneReader, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The scene file (JSON). Required.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Where the scene's DEM file names resolve. Default empty: $MINIBAY_DEM_DIR,
   * else the build's default (as `minibay render` without --dem-dir).
   */
  vtkSetStdStringFromCharMacro(DEMDirectory);
  vtkGetCharFromStdStringMacro(DEMDirectory);
  ///@}

  ///@{
  /**
   * The one object to produce, by its id in the scene description. Default
   * empty: every object, as a multiblock dataset.
   */
  vtkSetStdStringFromCharMacro(ObjectName);
  vtkGetCharFromStdStringMacro(ObjectName);
  ///@}

  ///@{
  /**
   * The size, in pixels, the scene will be drawn at, as `minibay render
   * --size`: text sizes and the buildings' screen-size cull (buildings
   * smaller than the scene's buildings.minPixels at the scene's camera are
   * left out, as the command line draws them) follow it. Default 1280 x 720.
   */
  vtkSetVector2Macro(ViewSize, int);
  vtkGetVector2Macro(ViewSize, int);
  ///@}

  /// The scene description (JSON, see the class documentation); empty before UpdateInformation or after an error.
  const char* GetSceneDescription() const { return this->SceneDescription.c_str(); }

  /**
   * How many times the scene this reader shares computed an object's data
   * (0 before UpdateInformation): once per object and scene time, whatever
   * the number of requests (description, information, updates) and readers.
   */
  int GetNumberOfObjectBuilds() const;

  /**
   * How many built scenes the readers of this process share (one per file,
   * DEM folder and view size in use). A scene is held only while a reader
   * uses it: it is released, and leaves this count, with its last reader.
   */
  static int GetNumberOfSharedScenes();

  /// Whether a file name looks like a MiniBay scene (a JSON object with a known top-level key).
  static bool CanReadFile(const char* fileName);

  /// One built scene, shared by the readers of the same file (implementation detail).
  struct Shared;

protected:
  vtkMiniBaySceneReader();
  ~vtkMiniBaySceneReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMiniBaySceneReader(const vtkMiniBaySceneReader&) = delete;
  void operator=(const vtkMiniBaySceneReader&) = delete;

  /// Load and build the scene (shared with other readers of the same file); false after an error.
  bool Prepare();
  /// Let go of the shared scene (released with its last reader).
  void ReleaseScene();

  std::string FileName;
  std::string DEMDirectory;
  std::string ObjectName;
  int ViewSize[2] = { 1280, 720 };
  std::string SceneDescription;
  std::shared_ptr<Shared> Scene;
  std::string SceneKey;
};

#endif
