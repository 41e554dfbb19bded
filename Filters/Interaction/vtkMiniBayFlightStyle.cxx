// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayFlightStyle.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

vtkStandardNewMacro(vtkMiniBayFlightStyle);

vtkMiniBayFlightStyle::vtkMiniBayFlightStyle() = default;

vtkMiniBayFlightStyle::~vtkMiniBayFlightStyle()
{
  if (this->Home)
  {
    this->Home->Delete();
  }
}

void vtkMiniBayFlightStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FlightSpeed: " << this->FlightSpeed << "\n";
  os << indent << "MinimumStep: " << this->MinimumStep << "\n";
  os << indent << "Clearance: " << this->Clearance << "\n";
  os << indent << "MinimumElevation: " << this->MinimumElevation << "\n";
  os << indent << "OrbitRate: " << this->OrbitRate << "\n";
  os << indent << "ClickTolerance: " << this->ClickTolerance << "\n";
}

double vtkMiniBayFlightStyle::GroundHeight(double x, double y) const
{
  double z = 0.0;
  if (this->TerrainHeight && this->TerrainHeight(x, y, z) && std::isfinite(z))
  {
    return z;
  }
  return 0.0;
}

void vtkMiniBayFlightStyle::SetHomeCamera(vtkCamera* camera)
{
  if (!this->Home)
  {
    this->Home = vtkCamera::New();
  }
  this->Home->DeepCopy(camera);
}

void vtkMiniBayFlightStyle::ResetToHome()
{
  if (!this->Home || !this->CurrentRenderer)
  {
    return;
  }
  vtkCamera* cam = this->CurrentRenderer->GetActiveCamera();
  cam->DeepCopy(this->Home);
  cam->Modified(); // DeepCopy keeps the MTime: the renderer would keep the last view's matrices
  this->Moved();
}

void vtkMiniBayFlightStyle::ClampToTerrain()
{
  if (!this->CurrentRenderer)
  {
    return;
  }
  vtkCamera* cam = this->CurrentRenderer->GetActiveCamera();
  double p[3];
  cam->GetPosition(p);
  const double floor = this->GroundHeight(p[0], p[1]) + this->Clearance;
  if (p[2] < floor)
  {
    p[2] = floor;
    cam->SetPosition(p);
    cam->OrthogonalizeViewUp();
  }
}

double vtkMiniBayFlightStyle::FlightStep() const
{
  if (!this->CurrentRenderer)
  {
    return this->MinimumStep;
  }
  double p[3];
  this->CurrentRenderer->GetActiveCamera()->GetPosition(p);
  const double height = p[2] - this->GroundHeight(p[0], p[1]);
  return std::max(this->MinimumStep, this->FlightSpeed * height);
}

void vtkMiniBayFlightStyle::Fly(double forward, double right, double up)
{
  if (!this->CurrentRenderer)
  {
    return;
  }
  vtkCamera* cam = this->CurrentRenderer->GetActiveCamera();
  double dir[3];
  cam->GetDirectionOfProjection(dir);
  double f[3] = { dir[0], dir[1], 0.0 };
  if (vtkMath::Normalize(f) < 1e-9)
  {
    // Looking straight down: forward is the screen's up.
    cam->GetViewUp(f);
    f[2] = 0.0;
    vtkMath::Normalize(f);
  }
  const double z[3] = { 0, 0, 1 };
  double r[3];
  vtkMath::Cross(f, z, r);
  const double step = this->FlightStep();
  double d[3];
  for (int i = 0; i < 3; ++i)
  {
    d[i] = step * (forward * f[i] + right * r[i] + up * z[i]);
  }
  double p[3], fp[3];
  cam->GetPosition(p);
  cam->GetFocalPoint(fp);
  for (int i = 0; i < 3; ++i)
  {
    p[i] += d[i];
    fp[i] += d[i];
  }
  cam->SetPosition(p);
  cam->SetFocalPoint(fp);
  this->Moved();
}

void vtkMiniBayFlightStyle::OrbitBy(double dx, double dy)
{
  vtkCamera* cam = this->CurrentRenderer->GetActiveCamera();
  double p[3], fp[3];
  cam->GetPosition(p);
  cam->GetFocalPoint(fp);
  double v[3] = { p[0] - fp[0], p[1] - fp[1], p[2] - fp[2] };
  const double r = vtkMath::Norm(v);
  if (r <= 0.0)
  {
    return;
  }
  double az = std::atan2(v[1], v[0]);
  double el = std::asin(std::max(-1.0, std::min(1.0, v[2] / r)));
  az -= vtkMath::RadiansFromDegrees(dx * this->OrbitRate);
  el -= vtkMath::RadiansFromDegrees(dy * this->OrbitRate);
  el = std::max(vtkMath::RadiansFromDegrees(this->MinimumElevation),
    std::min(vtkMath::RadiansFromDegrees(89.0), el));
  p[0] = fp[0] + r * std::cos(el) * std::cos(az);
  p[1] = fp[1] + r * std::cos(el) * std::sin(az);
  p[2] = fp[2] + r * std::sin(el);
  cam->SetPosition(p);
  cam->SetViewUp(0, 0, 1);
  cam->OrthogonalizeViewUp();
}

void vtkMiniBayFlightStyle::PanBy(int x0, int y0, int x1, int y1)
{
  vtkCamera* cam = this->CurrentRenderer->GetActiveCamera();
  double fp[3], p[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(p);
  double focal[3];
  this->ComputeWorldToDisplay(fp[0], fp[1], fp[2], focal);
  double a[4], b[4];
  this->ComputeDisplayToWorld(x0, y0, focal[2], a);
  this->ComputeDisplayToWorld(x1, y1, focal[2], b);
  // Along the ground: the focal point slides over the terrain.
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  fp[0] += dx;
  fp[1] += dy;
  p[0] += dx;
  p[1] += dy;
  const double dz = this->GroundHeight(fp[0], fp[1]) - fp[2];
  fp[2] += dz;
  p[2] += dz;
  cam->SetFocalPoint(fp);
  cam->SetPosition(p);
}

void vtkMiniBayFlightStyle::DollyBy(double factor)
{
  vtkCamera* cam = this->CurrentRenderer->GetActiveCamera();
  if (cam->GetParallelProjection())
  {
    cam->SetParallelScale(cam->GetParallelScale() / factor);
    return;
  }
  double p[3], fp[3];
  cam->GetPosition(p);
  cam->GetFocalPoint(fp);
  const double dist = std::sqrt(vtkMath::Distance2BetweenPoints(p, fp));
  const double next = std::max(1.0, dist / factor);
  for (int i = 0; i < 3; ++i)
  {
    p[i] = fp[i] + (p[i] - fp[i]) * next / dist;
  }
  cam->SetPosition(p);
}

void vtkMiniBayFlightStyle::ResetClippingRange()
{
  if (this->AutoAdjustCameraClippingRange && this->CurrentRenderer)
  {
    // The near plane follows the renderer's near clipping plane tolerance
    // (a scene with models sets it: minibay::ModelsSection::KeepNearPlaneClose).
    this->CurrentRenderer->ResetCameraClippingRange();
  }
}

void vtkMiniBayFlightStyle::Moved()
{
  this->ClampToTerrain();
  this->ResetClippingRange();
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  if (this->Interactor)
  {
    this->Interactor->Render();
  }
}

void vtkMiniBayFlightStyle::BeginDrag(int mode)
{
  const int* pos = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  if (!this->CurrentRenderer)
  {
    return;
  }
  this->DragMode = mode;
  this->Dragging = true;
  this->StartState(mode == Orbit ? VTKIS_ROTATE : mode == PanMode ? VTKIS_PAN : VTKIS_DOLLY);
}

void vtkMiniBayFlightStyle::EndDrag()
{
  if (!this->Dragging)
  {
    return;
  }
  this->Dragging = false;
  this->DragMode = None;
  this->StopState();
}

void vtkMiniBayFlightStyle::OnMouseMove()
{
  vtkRenderWindowInteractor* rwi = this->Interactor;
  const int* pos = rwi->GetEventPosition();
  const int* last = rwi->GetLastEventPosition();
  if (!this->Dragging || !this->CurrentRenderer)
  {
    this->InvokeEvent(HoverEvent, nullptr);
    return;
  }
  switch (this->DragMode)
  {
    case Orbit:
      this->OrbitBy(pos[0] - last[0], pos[1] - last[1]);
      break;
    case PanMode:
      this->PanBy(last[0], last[1], pos[0], pos[1]);
      break;
    case Dolly:
      this->DollyBy(std::pow(1.01, pos[1] - last[1]));
      break;
    default:
      return;
  }
  this->Moved();
}

void vtkMiniBayFlightStyle::OnLeftButtonDown()
{
  const int* pos = this->Interactor->GetEventPosition();
  this->PressPosition[0] = pos[0];
  this->PressPosition[1] = pos[1];
  this->BeginDrag(this->Interactor->GetShiftKey() ? PanMode : Orbit);
}

void vtkMiniBayFlightStyle::OnLeftButtonUp()
{
  const bool wasDragging = this->Dragging;
  this->EndDrag();
  const int* pos = this->Interactor->GetEventPosition();
  if (wasDragging && std::abs(pos[0] - this->PressPosition[0]) <= this->ClickTolerance &&
    std::abs(pos[1] - this->PressPosition[1]) <= this->ClickTolerance)
  {
    int xy[2] = { pos[0], pos[1] };
    this->InvokeEvent(vtkCommand::PickEvent, xy);
  }
}

void vtkMiniBayFlightStyle::OnMiddleButtonDown()
{
  this->BeginDrag(PanMode);
}

void vtkMiniBayFlightStyle::OnMiddleButtonUp()
{
  this->EndDrag();
}

void vtkMiniBayFlightStyle::OnRightButtonDown()
{
  this->BeginDrag(Dolly);
}

void vtkMiniBayFlightStyle::OnRightButtonUp()
{
  this->EndDrag();
}

void vtkMiniBayFlightStyle::OnMouseWheelForward()
{
  const int* pos = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  if (this->CurrentRenderer)
  {
    this->DollyBy(1.2);
    this->Moved();
  }
}

void vtkMiniBayFlightStyle::OnMouseWheelBackward()
{
  const int* pos = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  if (this->CurrentRenderer)
  {
    this->DollyBy(1.0 / 1.2);
    this->Moved();
  }
}

void vtkMiniBayFlightStyle::OnChar()
{
  vtkRenderWindowInteractor* rwi = this->Interactor;
  const int* pos = rwi->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  char key = rwi->GetKeyCode();
  switch (std::tolower(static_cast<unsigned char>(key)))
  {
    case 'w':
      this->Fly(1, 0, 0);
      return;
    case 's':
      this->Fly(-1, 0, 0);
      return;
    case 'a':
      this->Fly(0, -1, 0);
      return;
    case 'd':
      this->Fly(0, 1, 0);
      return;
    case 'q':
      this->Fly(0, 0, -1);
      return;
    case 'e':
      this->Fly(0, 0, 1);
      return;
    case 'r':
      this->ResetToHome();
      return;
    default:
      this->InvokeEvent(KeyEvent, &key);
  }
}
