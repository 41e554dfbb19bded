// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTerrainSection.h"

#include <vtkMiniBayFrame.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkMiniBayTerrainLOD.h>
#include <vtkMiniBayTerrainSource.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>

namespace minibay
{
namespace
{
// Diffuse weight of the terrain and the water (ambient 1, scaled by the sun's ambient).
constexpr double TerrainDiffuse = 0.72;
}

void TerrainSection::SetInteracting(SceneContext& ctx, bool interacting)
{
  if (!this->Actor)
  {
    return;
  }
  if (interacting && !this->CoarseActor)
  {
    // Built at the first interaction from the catalog's (possibly map-painted) terrain.
    this->Actor->GetMapper()->Update();
    vtkPolyData* full = vtkPolyData::SafeDownCast(this->Actor->GetMapper()->GetInput());
    if (!full || full->GetNumberOfPolys() <= 2 * this->InteractiveTriangles)
    {
      return; // already small: drawn as it is
    }
    vtkNew<vtkMiniBayTerrainLOD> coarse;
    coarse->SetInputData(full);
    coarse->SetTargetTriangleCount(this->InteractiveTriangles);
    coarse->Update();
    vtkNew<vtkPolyData> stand;
    stand->ShallowCopy(coarse->GetOutput());
    this->CoarseActor = MakeStandInActor(this->Actor, stand, ctx.Renderer);
  }
  if (this->CoarseActor)
  {
    this->CoarseActor->SetVisibility(interacting);
    this->Actor->SetVisibility(!interacting);
  }
}

const char* const TerrainSection::TerrainId = "terrain";

const char* TerrainSection::QuadHint()
{
  return "get the USGS 7.5-minute DEMs 'SAN FRANCISCO NORTH, CA' (sf_north.dem) and "
         "'SAN FRANCISCO SOUTH, CA' (sf_south.dem), then give their folder as the DEM folder or "
         "set MINIBAY_DEM_DIR";
}

void TerrainSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "terrain";
  this->File = reader.GetFile();
  reader.CheckKeys(v, key, { "dems", "triangles", "seaLevel", "waterPlane", "waterExtent",
                             "specular", "style" });
  if (v.contains("dems"))
  {
    const auto& dems = v.at("dems");
    if (!dems.is_array() || dems.empty())
    {
      reader.Fail("terrain.dems", "expected a non-empty array of DEM file names");
    }
    this->Dems.clear();
    for (size_t i = 0; i < dems.size(); ++i)
    {
      if (!dems[i].is_string() || dems[i].get<std::string>().empty())
      {
        reader.Fail(JsonReader::Index("terrain.dems", i), "expected a file name");
      }
      this->Dems.push_back(dems[i].get<std::string>());
    }
  }
  // The terrain source's parameters (MiniBayTerrainParameters.h): key, default, range.
  namespace P = TerrainSourceParameters;
  this->Triangles = static_cast<long long>(
    reader.Number(v, key, P::TargetTriangleCount, P::TargetTriangleCount.Default));
  this->SeaLevel = reader.Number(v, key, P::SeaLevel, P::SeaLevel.Default);
  this->WaterPlane = reader.Bool(v, "waterPlane", key, true);
  this->WaterExtent = reader.Number(v, "waterExtent", key, this->WaterExtent, 1.0, 1e7);
  this->Specular = reader.Number(v, "specular", key, 0.0, 0.0, 1.0);
  this->Style = ParseOptionalStyle(v, "style", key, reader);
}

void TerrainSection::Build(SceneContext& ctx)
{
  if (ctx.HasWorld)
  {
    return; // the world draws the terrain (and the two sections together fail at load)
  }
  const std::vector<std::string> found = this->FindDems(ctx);
  if (!found.empty() && found.size() == this->Dems.size()) // none missing
  {
    this->BuildTerrain(ctx, found);
  }
  if (this->WaterPlane)
  {
    this->BuildWater(ctx);
  }
}

std::vector<std::string> TerrainSection::FindDems(SceneContext& ctx) const
{
  std::vector<std::string> found, missing;
  for (const std::string& name : this->Dems)
  {
    std::string path = name;
    if (!vtksys::SystemTools::FileIsFullPath(path))
    {
      path = ctx.DemDir + "/" + name;
    }
    if (vtksys::SystemTools::FileExists(path, true))
    {
      found.push_back(path);
    }
    else
    {
      missing.push_back(path);
    }
  }
  for (const std::string& m : missing)
  {
    ctx.Warnings.push_back("terrain: DEM not found: " + m + " (looked in " + ctx.DemDir +
      "); " + QuadHint() + ". Rendering the rest of the scene.");
  }
  return found;
}

void TerrainSection::BuildTerrain(SceneContext& ctx, const std::vector<std::string>& found)
{
  this->Source = vtkSmartPointer<vtkMiniBayTerrainSource>::New();
  for (const std::string& f : found)
  {
    this->Source->AddFileName(f.c_str());
  }
  this->Source->SetOrigin(ctx.Frame->GetOrigin());
  this->Source->SetTargetTriangleCount(this->Triangles);
  this->Source->SetSeaLevel(this->SeaLevel);
  UpdateOrThrow(this->Source, this->File + ": terrain");
  vtkPolyData* mesh = this->Source->GetOutput(); // with its TerrainColors

  // The terrain is the catalog entry "terrain" (already in the scene frame:
  // Z-up axes at the frame's origin, an identity placement); it is drawn
  // from the entry's output, so updating the entry updates the drawing.
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  catalog->SetOrigin(ctx.Frame->GetOrigin());
  if (!catalog->AddEntry(TerrainId, mesh))
  {
    throw SceneError(this->File + ": terrain: the id '" + std::string(TerrainId) +
      "' is already used in the scene catalog");
  }
  const double* origin = ctx.Frame->GetOrigin();
  catalog->SetModelAxes(TerrainId, vtkMiniBayModelPlacement::Z_UP);
  catalog->SetPosition(TerrainId, origin[0], origin[1], 0.0);
  catalog->SetShading(TerrainId, ResolveStyle(this->Style, ctx).Name);
  UpdateOrThrow(catalog->GetPlacement(TerrainId), this->File + ": terrain");

  vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(this->Style, ctx);
  mapper->SetInputConnection(catalog->GetOutputPort(TerrainId));
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("TerrainColors");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  this->Actor = vtkSmartPointer<vtkActor>::New();
  this->Actor->SetMapper(mapper);
  this->Actor->GetProperty()->SetAmbient(1.0);
  this->Actor->GetProperty()->SetDiffuse(TerrainDiffuse);
  this->Actor->GetProperty()->SetSpecular(this->Specular);
  ctx.Renderer->AddActor(this->Actor);

  // The ground lookup of the labels and the viewer's clearance: the probe
  // of the catalog entry, which the filters that clamp to the ground share
  // through their terrain ports.
  this->Probe = TerrainProbe::For(
    vtkPolyData::SafeDownCast(catalog->GetPlacement(TerrainId)->GetOutputDataObject(0)));
  std::shared_ptr<const TerrainProbe> probe = this->Probe;
  ctx.TerrainHeight = [probe](double x, double y, double& z) {
    return probe && probe->Height(x, y, z);
  };
}

void TerrainSection::BuildWater(SceneContext& ctx)
{
  // The sea beyond the DEMs, a hair below sea level so the coast wins.
  double lla[3] = { ctx.Frame->GetOrigin()[0], ctx.Frame->GetOrigin()[1], this->SeaLevel - 0.5 };
  double c[3];
  ctx.Frame->GeographicToScene(lla, c);
  const double h = this->WaterExtent / 2.0;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(c[0] - h, c[1] - h, c[2]);
  plane->SetPoint1(c[0] + h, c[1] - h, c[2]);
  plane->SetPoint2(c[0] - h, c[1] + h, c[2]);
  vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(std::nullopt, ctx);
  mapper->SetInputConnection(plane->GetOutputPort());
  this->Water = vtkSmartPointer<vtkActor>::New();
  this->Water->SetMapper(mapper);
  double water[3];
  vtkMiniBayTerrainSource::GetWaterColor(water);
  this->Water->GetProperty()->SetColor(water);
  // Same lighting as the terrain's own water posts, so the coast has no seam.
  this->Water->GetProperty()->SetAmbient(1.0);
  this->Water->GetProperty()->SetDiffuse(TerrainDiffuse);
  ctx.Renderer->AddActor(this->Water);
}
}
