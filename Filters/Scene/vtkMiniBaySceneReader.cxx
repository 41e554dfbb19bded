// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBaySceneReader.h"

#include "MiniBayJson.h"
#include "MiniBayScene.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkAlgorithm.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCoordinate.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTypes.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMiniBayAtmosphere.h"
#include "vtkMiniBayBuildingsLOD.h"
#include "vtkMiniBayCloudMapper.h"
#include "vtkMiniBayCloudShadowMap.h"
#include "vtkMiniBayLabels.h"
#include "vtkMiniBayStylizedMapper.h"
#include "vtkMiniBayStylizedShading.h"
#include "vtkMiniBaySun.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtksys/SystemTools.hxx"

#include <MiniBayInputFile.h>
#include <cmath>
#include <fstream>
#include <limits>
#include <iterator>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkMiniBaySceneReader);

/// One built scene, shared by every reader of the same file and DEM folder.
struct vtkMiniBaySceneReader::Shared
{
  minibay::Scene Scene;
  std::string Description;
  double Time = std::numeric_limits<double>::quiet_NaN();
  /// Each object's data at Time, by object id (computed once per time; see Data()).
  std::map<std::string, vtkSmartPointer<vtkDataObject>> Built;
  int Builds = 0;

  /// Move the scene to time t (a new time forgets the built data).
  void SetTime(double t)
  {
    if (!(t == this->Time))
    {
      this->Scene.SetTime(t);
      this->Time = t;
      this->Built.clear();
    }
  }
  /// The data of an object at the current time (null: it has none), computed on first use.
  vtkDataObject* Data(const minibay::Scene::Object& object);
};

namespace
{
using json = nlohmann::json;

std::map<std::string, std::weak_ptr<vtkMiniBaySceneReader::Shared>>& SceneCache()
{
  static std::map<std::string, std::weak_ptr<vtkMiniBaySceneReader::Shared>> cache;
  return cache;
}

json Vec(const double* v, int n)
{
  json a = json::array();
  for (int i = 0; i < n; ++i)
  {
    a.push_back(v[i]);
  }
  return a;
}

/// A MiniBay style as the scene file writes it: a name and its parameters.
json DescribeStyle(vtkMapper* mapper)
{
  json style;
  auto* stylized = vtkMiniBayStylizedMapper::SafeDownCast(mapper);
  vtkMiniBayStylizedShading* s = stylized ? stylized->GetShading() : nullptr;
  if (!s)
  {
    style["name"] = "stock";
    return style;
  }
  style["name"] = vtkMiniBayStylizedShading::GetStyleName(s->GetStyle());
  style["celThresholds"] = Vec(s->GetCelThresholds(), 3);
  style["celFactors"] = Vec(s->GetCelFactors(), 4);
  style["edgeThreshold"] = s->GetEdgeThreshold();
  style["edgeWidth"] = s->GetEdgeWidth();
  style["edgeColor"] = Vec(s->GetEdgeColor(), 3);
  style["outlineRange"] = Vec(s->GetOutlineRange(), 2);
  style["outlineColor"] = Vec(s->GetOutlineColor(), 3);
  style["pixelSize"] = s->GetPixelSize();
  return style;
}

/// Material and coloring of a surface actor.
json DescribeSurface(vtkActor* actor, vtkDataObject* data)
{
  json d;
  vtkProperty* p = actor->GetProperty();
  json prop;
  prop["color"] = Vec(p->GetDiffuseColor(), 3);
  prop["ambientColor"] = Vec(p->GetAmbientColor(), 3);
  prop["specularColor"] = Vec(p->GetSpecularColor(), 3);
  prop["ambient"] = p->GetAmbient();
  prop["diffuse"] = p->GetDiffuse();
  prop["specular"] = p->GetSpecular();
  prop["specularPower"] = p->GetSpecularPower();
  prop["opacity"] = p->GetOpacity();
  prop["lighting"] = p->GetLighting();
  prop["representation"] = p->GetRepresentation() == VTK_POINTS
    ? "points"
    : (p->GetRepresentation() == VTK_WIREFRAME ? "wireframe" : "surface");
  prop["lineWidth"] = p->GetLineWidth();
  prop["pointSize"] = p->GetPointSize();
  prop["renderLinesAsTubes"] = p->GetRenderLinesAsTubes();
  prop["interpolation"] = p->GetInterpolation() == VTK_FLAT ? "flat" : "gouraud";
  prop["backfaceCulling"] = p->GetBackfaceCulling();
  vtkMapper* mapper = actor->GetMapper();
  double offset[2] = { 0.0, 0.0 };
  if (mapper->GetResolveCoincidentTopology() == VTK_RESOLVE_POLYGON_OFFSET)
  {
    mapper->GetRelativeCoincidentTopologyPolygonOffsetParameters(offset[0], offset[1]);
  }
  prop["coincidentOffset"] = Vec(offset, 2);
  d["property"] = prop;

  d["style"] = DescribeStyle(mapper);
  json coloring = nullptr;
  auto* ds = vtkDataSet::SafeDownCast(data);
  if (mapper->GetScalarVisibility() && ds)
  {
    std::string name;
    std::string association = "points";
    const int mode = mapper->GetScalarMode();
    if (mode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA || mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA)
    {
      name = mapper->GetArrayName() ? mapper->GetArrayName() : "";
      association = mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA ? "cells" : "points";
    }
    else if (vtkDataArray* s = ds->GetPointData()->GetScalars())
    {
      name = s->GetName() ? s->GetName() : "";
    }
    else if (vtkDataArray* c = ds->GetCellData()->GetScalars())
    {
      name = c->GetName() ? c->GetName() : "";
      association = "cells";
    }
    vtkDataArray* array = association == "cells" ? ds->GetCellData()->GetArray(name.c_str())
                                                  : ds->GetPointData()->GetArray(name.c_str());
    if (!name.empty() && array)
    {
      // Direct colors: unsigned char arrays unless the mapper maps every scalar.
      const bool direct = mapper->GetColorMode() == VTK_COLOR_MODE_DIRECT_SCALARS ||
        (mapper->GetColorMode() == VTK_COLOR_MODE_DEFAULT && array->GetDataType() == VTK_UNSIGNED_CHAR);
      coloring = { { "array", name }, { "association", association }, { "mapScalars", !direct } };
    }
  }
  d["coloring"] = coloring;
  return d;
}

json DescribeCloud(vtkMiniBayCloudMapper* m, vtkMiniBayAtmosphere* air)
{
  json c;
  c["densityArray"] = m->GetDensityArrayName() ? m->GetDensityArrayName() : "";
  c["stepFraction"] = m->GetStepFraction();
  c["steps"] = m->GetSteps();
  c["maximumNumberOfSteps"] = m->GetMaximumNumberOfSteps();
  c["opacityThreshold"] = m->GetOpacityThreshold();
  c["boundsShape"] = m->GetBoundsShape() == vtkMiniBayCloudMapper::Box ? "box" : "sphere";
  c["extinction"] = m->GetExtinction();
  c["useOpacityPerVoxel"] = m->GetUseOpacityPerVoxel();
  c["opacityPerVoxel"] = m->GetOpacityPerVoxel();
  c["referenceLength"] = m->GetReferenceLength();
  c["color"] = Vec(m->GetCloudColor(), 3);
  c["skyColor"] = Vec(m->GetSkyColor(), 3);
  c["ambient"] = m->GetAmbient();
  c["lightingMode"] =
    m->GetLightingMode() == vtkMiniBayCloudMapper::PhysicallyBased ? "physically-based" : "density-drop";
  c["lightSteps"] = m->GetLightSteps();
  c["dithering"] = m->GetDithering();
  c["castShadows"] = air ? air->GetCloudShadows() : false;
  c["shadowStrength"] = air ? air->GetShadowStrength() : 1.0;
  c["shadowResolution"] = air && air->GetShadowMap() ? air->GetShadowMap()->GetResolution() : 0;
  return c;
}

/// How a vtkMiniBayLabels draws its text (the representation's settings).
json DescribeLabels(vtkMiniBayLabels* labels)
{
  vtkTextProperty* tp = labels->GetTextProperty();
  auto justification = [](int j) { return j == VTK_TEXT_LEFT ? "left" : j == VTK_TEXT_RIGHT ? "right" : "center"; };
  auto vertical = [](int j) { return j == VTK_TEXT_BOTTOM ? "bottom" : j == VTK_TEXT_TOP ? "top" : "center"; };
  return { { "mode", labels->GetMode() == vtkMiniBayLabels::Placed ? "placed" : "billboard" },
    { "labelArray", labels->GetLabelArrayName() },
    { "priorityArray", labels->GetPriorityArrayName() }, { "count", labels->GetNumberOfLabels() },
    { "declutterDistance", labels->GetDeclutterDistance() },
    { "screenDeclutter", labels->GetScreenDeclutter() },
    { "fontSize", tp->GetFontSize() }, { "color", Vec(tp->GetColor(), 3) },
    { "opacity", tp->GetOpacity() }, { "bold", tp->GetBold() != 0 },
    { "italic", tp->GetItalic() != 0 }, { "shadow", tp->GetShadow() != 0 },
    { "backgroundColor", Vec(tp->GetBackgroundColor(), 3) },
    { "backgroundOpacity", tp->GetBackgroundOpacity() },
    { "justification", justification(tp->GetJustification()) },
    { "verticalJustification", vertical(tp->GetVerticalJustification()) } };
}

/// A vtkGlyph3DMapper's instances as one polydata (quaternion or no orientation, no scaling).
vtkSmartPointer<vtkPolyData> ExpandGlyphs(vtkGlyph3DMapper* mapper)
{
  auto* points = vtkDataSet::SafeDownCast(mapper->GetInputDataObject(0, 0));
  auto* source = mapper->GetSource(0);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  if (!points || !source)
  {
    return result;
  }
  vtkDataArray* orientation = nullptr;
  if (mapper->GetOrient())
  {
    vtkInformation* array = mapper->GetInputArrayInformation(vtkGlyph3DMapper::ORIENTATION);
    if (array && array->Has(vtkDataObject::FIELD_NAME()))
    {
      orientation = points->GetPointData()->GetArray(array->Get(vtkDataObject::FIELD_NAME()));
    }
  }
  vtkDataArray* colors = nullptr;
  if (mapper->GetScalarVisibility() && mapper->GetArrayName())
  {
    colors = points->GetPointData()->GetArray(mapper->GetArrayName());
  }
  vtkNew<vtkAppendPolyData> append;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    vtkNew<vtkTransform> t;
    t->Translate(p);
    if (orientation && orientation->GetNumberOfComponents() == 4)
    {
      double q[4];
      orientation->GetTuple(i, q);
      double axis[3] = { q[1], q[2], q[3] };
      const double s = vtkMath::Normalize(axis);
      if (s > 0.0)
      {
        const double angle = vtkMath::DegreesFromRadians(2.0 * std::atan2(s, q[0]));
        t->RotateWXYZ(angle, axis);
      }
    }
    vtkNew<vtkTransformPolyDataFilter> tf;
    tf->SetInputData(source);
    tf->SetTransform(t);
    tf->Update();
    auto instance = vtkSmartPointer<vtkPolyData>::New();
    instance->ShallowCopy(tf->GetOutput());
    if (colors)
    {
      vtkNew<vtkUnsignedCharArray> c;
      c->SetName(colors->GetName());
      c->SetNumberOfComponents(colors->GetNumberOfComponents());
      c->SetNumberOfTuples(instance->GetNumberOfPoints());
      for (vtkIdType k = 0; k < instance->GetNumberOfPoints(); ++k)
      {
        c->SetTuple(k, i, colors);
      }
      instance->GetPointData()->AddArray(c);
    }
    append->AddInputData(instance);
  }
  if (points->GetNumberOfPoints() > 0)
  {
    append->Update();
    result->ShallowCopy(append->GetOutput());
  }
  return result;
}

/// The data an object draws, in the scene frame (its actor's matrix applied).
vtkSmartPointer<vtkDataObject> ObjectData(vtkProp* prop)
{
  if (auto* labels = vtkMiniBayLabels::SafeDownCast(prop))
  {
    if (!labels->GetInput())
    {
      return nullptr;
    }
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(labels->GetInput());
    return copy;
  }
  if (auto* volume = vtkVolume::SafeDownCast(prop))
  {
    vtkAbstractMapper* mapper = volume->GetMapper();
    if (!mapper)
    {
      return nullptr;
    }
    if (vtkAlgorithm* input = mapper->GetInputAlgorithm())
    {
      input->Update();
    }
    auto* image = vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0));
    if (!image)
    {
      return nullptr;
    }
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->ShallowCopy(image);
    // A drifting grid is moved by the volume's translation.
    vtkMatrix4x4* m = volume->GetMatrix();
    double origin[3];
    copy->GetOrigin(origin);
    copy->SetOrigin(
      origin[0] + m->GetElement(0, 3), origin[1] + m->GetElement(1, 3), origin[2] + m->GetElement(2, 3));
    return copy;
  }
  auto* actor = vtkActor::SafeDownCast(prop);
  if (!actor || !actor->GetMapper())
  {
    return nullptr;
  }
  vtkMapper* mapper = actor->GetMapper();
  vtkSmartPointer<vtkPolyData> poly;
  if (auto* glyphs = vtkGlyph3DMapper::SafeDownCast(mapper))
  {
    if (vtkAlgorithm* input = glyphs->GetInputAlgorithm())
    {
      input->Update();
    }
    poly = ExpandGlyphs(glyphs);
  }
  else
  {
    if (vtkAlgorithm* input = mapper->GetInputAlgorithm())
    {
      input->Update();
    }
    vtkDataObject* data = mapper->GetInputDataObject(0, 0);
    if (auto* pd = vtkPolyData::SafeDownCast(data))
    {
      poly = vtkSmartPointer<vtkPolyData>::New();
      poly->ShallowCopy(pd);
    }
    else if (vtkCompositeDataSet::SafeDownCast(data))
    {
      vtkNew<vtkCompositeDataGeometryFilter> merge;
      merge->SetInputData(data);
      merge->Update();
      poly = vtkSmartPointer<vtkPolyData>::New();
      poly->ShallowCopy(merge->GetOutput());
    }
  }
  if (!poly)
  {
    return nullptr;
  }
  vtkMatrix4x4* m = actor->GetMatrix();
  if (!m->IsIdentity())
  {
    vtkNew<vtkTransform> t;
    t->SetMatrix(m);
    vtkNew<vtkTransformPolyDataFilter> tf;
    tf->SetInputData(poly);
    tf->SetTransform(t);
    tf->Update();
    poly = vtkSmartPointer<vtkPolyData>::New();
    poly->ShallowCopy(tf->GetOutput());
  }
  return poly;
}

}

vtkDataObject* vtkMiniBaySceneReader::Shared::Data(const minibay::Scene::Object& object)
{
  auto found = this->Built.find(object.Id);
  if (found == this->Built.end())
  {
    ++this->Builds;
    found = this->Built.emplace(object.Id, ObjectData(object.Prop)).first;
  }
  return found->second;
}

namespace
{
/// Screen-size culls (vtkMiniBayBuildingsLOD) see the scene's camera and view height, as in a render.
void AimCulls(minibay::Scene& scene)
{
  vtkCamera* cam = scene.GetRenderer()->GetActiveCamera();
  for (const minibay::Scene::Object& object : scene.GetObjects())
  {
    auto* actor = vtkActor::SafeDownCast(object.Prop);
    auto* cull = actor && actor->GetMapper()
      ? vtkMiniBayBuildingsLOD::SafeDownCast(actor->GetMapper()->GetInputAlgorithm())
      : nullptr;
    if (cull)
    {
      cull->SetCameraPosition(cam->GetPosition());
      cull->SetViewAngle(cam->GetViewAngle());
      cull->SetViewHeight(scene.GetContext().WindowSize[1]);
    }
  }
}

/// Everything a view needs to draw the built scene as `minibay render` does.
json Describe(vtkMiniBaySceneReader::Shared& shared)
{
  minibay::Scene& scene = shared.Scene;
  json doc;
  minibay::SceneContext& ctx = scene.GetContext();
  doc["file"] = ctx.SceneFile;
  doc["time"] = { { "start", scene.TimeStart }, { "end", scene.TimeEnd } };
  vtkMiniBaySun* sun = scene.GetSun();
  double d[3];
  sun->GetDirectionToSun(d);
  doc["sun"] = { { "direction", Vec(d, 3) }, { "azimuth", sun->GetAzimuth() },
    { "elevation", sun->GetElevation() }, { "color", Vec(sun->GetDiffuseColor(), 3) },
    { "intensity", sun->GetIntensity() } };
  doc["ambient"] = scene.GetAmbient();
  vtkCamera* cam = scene.GetRenderer()->GetActiveCamera();
  doc["camera"] = { { "position", Vec(cam->GetPosition(), 3) },
    { "focalPoint", Vec(cam->GetFocalPoint(), 3) }, { "viewUp", Vec(cam->GetViewUp(), 3) },
    { "viewAngle", cam->GetViewAngle() }, { "parallel", cam->GetParallelProjection() != 0 },
    { "parallelScale", cam->GetParallelScale() } };
  doc["background"] = { { "top", Vec(scene.GetBackgroundTop(), 3) },
    { "bottom", Vec(scene.GetBackgroundBottom(), 3) } };
  vtkMiniBayAtmosphere* air = ctx.Atmosphere;
  doc["haze"] = { { "enabled", air->GetHaze() }, { "density", air->GetHazeDensity() },
    { "color", Vec(air->GetHazeColor(), 3) }, { "heightFalloff", air->GetHazeHeightFalloff() } };

  json objects = json::array();
  json decorations = json::array();
  for (const minibay::Scene::Object& object : scene.GetObjects())
  {
    json o;
    o["id"] = object.Id;
    o["section"] = object.Section;
    o["visible"] = object.Prop->GetVisibility() != 0;
    if (auto* volume = vtkVolume::SafeDownCast(object.Prop))
    {
      auto* cloud = vtkMiniBayCloudMapper::SafeDownCast(volume->GetMapper());
      if (!cloud)
      {
        decorations.push_back({ { "id", object.Id }, { "type", "volume" }, { "drawn", false } });
        continue;
      }
      o["kind"] = "cloud";
      o["cloud"] = DescribeCloud(cloud, air);
      objects.push_back(o);
    }
    else if (auto* actor = vtkActor::SafeDownCast(object.Prop))
    {
      vtkDataObject* data = shared.Data(object);
      if (!data)
      {
        decorations.push_back({ { "id", object.Id }, { "type", "actor" }, { "drawn", false } });
        continue;
      }
      o["kind"] = "surface";
      o.update(DescribeSurface(actor, data));
      objects.push_back(o);
    }
    else if (auto* labels = vtkMiniBayLabels::SafeDownCast(object.Prop))
    {
      o["kind"] = "labels";
      o["labels"] = DescribeLabels(labels);
      objects.push_back(o);
    }
    else if (auto* text = vtkTextActor::SafeDownCast(object.Prop))
    {
      // Every setting of the text actor the command line draws, its box
      // behind the text included, so that each door draws the same pixels.
      vtkTextProperty* tp = text->GetTextProperty();
      double* pos = text->GetPositionCoordinate()->GetValue();
      const int h = tp->GetJustification();
      const int v = tp->GetVerticalJustification();
      decorations.push_back({ { "id", object.Id }, { "type", "text" },
        { "text", text->GetInput() ? text->GetInput() : "" }, { "fontSize", tp->GetFontSize() },
        { "fontFamily", tp->GetFontFamilyAsString() }, { "bold", tp->GetBold() != 0 },
        { "italic", tp->GetItalic() != 0 }, { "shadow", tp->GetShadow() != 0 },
        { "color", Vec(tp->GetColor(), 3) }, { "opacity", tp->GetOpacity() },
        { "backgroundColor", Vec(tp->GetBackgroundColor(), 3) },
        { "backgroundOpacity", tp->GetBackgroundOpacity() }, { "position", Vec(pos, 2) },
        { "justification", h == VTK_TEXT_RIGHT ? "right" : (h == VTK_TEXT_CENTERED ? "center" : "left") },
        { "verticalJustification",
          v == VTK_TEXT_TOP ? "top" : (v == VTK_TEXT_CENTERED ? "center" : "bottom") },
        { "drawn", true } });
    }
    else
    {
      decorations.push_back({ { "id", object.Id }, { "type", object.Prop->GetClassName() },
        { "drawn", false } });
    }
  }
  doc["objects"] = objects;
  doc["decorations"] = decorations;
  doc["warnings"] = ctx.Warnings;
  return doc;
}
}

//------------------------------------------------------------------------------
vtkMiniBaySceneReader::vtkMiniBaySceneReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkMiniBaySceneReader::~vtkMiniBaySceneReader()
{
  this->ReleaseScene();
}

//------------------------------------------------------------------------------
void vtkMiniBaySceneReader::ReleaseScene()
{
  this->Scene.reset();
  this->SceneKey.clear();
  this->SceneDescription.clear();
  // The entries of scenes no reader holds any more go with them.
  auto& cache = SceneCache();
  for (auto it = cache.begin(); it != cache.end();)
  {
    it = it->second.expired() ? cache.erase(it) : std::next(it);
  }
}

//------------------------------------------------------------------------------
int vtkMiniBaySceneReader::GetNumberOfSharedScenes()
{
  return static_cast<int>(SceneCache().size());
}

//------------------------------------------------------------------------------
void vtkMiniBaySceneReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "DEMDirectory: " << this->DEMDirectory << "\n";
  os << indent << "ObjectName: " << this->ObjectName << "\n";
  os << indent << "ViewSize: " << this->ViewSize[0] << " x " << this->ViewSize[1] << "\n";
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneReader::CanReadFile(const char* fileName)
{
  // Regular files only: probing a FIFO would block the GUI's File > Open.
  std::string error;
  if (!fileName || !minibay::CheckInputFile(fileName, minibay::TextFileLimit, error))
  {
    return false;
  }
  std::ifstream in(fileName);
  if (!in)
  {
    return false;
  }
  std::string head(4096, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  for (const char* key :
    { "\"terrain\"", "\"world\"", "\"camera\"", "\"clouds\"", "\"models\"", "\"origin\"" })
  {
    if (head.find(key) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkMiniBaySceneReader::GetNumberOfObjectBuilds() const
{
  return this->Scene ? this->Scene->Builds : 0;
}

//------------------------------------------------------------------------------
int vtkMiniBaySceneReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneReader::Prepare()
{
  if (this->FileName.empty())
  {
    vtkErrorMacro("FileName: no scene file given");
    return false;
  }
  const std::string path = vtksys::SystemTools::CollapseFullPath(this->FileName);
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    vtkErrorMacro(<< this->FileName << ": cannot open the scene file");
    return false;
  }
  const std::string key = path + "\n" + minibay::ResolveDemDir(this->DEMDirectory) + "\n" +
    std::to_string(this->ViewSize[0]) + "x" + std::to_string(this->ViewSize[1]) + "\n" +
    std::to_string(vtksys::SystemTools::ModifiedTime(path));
  if (this->Scene && key == this->SceneKey)
  {
    return true;
  }
  this->ReleaseScene();
  auto& cache = SceneCache();
  auto found = cache.find(key);
  if (found != cache.end())
  {
    this->Scene = found->second.lock();
  }
  if (!this->Scene)
  {
    auto shared = std::make_shared<Shared>();
    try
    {
      shared->Scene.Load(this->FileName);
      shared->Scene.GetContext().WindowSize[0] = this->ViewSize[0];
      shared->Scene.GetContext().WindowSize[1] = this->ViewSize[1];
      shared->Scene.BuildObjects(this->DEMDirectory);
      AimCulls(shared->Scene);
      shared->Time = shared->Scene.TimeStart; // where BuildObjects leaves the scene
      shared->Description = Describe(*shared).dump();
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      return false;
    }
    for (const std::string& warning : shared->Scene.GetContext().Warnings)
    {
      vtkWarningMacro(<< this->FileName << ": " << warning);
    }
    cache[key] = shared;
    this->Scene = shared;
  }
  this->SceneKey = key;
  this->SceneDescription = this->Scene->Description;
  return true;
}

//------------------------------------------------------------------------------
int vtkMiniBaySceneReader::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Prepare())
  {
    return 0;
  }
  int type = VTK_MULTIBLOCK_DATA_SET;
  if (!this->ObjectName.empty())
  {
    type = -1;
    for (const minibay::Scene::Object& object : this->Scene->Scene.GetObjects())
    {
      if (object.Id == this->ObjectName)
      {
        type = vtkVolume::SafeDownCast(object.Prop) ? VTK_IMAGE_DATA : VTK_POLY_DATA;
      }
    }
    if (type < 0)
    {
      vtkErrorMacro(<< this->FileName << ": ObjectName: no object '" << this->ObjectName
                    << "' in the scene (see the scene description's objects)");
      return 0;
    }
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkDataObject* output = info->Get(vtkDataObject::DATA_OBJECT());
  if (!output || output->GetDataObjectType() != type)
  {
    vtkSmartPointer<vtkDataObject> created;
    created.TakeReference(vtkDataObjectTypes::NewDataObject(type));
    info->Set(vtkDataObject::DATA_OBJECT(), created);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBaySceneReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Prepare())
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const minibay::Scene& scene = this->Scene->Scene;
  if (scene.TimeEnd > scene.TimeStart)
  {
    const double range[2] = { scene.TimeStart, scene.TimeEnd };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  else
  {
    info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  }
  info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  info->Remove(CAN_PRODUCE_SUB_EXTENT());
  // A cloud field is image data: the pipeline needs its structure up front.
  // In parallel every rank gets the whole field (it is built on every rank):
  // the Cloud Volume representation draws the rank's own piece of it and
  // casts the shadows of all of it on the rank's surfaces. A source that
  // cannot produce sub-extents would run on rank 0 alone, and the field's
  // other pieces would be drawn by no rank.
  for (const minibay::Scene::Object& object : scene.GetObjects())
  {
    if (object.Id != this->ObjectName || !vtkVolume::SafeDownCast(object.Prop))
    {
      continue;
    }
    if (auto* image = vtkImageData::SafeDownCast(this->Scene->Data(object)))
    {
      info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), image->GetExtent(), 6);
      info->Set(vtkDataObject::ORIGIN(), image->GetOrigin(), 3);
      info->Set(vtkDataObject::SPACING(), image->GetSpacing(), 3);
      info->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBaySceneReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Prepare())
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  minibay::Scene& scene = this->Scene->Scene;
  double t = scene.TimeStart;
  if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  try
  {
    this->Scene->SetTime(t);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< this->FileName << ": " << e.what());
    return 0;
  }

  vtkDataObject* output = info->Get(vtkDataObject::DATA_OBJECT());
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(output))
  {
    unsigned int index = 0;
    for (const minibay::Scene::Object& object : scene.GetObjects())
    {
      vtkDataObject* data = this->Scene->Data(object);
      if (!data)
      {
        continue;
      }
      blocks->SetBlock(index, data);
      blocks->GetMetaData(index)->Set(vtkCompositeDataSet::NAME(), object.Id.c_str());
      ++index;
    }
  }
  else
  {
    for (const minibay::Scene::Object& object : scene.GetObjects())
    {
      if (object.Id != this->ObjectName)
      {
        continue;
      }
      vtkDataObject* data = this->Scene->Data(object);
      if (!data || data->GetDataObjectType() != output->GetDataObjectType())
      {
        vtkErrorMacro(<< this->FileName << ": object '" << this->ObjectName << "' has no data");
        return 0;
      }
      output->ShallowCopy(data);
    }
  }
  if (scene.TimeEnd > scene.TimeStart)
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  }
  return 1;
}
