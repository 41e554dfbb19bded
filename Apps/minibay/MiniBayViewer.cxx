// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayViewer.h"

#include "MiniBayCloudsSection.h"
#include "MiniBayImageOutput.h"
#include "MiniBayModelsSection.h"
#include "MiniBayTerrainSection.h"
#include "MiniBayWorldSection.h"
#include "vtkMiniBayFlightStyle.h"

#include <MiniBayTime.h>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAlgorithm.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkMath.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkMiniBayStylizedMapper.h>
#include <vtkMiniBayStylizedShading.h>
#include <vtkPropPicker.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeCollection.h>
#include <vtkWorldPointPicker.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace minibay
{
namespace
{
constexpr int NumberOfStyles = 6; // vtkMiniBayStylizedShading::Styles, STOCK = 5 included

/// Stock first, then the stylized styles in their enum order.
int NextStyle(int style, int step)
{
  // Order: stock, blinn-phong, cel, edge, outline, pixel.
  const int order[NumberOfStyles] = { vtkMiniBayStylizedShading::STOCK,
    vtkMiniBayStylizedShading::BLINN_PHONG, vtkMiniBayStylizedShading::CEL,
    vtkMiniBayStylizedShading::EDGE, vtkMiniBayStylizedShading::OUTLINE,
    vtkMiniBayStylizedShading::PIXEL };
  int i = 0;
  while (i < NumberOfStyles && order[i] != style)
  {
    ++i;
  }
  i = ((i + step) % NumberOfStyles + NumberOfStyles) % NumberOfStyles;
  return order[i];
}

std::string Clock(double t)
{
  double day = std::fmod(t, 86400.0);
  if (day < 0)
  {
    day += 86400.0;
  }
  const int s = static_cast<int>(std::floor(day));
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%02d:%02d:%02d", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}


/// Clock entry: "8", "0830", "8:30", "08:30:15" -> seconds of the day; false if malformed.
bool ParseClock(const std::string& text, double& seconds)
{
  minibay::ClockFormat entry;
  entry.MaxHours = 47;
  entry.AllowDigitsOnly = true;
  return minibay::ParseClockTime(text, seconds, entry);
}

double BoxDistance(const double b[6], const double p[3])
{
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double lo = b[2 * i] - p[i], hi = p[i] - b[2 * i + 1];
    const double d = std::max(0.0, std::max(lo, hi));
    d2 += d * d;
  }
  return std::sqrt(d2);
}
}

Viewer::Viewer(Scene& scene)
  : TheScene(scene)
{
  vtkRenderWindow* window = scene.GetRenderWindow();
  this->Interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  this->Interactor->SetRenderWindow(window);
  this->Style = vtkSmartPointer<vtkMiniBayFlightStyle>::New();
  this->Style->SetTerrainHeight(scene.GetContext().TerrainHeight);
  this->Style->SetDefaultRenderer(scene.GetRenderer());
  this->Style->SetCurrentRenderer(scene.GetRenderer());
  this->Style->SetHomeCamera(scene.GetRenderer()->GetActiveCamera());
  this->Interactor->SetInteractorStyle(this->Style);
  this->Interactor->Initialize();

  this->Callback->SetCallback(&Viewer::OnEvent);
  this->Callback->SetClientData(this);
  this->Style->AddObserver(vtkMiniBayFlightStyle::KeyEvent, this->Callback);
  this->Style->AddObserver(vtkMiniBayFlightStyle::HoverEvent, this->Callback);
  this->Style->AddObserver(vtkCommand::PickEvent, this->Callback);
  this->Style->AddObserver(vtkCommand::InteractionEvent, this->Callback);
  this->Style->AddObserver(vtkCommand::StartInteractionEvent, this->Callback);
  this->Style->AddObserver(vtkCommand::EndInteractionEvent, this->Callback);
  this->Interactor->AddObserver(vtkCommand::TimerEvent, this->Callback);
  scene.GetRenderer()->AddObserver(vtkCommand::StartEvent, this->Callback);
  // A frame counts when the window has drawn and presented it.
  scene.GetRenderWindow()->AddObserver(vtkCommand::EndEvent, this->Callback);

  this->Status->GetTextProperty()->SetFontSize(16);
  this->Status->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  this->Status->GetTextProperty()->ShadowOn();
  this->Status->SetDisplayPosition(8, 8);
  scene.GetRenderer()->AddActor2D(this->Status);

  // Clouds are not picked (they write no depth), nor is the status line.
  vtkVolumeCollection* volumes = scene.GetRenderer()->GetVolumes();
  volumes->InitTraversal();
  while (vtkVolume* v = volumes->GetNextVolume())
  {
    v->PickableOff();
  }
  this->Status->PickableOff();
  this->CloudShadows = scene.GetContext().Atmosphere->GetCloudShadows();
  if (this->World())
  {
    // Flying a few meters over a world hundreds of km across: the near plane stays close.
    ModelsSection::KeepNearPlaneClose(scene.GetRenderer());
  }
  this->Time = scene.TimeStart;
  if (vtkMiniBayCloudMapper* clouds = this->CloudMapper())
  {
    clouds->AccumulateOn();
  }
}

vtkMiniBayCloudMapper* Viewer::CloudMapper() const
{
  auto* clouds = this->TheScene.FindSection<CloudsSection>();
  vtkVolume* v = clouds ? clouds->GetVolume() : nullptr;
  return v ? vtkMiniBayCloudMapper::SafeDownCast(v->GetMapper()) : nullptr;
}

int Viewer::GetCurrentReduction() const
{
  vtkMiniBayCloudMapper* m = this->CloudMapper();
  return m ? m->GetReductionFactor() : 1;
}

void Viewer::SetCloudReduction(int f)
{
  if (vtkMiniBayCloudMapper* m = this->CloudMapper())
  {
    m->SetReductionFactor(f);
  }
}

void Viewer::MarkMoving(bool camera)
{
  this->LastMove = vtkTimerLog::GetUniversalTime();
  this->SetCloudReduction(this->Reduction);
  if (camera)
  {
    this->LastCameraMove = this->LastMove;
    this->TheScene.SetInteracting(this->InteractionLOD);
  }
}

vtkMiniBayWorld* Viewer::World() const
{
  auto* world = this->TheScene.FindSection<WorldSection>();
  return world ? world->GetWorld() : nullptr;
}

void Viewer::Idle(double now)
{
  // Tiles that arrived since the last frame are drawn, moving or not.
  vtkMiniBayWorld* world = this->World();
  if (world && world->TakeNewTiles())
  {
    this->Style->ResetClippingRange();
    this->Interactor->Render();
  }
  // A quarter second after the last move: full quality, then accumulate.
  if (this->Style->IsMoving())
  {
    return;
  }
  bool changed = false;
  if (this->TheScene.GetInteracting() && now - this->LastCameraMove >= 0.25)
  {
    this->TheScene.SetInteracting(false); // even while the clock plays
    this->Style->ResetClippingRange();     // for the full scene's bounds
    changed = true;
  }
  vtkMiniBayCloudMapper* m = this->CloudMapper();
  const bool clouds = m && this->CloudsVisible && !this->Playing && now - this->LastMove >= 0.25;
  if (clouds && m->GetReductionFactor() != 1)
  {
    m->SetReductionFactor(1);
    changed = true;
  }
  if (changed || (clouds && m->GetAccumulatedFrames() < this->StillFrames))
  {
    this->Interactor->Render();
  }
}

Viewer::~Viewer()
{
  this->Style->RemoveObserver(this->Callback);
  this->Interactor->RemoveObserver(this->Callback);
  this->TheScene.GetRenderer()->RemoveObserver(this->Callback);
  this->TheScene.GetRenderer()->RemoveActor2D(this->Status);
}

vtkRenderWindowInteractor* Viewer::GetInteractor() const
{
  return this->Interactor;
}

vtkMiniBayFlightStyle* Viewer::GetStyle() const
{
  return this->Style;
}

void Viewer::SetTime(double t)
{
  this->Time = t;
  this->TheScene.SetTime(t);
  // Trains and the cloud grid moved: the still average starts again.
  if (vtkMiniBayCloudMapper* m = this->CloudMapper())
  {
    m->ResetAccumulation();
  }
}

void Viewer::Start()
{
  this->Interactor->Render();
  this->Interactor->CreateRepeatingTimer(30);
  this->LastTick = vtkTimerLog::GetUniversalTime();
  this->Interactor->Start();
}

void Viewer::PlayEvents(const std::string& events)
{
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(this->Interactor);
  recorder->ReadFromInputStringOn();
  recorder->SetInputString(events.c_str());
  recorder->Play();
  recorder->Off();
}

void Viewer::Tick(double wallSeconds)
{
  if (!this->Playing)
  {
    return;
  }
  this->MarkMoving(false);
  this->SetTime(this->Time + this->Rate * std::min(wallSeconds, 0.25));
  this->Interactor->Render();
}

void Viewer::OnEvent(vtkObject*, unsigned long event, void* client, void* call)
{
  auto* self = static_cast<Viewer*>(client);
  try
  {
    switch (event)
    {
      case vtkMiniBayFlightStyle::KeyEvent:
        self->Key(*static_cast<char*>(call));
        break;
      case vtkMiniBayFlightStyle::HoverEvent:
      {
        const int* pos = self->Interactor->GetEventPosition();
        std::string description;
        self->IdAt(pos[0], pos[1], &description);
        if (description != self->HoverText)
        {
          self->HoverText = description;
          self->Interactor->Render();
        }
        break;
      }
      case vtkCommand::PickEvent:
      {
        const int* xy = static_cast<int*>(call);
        self->Pick(xy[0], xy[1]);
        break;
      }
      case vtkCommand::TimerEvent:
      {
        const double now = vtkTimerLog::GetUniversalTime();
        const double dt = self->LastTick < 0 ? 0.0 : now - self->LastTick;
        self->LastTick = now;
        self->Tick(dt);
        self->Idle(now);
        break;
      }
      case vtkCommand::StartInteractionEvent:
        self->MarkMoving(false); // a press may be a click (a pick wants the full scene)
        break;
      case vtkCommand::InteractionEvent:
        self->MarkMoving(true);
        break;
      case vtkCommand::EndInteractionEvent:
        self->LastMove = self->LastCameraMove = vtkTimerLog::GetUniversalTime();
        break;
      case vtkCommand::StartEvent:
        self->UpdateStatus();
        break;
      case vtkCommand::EndEvent:
        self->Frames.AddFrame(std::chrono::duration<double>(
          std::chrono::steady_clock::now().time_since_epoch()).count());
        break;
      default:
        break;
    }
  }
  catch (const std::exception& e)
  {
    // A failure inside the event loop (e.g. a clock outside a train's data)
    // is shown, not fatal.
    self->Message = e.what();
    std::cerr << "minibay: error: " << e.what() << "\n";
  }
}

void Viewer::Key(char key)
{
  if ((key >= '0' && key <= '9') || (key == ':' && !this->TimeEntry.empty()))
  {
    this->TimeEntry += key;
    this->Interactor->Render();
    return;
  }
  if (!this->TimeEntry.empty())
  {
    if (key == '\r' || key == '\n')
    {
      this->JumpToEntry();
    }
    else if (key == '\b' || key == 127)
    {
      this->TimeEntry.pop_back();
    }
    else if (key == 27)
    {
      this->TimeEntry.clear();
    }
    this->Interactor->Render();
    return;
  }
  switch (key)
  {
    case ' ':
      this->Playing = !this->Playing;
      this->LastTick = vtkTimerLog::GetUniversalTime();
      break;
    case '+':
    case '=':
      this->Rate = std::min(this->Rate * 2.0, 4096.0);
      break;
    case '-':
    case '_':
      this->Rate = std::max(this->Rate / 2.0, 1.0 / 64.0);
      break;
    case '.':
      this->SetTime(this->Time + this->Rate);
      break;
    case ',':
      this->SetTime(this->Time - this->Rate);
      break;
    case 'n':
    case 'N':
      if (auto* m = this->PickedActor ? vtkMiniBayStylizedMapper::SafeDownCast(
                                          this->PickedActor->GetMapper())
                                      : nullptr)
      {
        this->CycleStyle(m, key == 'n' ? 1 : -1);
      }
      else
      {
        this->Message = this->PickedActor ? "this object keeps its style (instanced)"
                                          : "click an object first";
      }
      break;
    case 'm':
    case 'M':
      this->CycleAll(key == 'm' ? 1 : -1);
      break;
    case 'c':
    case 'C':
      this->ShowCloudsVisible(!this->CloudsVisible);
      break;
    case 'p':
    case 'P':
      this->Screenshot();
      return; // Screenshot() renders
    case 'h':
    case 'H':
      std::cout << "minibay view: drag orbit, shift/middle drag pan, wheel/right drag dolly, "
                   "W/A/S/D/Q/E fly, R reset, space play/pause, +/- rate, ./, step, "
                   "HH:MM Enter jump, click pick, n/N picked style, m/M all styles, "
                   "C clouds, P screenshot, Esc quit\n";
      return;
    case 27:
      this->Interactor->TerminateApp();
      return;
    default:
      return;
  }
  this->Interactor->Render();
}

void Viewer::JumpToEntry()
{
  double seconds = 0.0;
  if (ParseClock(this->TimeEntry, seconds))
  {
    // The same clock time on the scene's day (scene time counts from midnight).
    const double day = std::floor(this->Time / 86400.0) * 86400.0;
    this->SetTime(day + seconds);
    this->Message.clear();
  }
  else
  {
    this->Message = "clock time '" + this->TimeEntry + "' not understood (HH:MM[:SS])";
  }
  this->TimeEntry.clear();
}

std::string Viewer::IdAt(int x, int y, std::string* description)
{
  vtkRenderer* ren = this->TheScene.GetRenderer();
  vtkNew<vtkWorldPointPicker> picker;
  picker->Pick(x, y, 0.0, ren);
  // Nothing drawn there: the depth is the far plane.
  if (ren->GetZ(x, y) >= 0.999999)
  {
    if (description)
    {
      *description = "";
    }
    return "";
  }
  double p[3];
  picker->GetPickPosition(p);
  vtkMiniBaySceneCatalog* catalog = this->TheScene.GetContext().Catalog;
  vtkNew<vtkStringArray> ids;
  catalog->GetIds(ids);
  double eye[3];
  ren->GetActiveCamera()->GetPosition(eye);
  // A tolerance that grows with distance (depth-buffer precision, a train's length).
  const double tolerance = std::max(10.0, 0.02 * std::sqrt(vtkMath::Distance2BetweenPoints(eye, p)));
  std::string best;
  double bestDistance = tolerance, bestBounds[6] = { 0, 0, 0, 0, 0, 0 };
  for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
  {
    const std::string id = ids->GetValue(i);
    if (id == minibay::TerrainSection::TerrainId)
    {
      continue;
    }
    vtkAlgorithmOutput* port = catalog->GetOutputPort(id);
    if (!port || !port->GetProducer())
    {
      continue;
    }
    vtkAlgorithm* producer = port->GetProducer();
    producer->Update(port->GetIndex());
    vtkDataObject* data = producer->GetOutputDataObject(port->GetIndex());
    double b[6];
    if (auto* ds = vtkDataSet::SafeDownCast(data))
    {
      ds->GetBounds(b);
    }
    else if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
    {
      cds->GetBounds(b);
    }
    else
    {
      continue;
    }
    const double d = BoxDistance(b, p);
    if (d <= bestDistance)
    {
      bestDistance = d;
      best = id;
      std::copy(b, b + 6, bestBounds);
    }
  }
  char buf[128];
  if (!best.empty())
  {
    if (description)
    {
      std::snprintf(buf, sizeof(buf), "%s (%.0f m tall)", best.c_str(),
        bestBounds[5] - bestBounds[4]);
      *description = buf;
    }
    return best;
  }
  const std::string ground = catalog->HasEntry(minibay::TerrainSection::TerrainId) ? "terrain" : "";
  if (description)
  {
    std::snprintf(buf, sizeof(buf), "%s %.0f m", ground.empty() ? "ground" : "terrain", p[2]);
    *description = buf;
  }
  return ground;
}

void Viewer::Pick(int x, int y)
{
  vtkRenderer* ren = this->TheScene.GetRenderer();
  if (this->TheScene.GetInteracting())
  {
    // Pick the full scene's actors, not their stand-ins.
    this->TheScene.SetInteracting(false);
    this->Style->ResetClippingRange();
    this->Interactor->Render();
  }
  vtkNew<vtkPropPicker> picker;
  this->PickedActor = nullptr;
  this->PickedId.clear();
  if (picker->Pick(x, y, 0.0, ren))
  {
    this->PickedActor = picker->GetActor();
  }
  this->PickedId = this->IdAt(x, y);
  this->Message.clear();
  this->Interactor->Render();
}

std::string Viewer::GetPickedStyle() const
{
  auto* m = this->PickedActor ? vtkMiniBayStylizedMapper::SafeDownCast(this->PickedActor->GetMapper())
                              : nullptr;
  return m ? vtkMiniBayStylizedShading::GetStyleName(m->GetStyle()) : "";
}

void Viewer::CycleStyle(vtkMiniBayStylizedMapper* mapper, int step)
{
  mapper->SetStyle(NextStyle(mapper->GetStyle(), step));
  const char* name = vtkMiniBayStylizedShading::GetStyleName(mapper->GetStyle());
  if (mapper == (this->PickedActor ? this->PickedActor->GetMapper() : nullptr) &&
    !this->PickedId.empty())
  {
    this->TheScene.GetContext().Catalog->SetShading(this->PickedId, name);
  }
}

void Viewer::CycleAll(int step)
{
  // Every stylable object takes the next style after the first one's, so that they agree.
  vtkActorCollection* actors = this->TheScene.GetRenderer()->GetActors();
  int target = -1;
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor())
  {
    if (auto* m = vtkMiniBayStylizedMapper::SafeDownCast(a->GetMapper()))
    {
      if (target < 0)
      {
        target = NextStyle(m->GetStyle(), step);
      }
      m->SetStyle(target);
    }
  }
  if (target >= 0)
  {
    vtkMiniBaySceneCatalog* catalog = this->TheScene.GetContext().Catalog;
    vtkNew<vtkStringArray> ids;
    catalog->GetIds(ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
    {
      catalog->SetShading(ids->GetValue(i), vtkMiniBayStylizedShading::GetStyleName(target));
    }
  }
}

void Viewer::ShowCloudsVisible(bool visible)
{
  this->CloudsVisible = visible;
  if (auto* clouds = this->TheScene.FindSection<CloudsSection>())
  {
    if (vtkVolume* v = clouds->GetVolume())
    {
      v->SetVisibility(visible);
    }
  }
  this->TheScene.GetContext().Atmosphere->SetCloudShadows(visible && this->CloudShadows);
}

void Viewer::Screenshot()
{
  const std::string name =
    NumberedFileName(this->ScreenshotPattern, static_cast<int>(this->Screenshots.size()));
  try
  {
    // A still, full-quality frame (today's).
    this->SetCloudReduction(1);
    if (this->TheScene.GetInteracting())
    {
      this->TheScene.SetInteracting(false);
      this->Style->ResetClippingRange();
    }
    // A still frame waits for every tile of the view, as `minibay render` does.
    vtkMiniBayWorld* world = this->World();
    if (world)
    {
      world->SetWaitForTiles(true);
      world->Update(this->TheScene.GetRenderer());
      this->Style->ResetClippingRange(); // for the tiles just shown
    }
    this->Interactor->Render();
    if (world)
    {
      world->SetWaitForTiles(false);
    }
    WriteWindowPNG(this->TheScene.GetRenderWindow(), name);
    this->Screenshots.push_back(name);
    this->Message = "saved " + name;
    std::cerr << "minibay: wrote " << name << "\n";
  }
  catch (const std::exception& e)
  {
    this->Message = e.what();
    std::cerr << "minibay: error: " << e.what() << "\n";
  }
}

std::string Viewer::GetStatusText() const
{
  std::ostringstream s;
  s << Clock(this->Time) << (this->Playing ? " >" : " ||") << " x" << this->Rate;
  if (!this->TimeEntry.empty())
  {
    s << "  go to " << this->TimeEntry << "_";
  }
  s << "  |  " << (this->HoverText.empty() ? std::string("-") : this->HoverText);
  if (!this->PickedId.empty() || this->PickedActor)
  {
    s << "  |  picked " << (this->PickedId.empty() ? std::string("object") : this->PickedId);
    const std::string style = this->GetPickedStyle();
    if (!style.empty())
    {
      s << " [" << style << "]";
    }
  }
  char fps[32];
  std::snprintf(fps, sizeof(fps), "%.1f fps", this->Frames.GetRate());
  s << "  |  " << fps;
  if (vtkMiniBayWorld* world = this->World())
  {
    char tiles[96];
    std::snprintf(tiles, sizeof(tiles), "tiles %d drawn / %d queued, %.0f MiB",
      world->GetNumberOfDrawnTiles(), world->GetNumberOfQueuedTiles(), world->GetCacheMiB());
    s << "  |  " << tiles;
  }
  if (!this->CloudsVisible)
  {
    s << "  |  clouds off";
  }
  if (!this->Message.empty())
  {
    s << "  |  " << this->Message;
  }
  return s.str();
}

void Viewer::UpdateStatus()
{
  this->Status->SetInput(this->GetStatusText().c_str());
}
}
