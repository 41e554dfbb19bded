// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayWorldSource.h"

#include "MiniBayElevationModel.h"
#include "MiniBayTileKey.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayWorld.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMiniBayWorldSource);

namespace
{
const char* const BlockNames[vtkMiniBayWorld::NumberOfLayers] = { "Ground", "Buildings", "Roads" };

/// Keeps the world's own error lines quiet: the source reports them, once.
void SwallowError(vtkObject*, unsigned long, void*, void*) {}
}

struct vtkMiniBayWorldSource::Internals
{
  std::vector<std::string> TerrainFiles;
  vtkSmartPointer<vtkMiniBayWorld> World;
  /// The data properties the world was opened with (empty: not open).
  std::string OpenedWith;
  /// One property per layer: a shown actor's layer is the one of its property.
  vtkNew<vtkProperty> LayerProperties[vtkMiniBayWorld::NumberOfLayers];
  /// The view: a renderer in a window that is never drawn (it only gives the renderer its size).
  vtkSmartPointer<vtkRenderWindow> Window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkNew<vtkRenderer> Renderer;
  int Selected = 0;
  int Drawn = 0;
  int Deepest = -1;
  double CacheMiB = 0.0;
};

//------------------------------------------------------------------------------
vtkMiniBayWorldSource::vtkMiniBayWorldSource()
  : Impl(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->SetNumberOfInputPorts(0);
  if (this->Impl->Window)
  {
    this->Impl->Window->SetOffScreenRendering(1);
    this->Impl->Window->AddRenderer(this->Impl->Renderer);
  }
}

//------------------------------------------------------------------------------
vtkMiniBayWorldSource::~vtkMiniBayWorldSource()
{
  this->Impl->World = nullptr; // its actors leave the renderer before the window goes
  if (this->Impl->Window)
  {
    this->Impl->Window->RemoveRenderer(this->Impl->Renderer);
  }
  this->SetTileFolder(nullptr);
  this->SetLandFile(nullptr);
}

//------------------------------------------------------------------------------
void vtkMiniBayWorldSource::AddTerrainFile(const char* fileName)
{
  if (fileName)
  {
    this->Impl->TerrainFiles.emplace_back(fileName);
    this->Modified();
  }
}

void vtkMiniBayWorldSource::RemoveAllTerrainFiles()
{
  if (!this->Impl->TerrainFiles.empty())
  {
    this->Impl->TerrainFiles.clear();
    this->Modified();
  }
}

int vtkMiniBayWorldSource::GetNumberOfTerrainFiles() const
{
  return static_cast<int>(this->Impl->TerrainFiles.size());
}

const char* vtkMiniBayWorldSource::GetTerrainFile(int i) const
{
  return i >= 0 && i < this->GetNumberOfTerrainFiles() ? this->Impl->TerrainFiles[i].c_str()
                                                       : nullptr;
}

//------------------------------------------------------------------------------
int vtkMiniBayWorldSource::GetNumberOfSelectedTiles() const
{
  return this->Impl->Selected;
}

int vtkMiniBayWorldSource::GetNumberOfDrawnTiles() const
{
  return this->Impl->Drawn;
}

int vtkMiniBayWorldSource::GetDeepestDrawnZoom() const
{
  return this->Impl->Deepest;
}

double vtkMiniBayWorldSource::GetCacheMiB() const
{
  return this->Impl->CacheMiB;
}

//------------------------------------------------------------------------------
bool vtkMiniBayWorldSource::Fail(const std::string& message)
{
  this->ErrorMessage = message;
  vtkErrorMacro(<< message);
  return false;
}

//------------------------------------------------------------------------------
bool vtkMiniBayWorldSource::CheckView()
{
  if (this->ViewSize[0] < 1 || this->ViewSize[1] < 1)
  {
    return this->Fail("ViewSize: " + std::to_string(this->ViewSize[0]) + " x " +
      std::to_string(this->ViewSize[1]) + " is empty (both must be positive pixels)");
  }
  double direction[3];
  vtkMath::Subtract(this->CameraFocalPoint, this->CameraPosition, direction);
  const double distance = vtkMath::Normalize(direction);
  double up[3] = { this->CameraViewUp[0], this->CameraViewUp[1], this->CameraViewUp[2] };
  double across[3];
  vtkMath::Cross(direction, up, across);
  const bool finite = std::all_of(this->CameraPosition, this->CameraPosition + 3,
                        [](double v) { return vtkMath::IsFinite(v); }) &&
    std::all_of(this->CameraFocalPoint, this->CameraFocalPoint + 3,
      [](double v) { return vtkMath::IsFinite(v); });
  if (!finite || !(distance > 0.0))
  {
    return this->Fail("CameraPosition, CameraFocalPoint: the camera must look at a focal point away from it");
  }
  if (!(vtkMath::Norm(up) > 0.0) || !(vtkMath::Norm(across) > 1e-9 * vtkMath::Norm(up)))
  {
    return this->Fail("CameraViewUp: must be a direction not parallel to the view direction");
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkMiniBayWorldSource::DataSignature() const
{
  std::ostringstream s;
  s.precision(17);
  for (const std::string& file : this->Impl->TerrainFiles)
  {
    s << file << '\n';
  }
  s << '|' << (this->TileFolder ? this->TileFolder : "") << '|' << (this->LandFile ? this->LandFile : "")
    << '|' << this->Origin[0] << ' ' << this->Origin[1] << ' ' << this->Origin[2];
  for (double v : this->LonLatBox)
  {
    s << ' ' << v;
  }
  s << '|' << this->NumberOfThreads;
  return s.str();
}

//------------------------------------------------------------------------------
bool vtkMiniBayWorldSource::OpenWorld()
{
  Internals& impl = *this->Impl;
  const std::string signature = this->DataSignature();
  if (impl.World && impl.OpenedWith == signature)
  {
    return true;
  }
  impl.OpenedWith.clear();
  if (impl.TerrainFiles.empty())
  {
    return this->Fail("TerrainFiles: no terrain file (AddTerrainFile)");
  }
  impl.World = vtkSmartPointer<vtkMiniBayWorld>::New();
  vtkNew<vtkCallbackCommand> quiet;
  quiet->SetCallback(SwallowError);
  impl.World->AddObserver(vtkCommand::ErrorEvent, quiet);
  for (const std::string& file : impl.TerrainFiles)
  {
    impl.World->AddTerrainFile(file.c_str());
  }
  impl.World->SetTileFolder(this->TileFolder);
  impl.World->SetLandFile(this->LandFile);
  impl.World->SetOrigin(this->Origin);
  impl.World->SetLonLatBox(this->LonLatBox);
  impl.World->SetNumberOfThreads(this->NumberOfThreads);
  impl.World->SetMemoryBudget(this->MemoryBudget);
  impl.World->WaitForTilesOn();
  Internals* owner = &impl; // owns the world, so it outlives the factory
  impl.World->SetActorFactory([owner](int layer, vtkPolyData* data) {
    // The actors are never drawn: they carry a tile layer's data and its layer.
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    if (!mapper)
    {
      return vtkSmartPointer<vtkActor>();
    }
    mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetProperty(owner->LayerProperties[layer]);
    return actor;
  });
  std::string error;
  if (!impl.World->Initialize(&error))
  {
    impl.World = nullptr;
    return this->Fail("TerrainFiles: " + error);
  }
  impl.OpenedWith = signature;
  return true;
}

//------------------------------------------------------------------------------
int vtkMiniBayWorldSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  if (!output || !this->CheckView() || !this->OpenWorld())
  {
    return 0;
  }
  if (!this->Impl->Window)
  {
    this->Fail("no render window class (VTK::RenderingOpenGL2 not loaded): the view has no size");
    return 0;
  }
  Internals& impl = *this->Impl;
  vtkCamera* camera = impl.Renderer->GetActiveCamera();
  camera->SetPosition(this->CameraPosition);
  camera->SetFocalPoint(this->CameraFocalPoint);
  camera->SetViewUp(this->CameraViewUp);
  camera->SetViewAngle(this->ViewAngle);
  camera->OrthogonalizeViewUp();
  impl.Window->SetSize(this->ViewSize[0], this->ViewSize[1]);
  impl.World->SetMaxScreenError(this->MaxScreenError);
  impl.World->SetMemoryBudget(this->MemoryBudget);
  impl.World->Update(impl.Renderer);
  for (const std::string& w : impl.World->TakeWarnings())
  {
    vtkWarningMacro(<< w);
  }

  vtkNew<vtkPropCollection> shown;
  impl.World->GetShownActors(shown);
  vtkNew<vtkAppendPolyData> merged[vtkMiniBayWorld::NumberOfLayers];
  int count[vtkMiniBayWorld::NumberOfLayers] = { 0, 0, 0 };
  shown->InitTraversal();
  while (vtkProp* prop = shown->GetNextProp())
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    auto* data = actor && actor->GetMapper()
      ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0))
      : nullptr;
    for (int layer = 0; data && layer < vtkMiniBayWorld::NumberOfLayers; ++layer)
    {
      if (actor->GetProperty() == impl.LayerProperties[layer] && data->GetNumberOfCells() > 0)
      {
        merged[layer]->AddInputData(data);
        ++count[layer];
      }
    }
  }
  output->SetNumberOfBlocks(vtkMiniBayWorld::NumberOfLayers);
  for (int layer = 0; layer < vtkMiniBayWorld::NumberOfLayers; ++layer)
  {
    vtkNew<vtkPolyData> block;
    if (count[layer] > 0)
    {
      merged[layer]->Update();
      block->ShallowCopy(merged[layer]->GetOutput());
    }
    vtkMiniBayFrame::StampFieldData(block, this->Origin);
    if (layer == vtkMiniBayWorld::GroundLayer)
    {
      // Ground-clamping filters fed this block clamp to the full-detail terrain.
      minibay::ElevationModel::StampFieldData(block, impl.World->GetElevationModel());
    }
    output->SetBlock(layer, block);
    output->GetMetaData(static_cast<unsigned int>(layer))->Set(vtkCompositeDataSet::NAME(), BlockNames[layer]);
  }

  impl.Selected = impl.World->GetNumberOfSelectedTiles();
  impl.Drawn = impl.World->GetNumberOfDrawnTiles();
  impl.Deepest = -1;
  for (const minibay::TileKey& key : impl.World->GetDrawnTiles())
  {
    impl.Deepest = std::max(impl.Deepest, key.Z);
  }
  impl.CacheMiB = impl.World->GetCacheMiB();
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayWorldSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TerrainFiles: " << this->Impl->TerrainFiles.size() << "\n";
  for (const std::string& file : this->Impl->TerrainFiles)
  {
    os << indent.GetNextIndent() << file << "\n";
  }
  os << indent << "TileFolder: " << (this->TileFolder ? this->TileFolder : "(none)") << "\n";
  os << indent << "LandFile: " << (this->LandFile ? this->LandFile : "(none)") << "\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", " << this->Origin[2]
     << ")\n";
  os << indent << "LonLatBox: (" << this->LonLatBox[0] << ", " << this->LonLatBox[1] << ", "
     << this->LonLatBox[2] << ", " << this->LonLatBox[3] << ")\n";
  os << indent << "MaxScreenError: " << this->MaxScreenError << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "CameraPosition: (" << this->CameraPosition[0] << ", " << this->CameraPosition[1]
     << ", " << this->CameraPosition[2] << ")\n";
  os << indent << "CameraFocalPoint: (" << this->CameraFocalPoint[0] << ", "
     << this->CameraFocalPoint[1] << ", " << this->CameraFocalPoint[2] << ")\n";
  os << indent << "CameraViewUp: (" << this->CameraViewUp[0] << ", " << this->CameraViewUp[1]
     << ", " << this->CameraViewUp[2] << ")\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "ViewSize: " << this->ViewSize[0] << " x " << this->ViewSize[1] << "\n";
  os << indent << "DrawnTiles: " << this->Impl->Drawn << " (deepest zoom " << this->Impl->Deepest
     << ")\n";
}
