// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayFlightStyle
 * @brief   orbit around a ground point and fly over terrain, never below it
 *
 * Mouse: left drag orbits the camera around its focal point (a point on the
 * ground: azimuth about +Z, elevation about the camera's right axis, kept
 * between MinimumElevation and 89°); middle drag (or Shift + left drag) pans
 * along the ground; right drag and the wheel dolly toward the focal point. A
 * left click (press and release within ClickTolerance pixels) invokes
 * vtkCommand::PickEvent with the display position (int[2]) as call data;
 * a move without a drag invokes HoverEvent.
 *
 * Keys: W/S fly forward/back along the view direction projected on the
 * ground, A/D sideways, Q/E down/up; each press (or key repeat) moves by
 * FlightSpeed × the height above the terrain (at least MinimumStep meters),
 * so that the flight is slow near the ground and fast from high up. R resets
 * the camera to the home view (SetHomeCamera). Every other key is left to
 * the application: the style invokes KeyEvent with the key code (char) as
 * call data (GetInteractor()->GetKeySym() for the name); VTK's default key
 * bindings (wireframe, stereo, exit on E, ...) are off.
 *
 * After every camera move the eye is kept at least Clearance meters above the
 * terrain (TerrainHeight; sea level 0 where it has no value), and
 * StartInteractionEvent / EndInteractionEvent bracket every drag so that an
 * application can render cheaply while the camera moves (IsMoving()).
 *
 * Units: scene meters, +Z up. Wrapped for Python (minibay.MiniBayInteraction),
 * where the ground is sea level: SetTerrainHeight takes a C++ callback.
 * @sa vtkInteractorStyleTerrain, vtkInteractorStyleFlight
 */
#ifndef vtkMiniBayFlightStyle_h
#define vtkMiniBayFlightStyle_h

#include "MiniBayInteractionModule.h" // For export macro
#include <vtkCommand.h>
#include <vtkInteractorStyle.h>

#include <functional>

class vtkCamera;

class MINIBAYINTERACTION_EXPORT vtkMiniBayFlightStyle : public vtkInteractorStyle
{
public:
  static vtkMiniBayFlightStyle* New();
  vtkTypeMacro(vtkMiniBayFlightStyle, vtkInteractorStyle);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Terrain height at scene (x, y): false where there is none (sea level 0 is used).
  void SetTerrainHeight(std::function<bool(double, double, double&)> f)
  {
    this->TerrainHeight = std::move(f);
  }
  /// Terrain height at (x, y), 0 where TerrainHeight has none.
  double GroundHeight(double x, double y) const;

  ///@{
  /// Fraction of the height above the terrain flown per key press. Default 0.1.
  vtkSetClampMacro(FlightSpeed, double, 1e-4, 10.0);
  vtkGetMacro(FlightSpeed, double);
  ///@}
  ///@{
  /// Smallest step of a key press, meters. Default 5.
  vtkSetClampMacro(MinimumStep, double, 0.01, 1e6);
  vtkGetMacro(MinimumStep, double);
  ///@}
  ///@{
  /// Smallest height of the eye above the terrain, meters. Default 10.
  vtkSetClampMacro(Clearance, double, 0.0, 1e6);
  vtkGetMacro(Clearance, double);
  ///@}
  ///@{
  /// Lowest elevation of the eye seen from the focal point, degrees. Default 2.
  vtkSetClampMacro(MinimumElevation, double, -89.0, 89.0);
  vtkGetMacro(MinimumElevation, double);
  ///@}
  ///@{
  /// Degrees of orbit per pixel of drag. Default 0.3.
  vtkSetClampMacro(OrbitRate, double, 0.001, 10.0);
  vtkGetMacro(OrbitRate, double);
  ///@}
  ///@{
  /// Largest press-to-release distance of a click, pixels. Default 3.
  vtkSetClampMacro(ClickTolerance, int, 0, 100);
  vtkGetMacro(ClickTolerance, int);
  ///@}

  /// The view `R` returns to (copied).
  void SetHomeCamera(vtkCamera* camera);
  /// Back to the home view.
  void ResetToHome();
  /// Whether a drag is in progress.
  bool IsMoving() const { return this->Dragging; }

  /// The clipping range for the visible props (what every move does; call it when they change).
  void ResetClippingRange();
  /// Keep the current camera's eye above the terrain (called after every move).
  void ClampToTerrain();

  /// Fly by (forward, right, up) steps; each step is the current key-press step.
  void Fly(double forward, double right, double up);
  /// The key-press step at the current eye, meters.
  double FlightStep() const;

  void OnMouseMove() override;
  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnChar() override;

  /// The style's events (an enum so that Python sees them as class constants).
  enum EventIds : unsigned long
  {
    /// Invoked for every key the style does not use; call data: the key code (char*).
    KeyEvent = vtkCommand::UserEvent + 1401,
    /// Invoked when the mouse moves without a drag (the cursor's object may have changed).
    HoverEvent = vtkCommand::UserEvent + 1402
  };

protected:
  vtkMiniBayFlightStyle();
  ~vtkMiniBayFlightStyle() override;

  enum Mode
  {
    None,
    Orbit,
    PanMode,
    Dolly
  };
  void BeginDrag(int mode);
  void EndDrag();
  void OrbitBy(double dx, double dy);
  void PanBy(int x0, int y0, int x1, int y1);
  void DollyBy(double factor);
  void Moved();

  std::function<bool(double, double, double&)> TerrainHeight;
  double FlightSpeed = 0.1;
  double MinimumStep = 5.0;
  double Clearance = 10.0;
  double MinimumElevation = 2.0;
  double OrbitRate = 0.3;
  int ClickTolerance = 3;
  int DragMode = None;
  bool Dragging = false;
  int PressPosition[2] = { 0, 0 };
  vtkCamera* Home = nullptr;

private:
  vtkMiniBayFlightStyle(const vtkMiniBayFlightStyle&) = delete;
  void operator=(const vtkMiniBayFlightStyle&) = delete;
};

#endif
