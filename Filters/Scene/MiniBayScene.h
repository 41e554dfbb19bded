// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayScene.h
 * @brief A scene file turned into a VTK render window.
 *
 * A scene is a JSON object whose top-level keys are sections. The built-in
 * keys are `origin`, `sun`, `camera`, `background`, `time` and, for
 * documentation only, `description` and `$schema`; every other key is
 * handled by a SceneSection (`style`, `world`, `terrain`, `models`, `trains`,
 * `clouds`, `haze`, `transit`, `map`, `buildings`), listed in
 * MiniBaySceneSections.cxx. An unknown key is an error.
 * docs/scene-format.md documents every field.
 */
#ifndef MiniBayScene_h
#define MiniBayScene_h

#include "MiniBayJson.h"

#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkMiniBayAtmosphere.h>
#include <vtkMiniBaySun.h>
#include <vtkMiniBayFrame.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace minibay
{
struct StyleSettings; // MiniBayStyle.h

/// What sections see while they build and animate.
struct SceneContext
{
  std::string SceneFile;
  std::string SceneDir;       ///< folder of the scene file; relative paths resolve here
  std::string DemDir;         ///< where DEM file names resolve (see ResolveDemDir)
  std::string Date;           ///< the scene's date, YYYY-MM-DD (time.date), empty if none
  std::string TimeZone;       ///< IANA time zone of the scene's clock (time.timeZone), empty if none
  vtkMiniBayFrame* Frame = nullptr;
  vtkRenderer* Renderer = nullptr;
  vtkLight* Sun = nullptr;
  /// The size the scene is drawn at (Build's size; 1280x720 when built without a window).
  int WindowSize[2] = { 1280, 720 };
  /// Built by Scene::Build into its window (false: BuildObjects alone, vtkMiniBaySceneReader's path).
  bool Windowed = false;
  /// The scene has a `world` (set by its section): the terrain section builds nothing.
  bool HasWorld = false;
  double SunDirection[3] = { 0, 0, 1 }; ///< unit vector toward the sun, scene frame
  std::vector<std::string> Warnings;    ///< printed by the caller, one line each
  /// Every object of the scene by id (models, trains); see vtkMiniBaySceneCatalog.
  vtkSmartPointer<vtkMiniBaySceneCatalog> Catalog = vtkSmartPointer<vtkMiniBaySceneCatalog>::New();
  /// The terrain height under (x, y), on the terrain's MiniBayTerrainProbe (set by the
  /// terrain section), for the lookups the scene makes itself (labels, the viewer's
  /// clearance); filters clamp to the ground on their terrain ports instead.
  std::function<bool(double x, double y, double& z)> TerrainHeight;
  /// The renderer's air (cloud shadows, haze), read by every MiniBay mapper; see vtkMiniBayAtmosphere.
  vtkSmartPointer<vtkMiniBayAtmosphere> Atmosphere = vtkSmartPointer<vtkMiniBayAtmosphere>::New();
  /// The scene's default style (top-level `style`), null for stock; see MiniBayStyle.h.
  std::shared_ptr<const StyleSettings> DefaultStyle;
};

/**
 * One top-level section of a scene file. Parse() validates and stores the
 * JSON (throwing SceneError), Build() adds props to the renderer once,
 * SetTime() moves what animates without rebuilding.
 */
class SceneSection
{
public:
  virtual ~SceneSection() = default;
  virtual const char* Key() const = 0;
  virtual void Parse(const nlohmann::json& value, const JsonReader& reader) = 0;
  virtual void Build(SceneContext& context) = 0;
  virtual void SetTime(SceneContext&, double /*t*/) {}
  /**
   * Interaction level of detail (`minibay view` while the camera moves): on,
   * the section draws a cheaper stand-in (a coarser mesh, fewer objects); off,
   * the full drawing again. Default: nothing changes.
   */
  virtual void SetInteracting(SceneContext&, bool /*interacting*/) {}
  /// After every section is built and the scene's camera placed (the world loads its first view). Default: nothing.
  virtual void CameraPlaced(SceneContext&) {}
  /// Sections built earlier come first (terrain before models).
  virtual int Order() const { return 100; }
};

/// The registered sections, one new instance each.
std::vector<std::unique_ptr<SceneSection>> MakeSceneSections();

/**
 * A stand-in for `full` drawing `data`: a new actor of the same property
 * (shared), placement and mapper settings (a stylized mapper shares the
 * shading, so style changes reach both), not pickable, hidden, added to `ren`.
 */
vtkSmartPointer<vtkActor> MakeStandInActor(vtkActor* full, vtkPolyData* data, vtkRenderer* ren);

/// The DEM folder: `explicitDir` if given, else $MINIBAY_DEM_DIR, else the build's default.
std::string ResolveDemDir(const std::string& explicitDir);

class Scene
{
public:
  Scene();
  ~Scene();

  /// Read and validate a scene file (throws SceneError).
  void Load(const std::string& fileName);
  /// Build into an on-screen window (for an interactor, `minibay view`) instead of offscreen. Default off.
  void SetInteractive(bool interactive) { this->Interactive = interactive; }
  bool GetInteractive() const { return this->Interactive; }
  /// Build the VTK scene in an offscreen (or, interactive, on-screen) window of the given size (throws SceneError).
  void Build(int width, int height, const std::string& demDir = std::string());

  /// The largest image side, in pixels (OpenGL's texture limit on llvmpipe).
  static constexpr int MaxImageSide = 16384;
  /**
   * Memory one pixel of a frame takes, in bytes, for the check below: the
   * window's color and depth buffers, the cloud and shadow passes' float
   * targets, the grabbed image and the PNG encoder's copy (measured: see
   * docs/fuzzing.md).
   */
  static constexpr std::uint64_t ImageBytesPerPixel = 64;
  /**
   * Throws SceneError unless a width x height frame fits: each side in
   * 1..MaxImageSide, and width * height * ImageBytesPerPixel at most half of
   * MemoryLimit() (physical memory, or ulimit -v when lower).
   */
  static void CheckImageSize(int width, int height);
  /**
   * Build the scene's objects, sun and camera into the renderer without a
   * window or a display (vtkMiniBaySceneReader's path; Build() calls it).
   * Throws SceneError.
   */
  void BuildObjects(const std::string& demDir = std::string());
  /// Whether BuildObjects() has run.
  bool IsBuilt() const { return this->Built; }

  /// One drawable object of a built scene: a prop of the renderer and its name.
  struct Object
  {
    std::string Id;      ///< catalog id ("terrain", "BART-12") or <section>[-N] ("buildings", "map-2")
    std::string Section; ///< the scene-file key that built it
    vtkProp* Prop = nullptr;
  };
  /// The objects in the order the sections built them (valid once built).
  const std::vector<Object>& GetObjects() const { return this->Objects; }

  ///@{
  /// The scene's sun, camera and background as the file sets them (valid once loaded).
  vtkMiniBaySun* GetSun() const { return this->Sun; }
  double GetAmbient() const { return this->Ambient; }
  const double* GetBackgroundTop() const { return this->BackgroundTop; }
  const double* GetBackgroundBottom() const { return this->BackgroundBottom; }
  ///@}
  /// Move everything that animates to scene time t, seconds (throws SceneError).
  void SetTime(double t);
  /// Interaction level of detail on every section (SceneSection::SetInteracting). Default off.
  void SetInteracting(bool interacting);
  bool GetInteracting() const { return this->Interacting; }
  /// Render and write a PNG atomically (throws SceneError).
  void RenderToPNG(const std::string& fileName);

  vtkRenderWindow* GetRenderWindow() const;
  vtkRenderer* GetRenderer() const;
  SceneContext& GetContext() { return this->Context; }
  const std::vector<std::unique_ptr<SceneSection>>& GetSections() const { return this->Sections; }
  /// The first section of type T, or nullptr.
  template <class T>
  T* FindSection() const
  {
    for (const auto& section : this->Sections)
    {
      if (auto* found = dynamic_cast<T*>(section.get()))
      {
        return found;
      }
    }
    return nullptr;
  }

  /// Scene time range declared by the file ("time": {"start", "end"}), seconds.
  double TimeStart = 0.0;
  double TimeEnd = 0.0;

private:
  /// Load()'s work; `current` names the section being read (for errors).
  void LoadSections(const std::string& fileName, std::string& current);
  /// A built-in top-level key of `doc` (origin, sun, camera, background, time, documentation); false if `key` is none.
  bool LoadBuiltIn(const std::string& key, const nlohmann::json& doc, const JsonReader& reader);
  /// The `time` key: start, end, date and time zone.
  void LoadTime(const nlohmann::json& value, const JsonReader& reader);
  /// A section's key, parsed by its section; an unknown key is an error.
  void LoadSection(const std::string& key, const nlohmann::json& value, const JsonReader& reader);
  ///@{
  /// BuildObjects()'s steps: the sun and ambient light, each section's objects, the camera.
  void BuildLight();
  void BuildSections();
  void PlaceCamera();
  ///@}

  SceneContext Context;
  std::vector<std::unique_ptr<SceneSection>> Sections;
  vtkNew<vtkMiniBayFrame> Frame;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkMiniBaySun> Sun;
  std::vector<Object> Objects;
  /// Point the sun at SunAzimuth/SunElevation (vtkMiniBaySun's convention).
  void UpdateSun();

  double SunAzimuth = 225.0, SunElevation = 35.0, SunIntensity = 1.0, Ambient = 0.25;
  bool Interacting = false;
  bool SunFromTime = false; ///< sun.fromTime: the real sun at time.date + scene time
  /// With sun.fromTime, set SunAzimuth/SunElevation for scene time t; false otherwise.
  bool UpdateSunFromTime(double t);
  double SunColor[3] = { 1.0, 0.97, 0.9 };
  double Eye[3] = { -122.39, 37.715, 2600.0 };
  double LookAt[3] = { -122.47, 37.805, 0.0 };
  double ViewAngle = 40.0;
  bool Parallel = false;
  double ParallelScale = 5000.0;
  double BackgroundTop[3] = { 0.38, 0.6, 0.86 };
  double BackgroundBottom[3] = { 0.85, 0.9, 0.95 };
  bool Loaded = false;
  bool Built = false;
  bool Interactive = false;
};

/**
 * Update an algorithm and turn a failed request into a SceneError carrying
 * the algorithm's own error message (prefixed by `what`).
 */
void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& what);
}

#endif
