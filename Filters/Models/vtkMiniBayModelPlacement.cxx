// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayModelPlacement.h"

#include "MiniBayMercator.h"
#include "MiniBayTerrainProbe.h"
#include "vtkMiniBayFrame.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkMiniBayModelPlacement);

namespace
{
/// Move one point set by a transform (points, and normals by its rotation).
void TransformPointSet(vtkPointSet* in, vtkPointSet* out, vtkTransform* t)
{
  out->ShallowCopy(in);
  if (!in->GetPoints())
  {
    return;
  }
  vtkNew<vtkPoints> points;
  // Scene coordinates reach tens of km: floats would lose the millimeter.
  points->SetDataTypeToDouble();
  t->TransformPoints(in->GetPoints(), points);
  out->SetPoints(points);
  if (vtkDataArray* normals = in->GetPointData()->GetNormals())
  {
    vtkNew<vtkFloatArray> n;
    n->SetName(normals->GetName());
    n->SetNumberOfComponents(3);
    t->TransformNormals(normals, n);
    out->GetPointData()->SetNormals(n);
  }
}

/// Lowest z of a point set's points under a linear map.
void LowestZ(vtkPointSet* ps, const double m[3][3], double s, double& zmin)
{
  vtkPoints* pts = ps->GetPoints();
  if (!pts)
  {
    return;
  }
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    zmin = std::min(zmin, s * (m[2][0] * p[0] + m[2][1] * p[1] + m[2][2] * p[2]));
  }
}

/// Lowest z of a model's points (a point set, or a composite's) under a linear map; 0 if none.
double ModelLowestZ(vtkDataObject* input, const double m[3][3], double s)
{
  double zmin = std::numeric_limits<double>::infinity();
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ps = vtkPointSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        LowestZ(ps, m, s, zmin);
      }
    }
  }
  else
  {
    LowestZ(vtkPointSet::SafeDownCast(input), m, s, zmin);
  }
  return std::isfinite(zmin) ? zmin : 0.0;
}

/// The placement matrix: rotation `m` scaled by `s`, then translation to `pos`.
void PlacementMatrix(const double m[3][3], double s, const double pos[3], vtkMatrix4x4* matrix)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      matrix->SetElement(i, j, s * m[i][j]);
    }
    matrix->SetElement(i, 3, pos[i]);
  }
}

/// The matrix as the output's field data (16 values, row-major).
void StoreMatrix(vtkDataObject* output, const char* name, const double matrix[16])
{
  vtkNew<vtkDoubleArray> stored;
  stored->SetName(name);
  stored->SetNumberOfTuples(16);
  for (int i = 0; i < 16; ++i)
  {
    stored->SetValue(i, matrix[i]);
  }
  output->GetFieldData()->AddArray(stored);
}
}

//------------------------------------------------------------------------------
vtkMiniBayModelPlacement::vtkMiniBayModelPlacement()
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->Longitude = this->Origin[0];
  this->Latitude = this->Origin[1];
  this->SetNumberOfInputPorts(2);
  vtkMatrix4x4::Identity(this->Matrix);
}

//------------------------------------------------------------------------------
vtkMiniBayModelPlacement::~vtkMiniBayModelPlacement() = default;

//------------------------------------------------------------------------------
void vtkMiniBayModelPlacement::SetPosition(double lon, double lat, double alt)
{
  this->SetLongitude(lon);
  this->SetLatitude(lat);
  this->SetAltitude(alt);
}

//------------------------------------------------------------------------------
void vtkMiniBayModelPlacement::SetTerrainConnection(vtkAlgorithmOutput* port)
{
  this->SetInputConnection(1, port);
}

//------------------------------------------------------------------------------
void vtkMiniBayModelPlacement::SetTerrainData(vtkDataObject* terrain)
{
  this->SetInputData(1, terrain);
}

//------------------------------------------------------------------------------
int vtkMiniBayModelPlacement::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayModelPlacement::SceneAxesTransform(int modelAxes, double scale, vtkTransform* out)
{
  double m[3][3];
  OrientationMatrix(0.0, 0.0, 0.0, modelAxes, m);
  vtkNew<vtkMatrix4x4> axes;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      axes->SetElement(i, j, m[i][j] * scale);
    }
  }
  out->SetMatrix(axes);
}

//------------------------------------------------------------------------------
void vtkMiniBayModelPlacement::OrientationMatrix(
  double heading, double pitch, double roll, int modelAxes, double m[3][3])
{
  const double h = vtkMath::RadiansFromDegrees(heading);
  const double p = vtkMath::RadiansFromDegrees(pitch);
  const double r = vtkMath::RadiansFromDegrees(roll);
  const double rz[3][3] = { { std::cos(h), std::sin(h), 0 }, { -std::sin(h), std::cos(h), 0 },
    { 0, 0, 1 } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, std::cos(p), -std::sin(p) },
    { 0, std::sin(p), std::cos(p) } };
  const double ry[3][3] = { { std::cos(r), 0, std::sin(r) }, { 0, 1, 0 },
    { -std::sin(r), 0, std::cos(r) } };
  // glTF: +Y up, +Z forward, +X left -> scene: +Z up, +Y forward, +X right.
  const double gltf[3][3] = { { -1, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 } };
  const double ident[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double a[3][3], b[3][3];
  vtkMath::Multiply3x3(rz, rx, a);
  vtkMath::Multiply3x3(a, ry, b);
  vtkMath::Multiply3x3(b, modelAxes == GLTF_Y_UP ? gltf : ident, m);
}

//------------------------------------------------------------------------------
bool vtkMiniBayModelPlacement::CheckPlacement(double lon, double lat, double alt, double heading,
  double pitch, double roll, double scale, std::string* message)
{
  std::ostringstream os;
  auto bad = [&](const char* name, double v, const char* what) {
    os << name << " = " << v << ": " << what;
    if (message)
    {
      *message = os.str();
    }
    return false;
  };
  const struct
  {
    const char* name;
    double v;
  } all[] = { { "Longitude", lon }, { "Latitude", lat }, { "Altitude", alt },
    { "Heading", heading }, { "Pitch", pitch }, { "Roll", roll }, { "Scale", scale } };
  for (const auto& a : all)
  {
    if (!std::isfinite(a.v))
    {
      return bad(a.name, a.v, "must be finite");
    }
  }
  namespace P = minibay::ModelPlacementParameters;
  auto outside = [&](const minibay::Parameter& p, double v, const char* unit) {
    std::ostringstream range;
    range << "outside [" << p.Min << ", " << p.Max << "] " << unit;
    return bad(p.Name, v, range.str().c_str());
  };
  if (!P::Longitude.Accepts(lon))
  {
    return outside(P::Longitude, lon, "degrees");
  }
  if (!P::Latitude.Accepts(lat))
  {
    const std::string limit = minibay::mercator::MaxLatitudeText();
    return bad("Latitude", lat,
      ("outside Web Mercator's [-" + limit + ", " + limit + "] degrees").c_str());
  }
  if (!P::Altitude.Accepts(alt))
  {
    return outside(P::Altitude, alt, "meters");
  }
  if (!P::Pitch.Accepts(pitch))
  {
    return outside(P::Pitch, pitch, "degrees");
  }
  if (!P::Scale.Accepts(scale))
  {
    std::ostringstream what;
    what << "must be > 0 and <= " << P::Scale.Max << " meters per model unit";
    return bad("Scale", scale, what.str().c_str());
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayModelPlacement::CheckInputs(vtkDataObject* input, vtkPolyData* terrain)
{
  std::string message;
  if (!CheckPlacement(this->Longitude, this->Latitude, this->Altitude, this->Heading, this->Pitch,
        this->Roll, this->Scale, &message))
  {
    vtkErrorMacro(<< message);
    return false;
  }
  if (!vtkMiniBayFrame::CheckValidOrigin(this->Origin, &message))
  {
    vtkErrorMacro(<< message);
    return false;
  }
  vtkDataObject* both[2] = { input, terrain };
  if (!vtkMiniBayFrame::CheckCompatible(both, terrain ? 2 : 1, &message))
  {
    vtkErrorMacro("model and terrain: " << message);
    return false;
  }
  std::string originError;
  if (!vtkMiniBayFrame::CheckOrigin(terrain, this->Origin, &originError))
  {
    vtkErrorMacro("terrain: " << originError << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayModelPlacement::GroundHeightAt(vtkPolyData* terrain, const double pos[3], double& ground)
{
  ground = this->GroundHeight;
  if (!terrain && this->UseGroundHeight)
  {
    if (!std::isfinite(ground))
    {
      vtkErrorMacro("GroundHeight = " << ground << ": must be finite");
      return false;
    }
    return true;
  }
  if (!terrain || terrain->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("AltitudeMode: RELATIVE_TO_TERRAIN needs a terrain on input port 1.");
    return false;
  }
  if (!this->Probe || this->ProbeData != terrain || this->ProbeTime != terrain->GetMTime())
  {
    this->Probe = minibay::TerrainProbe::For(terrain);
    this->ProbeData = terrain;
    this->ProbeTime = terrain->GetMTime();
  }
  if (!this->Probe)
  {
    vtkErrorMacro("AltitudeMode: RELATIVE_TO_TERRAIN needs a terrain surface (polygons) on "
                  "input port 1.");
    return false;
  }
  if (!this->Probe->Height(pos[0], pos[1], ground))
  {
    vtkErrorMacro("Longitude/Latitude (" << this->Longitude << ", " << this->Latitude
                                         << "): outside the terrain, cannot ground clamp.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayModelPlacement::PlaceBlocks(vtkCompositeDataSet* input, vtkCompositeDataSet* output,
  vtkTransform* transform, vtkMiniBayFrame* frame)
{
  output->CopyStructure(input);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(input->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkPointSet* ps = vtkPointSet::SafeDownCast(it->GetCurrentDataObject());
    if (!ps)
    {
      vtkErrorMacro("model: block " << it->GetCurrentFlatIndex()
                                    << " is not a point set; only point sets can be placed.");
      return false;
    }
    vtkSmartPointer<vtkPointSet> moved;
    moved.TakeReference(ps->NewInstance());
    TransformPointSet(ps, moved, transform);
    frame->StampFieldData(moved);
    output->SetDataSet(it, moved);
  }
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  return true;
}

//------------------------------------------------------------------------------
int vtkMiniBayModelPlacement::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  ++this->ExecutionCount;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[1]);
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Missing model input.");
    return 0;
  }
  if (!this->CheckInputs(input, terrain))
  {
    return 0;
  }
  vtkNew<vtkMiniBayFrame> frame;
  frame->SetOrigin(this->Origin);

  // Orientation, scale and position, ground clamped in RELATIVE_TO_TERRAIN mode.
  double m[3][3];
  OrientationMatrix(this->Heading, this->Pitch, this->Roll, this->ModelAxes, m);
  const double s = this->Scale * frame->AltitudeScale(this->Latitude);
  double pos[3];
  const double lla[3] = { this->Longitude, this->Latitude,
    this->AltitudeMode == ABSOLUTE ? this->Altitude : 0.0 };
  if (!frame->GeographicToScene(lla, pos))
  {
    vtkErrorMacro("Latitude = " << this->Latitude << ": outside Web Mercator.");
    return 0;
  }
  if (this->AltitudeMode == RELATIVE_TO_TERRAIN)
  {
    double ground;
    if (!this->GroundHeightAt(terrain, pos, ground))
    {
      return 0;
    }
    pos[2] = ground + this->Altitude * frame->AltitudeScale(this->Latitude) -
      ModelLowestZ(input, m, s);
  }
  vtkNew<vtkMatrix4x4> matrix;
  PlacementMatrix(m, s, pos, matrix);
  std::copy(&matrix->GetData()[0], &matrix->GetData()[0] + 16, this->Matrix);
  vtkNew<vtkTransform> transform;
  transform->SetMatrix(matrix);

  if (auto* inComposite = vtkCompositeDataSet::SafeDownCast(input))
  {
    if (!this->PlaceBlocks(inComposite, vtkCompositeDataSet::SafeDownCast(output), transform, frame))
    {
      return 0;
    }
  }
  else
  {
    TransformPointSet(vtkPointSet::SafeDownCast(input), vtkPointSet::SafeDownCast(output), transform);
  }
  frame->StampFieldData(output);
  StoreMatrix(output, MatrixFieldName(), this->Matrix);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayModelPlacement::GetPlacementMatrix(vtkMatrix4x4* matrix) const
{
  matrix->DeepCopy(this->Matrix);
}

//------------------------------------------------------------------------------
void vtkMiniBayModelPlacement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "Position: (" << this->Longitude << ", " << this->Latitude << ", "
     << this->Altitude << ")\n";
  os << indent << "Heading/Pitch/Roll: " << this->Heading << " " << this->Pitch << " "
     << this->Roll << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "AltitudeMode: "
     << (this->AltitudeMode == ABSOLUTE ? "ABSOLUTE" : "RELATIVE_TO_TERRAIN") << "\n";
  os << indent << "ModelAxes: " << (this->ModelAxes == GLTF_Y_UP ? "GLTF_Y_UP" : "Z_UP") << "\n";
}
