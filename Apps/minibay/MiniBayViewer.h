// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayViewer.h
 * @brief `minibay view`: an interactive window on a built scene.
 *
 * The viewer owns the window's interactor and a vtkMiniBayFlightStyle
 * (orbit, fly, terrain clearance, `R` reset) and adds the scene's own keys:
 *
 * | key | action |
 * | --- | --- |
 * | space | play / pause the scene clock |
 * | `+` / `-` | clock rate ×2 / ÷2 (1 scene second per second at start) |
 * | `.` / `,` | step the clock forward / back by one rate-second |
 * | digits, `:` then Enter | jump to a clock time (`8`, `0830`, `8:30`, `08:30:15`); Backspace edits, Esc cancels |
 * | click | pick the object under the cursor |
 * | `n` / `N` | next / previous style of the picked object |
 * | `m` / `M` | next / previous style of every object |
 * | `c` | clouds on / off |
 * | `p` | screenshot (written atomically) |
 * | `h` | key help on stdout |
 * | Esc | quit (or cancel a clock entry) |
 *
 * Styles cycle through vtkMiniBayStylizedShading's list (stock, blinn-phong,
 * cel, edge, outline, pixel); only objects drawn by vtkMiniBayStylizedMapper
 * change (instanced stock trains keep theirs). A status line (vtkTextActor)
 * shows the clock, the rate, the object under the cursor (its catalog id, a
 * model's height), the picked object and its style, and frames per second.
 *
 * Frame budget: while the camera moves (a drag, a flight key, the wheel) or
 * the clock runs, the clouds are marched at 1/InteractiveReduction of the
 * window's resolution (vtkMiniBayCloudMapper::ReductionFactor); a quarter
 * second after the last move the frame is drawn at full resolution, and
 * still frames then accumulate (up to StillFrames) so that the dithered
 * march converges. While the camera moves (not while only the clock runs),
 * the opaque scene draws its interaction level of detail too
 * (Scene::SetInteracting: a coarse terrain, the major roads, the buildings'
 * culling frozen and raised); a quarter second after the last camera move the
 * full scene is back. Screenshots are full-quality frames.
 *
 * A scene with a `world` (MiniBayWorldSection.h) is viewed without waiting
 * for its tiles (the section's WaitForTiles off, set before the build): a
 * tile still loading is drawn by its parent, and the timer renders again as
 * soon as new tiles are built, moving or not; the status line adds the
 * tiles drawn and queued and the tile cache's MiB; a screenshot waits for
 * every tile of its view (a still frame). The world needs no
 * interaction stand-ins: it selects the same way moving and still.
 */
#ifndef MiniBayViewer_h
#define MiniBayViewer_h

#include "MiniBayFrameRate.h"
#include "MiniBayScene.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <string>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkObject;
class vtkRenderWindowInteractor;
class vtkTextActor;
class vtkMiniBayFlightStyle;
class vtkMiniBayCloudMapper;
class vtkMiniBayStylizedMapper;
class vtkMiniBayWorld;

namespace minibay
{
class Viewer
{
public:
  /// The scene must be built (Scene::SetInteractive(true) before Build).
  explicit Viewer(Scene& scene);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Screenshot file names: a printf pattern, or `name.png` numbered `name_0000.png`, ...
  void SetScreenshotPattern(const std::string& pattern) { this->ScreenshotPattern = pattern; }
  /// Scene clock at start, seconds, and whether it runs.
  void SetTime(double t);
  void SetPlaying(bool playing) { this->Playing = playing; }
  /// Cloud resolution divisor while moving, 1 (off) to 8. Default 2 (`minibay view`: 4).
  void SetInteractiveReduction(int f) { this->Reduction = std::max(1, std::min(8, f)); }
  int GetInteractiveReduction() const { return this->Reduction; }
  /// Still frames accumulated after a move (0: none). Default 8.
  void SetStillFrames(int n) { this->StillFrames = std::max(0, n); }
  /// The cloud mapper's current reduction (1 when still).
  int GetCurrentReduction() const;
  /// The opaque scene's interaction level of detail while the camera moves. Default on.
  void SetInteractionLOD(bool on) { this->InteractionLOD = on; }
  bool GetInteractionLOD() const { return this->InteractionLOD; }

  /// Render the first frame and run the event loop until the window closes.
  void Start();
  /// Play a recorded event stream (vtkInteractorEventRecorder format) synchronously.
  void PlayEvents(const std::string& events);
  /// Advance a playing clock by `wallSeconds` of real time and render (the timer's work).
  void Tick(double wallSeconds);
  /**
   * The timer's other work at time `now` (vtkTimerLog::GetUniversalTime()):
   * a quarter second after the last move, back to full quality (clouds,
   * level of detail) and render; then accumulate still frames.
   */
  void Idle(double now);

  /// Catalog id of the object at a display position ("" for none), with a short description.
  std::string IdAt(int x, int y, std::string* description = nullptr);

  double GetTime() const { return this->Time; }
  double GetRate() const { return this->Rate; }
  bool IsPlaying() const { return this->Playing; }
  const std::string& GetPickedId() const { return this->PickedId; }
  /// The picked object's style name ("" when nothing stylable is picked).
  std::string GetPickedStyle() const;
  const std::vector<std::string>& GetScreenshots() const { return this->Screenshots; }
  std::string GetStatusText() const;
  bool GetCloudsVisible() const { return this->CloudsVisible; }
  vtkRenderWindowInteractor* GetInteractor() const;
  vtkMiniBayFlightStyle* GetStyle() const;

private:
  static void OnEvent(vtkObject* caller, unsigned long event, void* client, void* call);
  void Key(char key);
  void Pick(int x, int y);
  vtkMiniBayCloudMapper* CloudMapper() const;
  void CycleStyle(vtkMiniBayStylizedMapper* mapper, int step);
  void CycleAll(int step);
  void Screenshot();
  void JumpToEntry();
  void UpdateStatus();
  void ShowCloudsVisible(bool visible);
  void SetCloudReduction(int f);
  void MarkMoving(bool camera);
  /// The scene's world (null without a `world` section).
  vtkMiniBayWorld* World() const;

  Scene& TheScene;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkMiniBayFlightStyle> Style;
  vtkNew<vtkTextActor> Status;
  vtkNew<vtkCallbackCommand> Callback;
  vtkSmartPointer<vtkActor> PickedActor;
  std::string PickedId;
  std::string HoverText;
  std::string Message;
  std::string TimeEntry;
  std::string ScreenshotPattern = "minibay-view.png";
  std::vector<std::string> Screenshots;
  double Time = 0.0;
  double Rate = 1.0;
  bool Playing = false;
  bool CloudsVisible = true;
  bool CloudShadows = false;
  FrameRate Frames; ///< frames presented (the render window's EndEvent)
  double LastTick = -1.0;
  int Reduction = 2;
  int StillFrames = 8;
  double LastMove = -1.0;
  double LastCameraMove = -1.0;
  bool InteractionLOD = true;
};
}

#endif
