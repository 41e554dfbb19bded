// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCarLOD.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMiniBayCarLOD);

namespace
{
using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>; // w, x, y, z

/// The model's forward axis (+Y) turned by quaternion `q`.
Vec3 Forward(const Quat& q)
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return { { 2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x) } };
}

/// One train's cars (ids, from the head), their centres and orientations.
struct Train
{
  std::vector<vtkIdType> Ids;
  std::vector<Vec3> Centers;
  std::vector<Quat> Turns;
};

/**
 * Train `t` lengthened `s` times along its track from its head car: each car
 * at s times its arc length from the head along the polyline through the
 * centres, straight on past the tail along the last car; the orientation of
 * the nearer car of the segment it lands on.
 */
void Lengthen(Train& t, double s)
{
  const size_t n = t.Centers.size();
  std::vector<double> arc(n, 0.0);
  for (size_t k = 1; k < n; ++k)
  {
    arc[k] = arc[k - 1] +
      std::sqrt(vtkMath::Distance2BetweenPoints(t.Centers[k - 1].data(), t.Centers[k].data()));
  }
  const Vec3 back = Forward(t.Turns[n - 1]);
  std::vector<Vec3> centers(n);
  std::vector<Quat> turns(n);
  size_t j = 0;
  for (size_t k = 0; k < n; ++k)
  {
    const double target = s * arc[k];
    while (j + 1 < n && arc[j + 1] < target)
    {
      ++j;
    }
    if (j + 1 < n && arc[j + 1] > arc[j])
    {
      const double f = (target - arc[j]) / (arc[j + 1] - arc[j]);
      for (int c = 0; c < 3; ++c)
      {
        centers[k][c] = t.Centers[j][c] + f * (t.Centers[j + 1][c] - t.Centers[j][c]);
      }
      turns[k] = f < 0.5 ? t.Turns[j] : t.Turns[j + 1];
    }
    else
    {
      const double beyond = target - arc[n - 1];
      for (int c = 0; c < 3; ++c)
      {
        centers[k][c] = t.Centers[n - 1][c] - beyond * back[c];
      }
      turns[k] = t.Turns[n - 1];
    }
  }
  t.Centers = std::move(centers);
  t.Turns = std::move(turns);
}

/// The input's cars grouped by TrainId (each car its own train without it), in CarIndex order.
std::vector<Train> Trains(vtkPolyData* cars)
{
  const vtkIdType n = cars->GetNumberOfPoints();
  vtkDataArray* train = cars->GetPointData()->GetArray("TrainId");
  vtkDataArray* index = cars->GetPointData()->GetArray("CarIndex");
  vtkDataArray* turn = cars->GetPointData()->GetArray("Orientation");
  std::vector<vtkIdType> order(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    order[i] = i;
  }
  auto key = [&](vtkIdType i) {
    return std::make_pair(train ? train->GetTuple1(i) : static_cast<double>(i),
      index ? index->GetTuple1(i) : 0.0);
  };
  std::stable_sort(
    order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) { return key(a) < key(b); });
  std::vector<Train> trains;
  for (size_t k = 0; k < order.size(); ++k)
  {
    const vtkIdType i = order[k];
    if (k == 0 || key(order[k - 1]).first != key(i).first)
    {
      trains.emplace_back();
    }
    Train& t = trains.back();
    t.Ids.push_back(i);
    Vec3 p;
    cars->GetPoint(i, p.data());
    t.Centers.push_back(p);
    Quat q = { { 1.0, 0.0, 0.0, 0.0 } };
    if (turn && turn->GetNumberOfComponents() == 4)
    {
      turn->GetTuple(i, q.data());
    }
    t.Turns.push_back(q);
  }
  return trains;
}

/// A level's output being filled: points, the scale, the orientation and the copied arrays.
struct LevelWriter
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkFloatArray> Scale;
  vtkNew<vtkDoubleArray> Turn;
  vtkNew<vtkCellArray> Lines;
  std::vector<std::pair<vtkDataArray*, vtkSmartPointer<vtkDataArray>>> Copied;

  LevelWriter(vtkPolyData* input, vtkIdType reserve)
  {
    this->Points->SetDataTypeToDouble();
    this->Points->Allocate(reserve);
    this->Scale->SetName("Scale");
    this->Turn->SetName("Orientation");
    this->Turn->SetNumberOfComponents(4);
    for (const char* name : { "RouteColor", "TrainId", "CarIndex" })
    {
      if (vtkDataArray* from = input->GetPointData()->GetArray(name))
      {
        vtkSmartPointer<vtkDataArray> to = vtk::TakeSmartPointer(from->NewInstance());
        to->SetName(name);
        to->SetNumberOfComponents(from->GetNumberOfComponents());
        this->Copied.emplace_back(from, to);
      }
    }
  }

  /// A car as a line: its rear and front `height` above `p`, both with its arrays.
  void AddLine(vtkIdType id, const Vec3& p, const Quat& q, double s, double length, double height)
  {
    const Vec3 f = Forward(q);
    const double h = height * s, half = length * s / 2.0;
    const Vec3 rear = { { p[0] - half * f[0], p[1] - half * f[1], p[2] - half * f[2] + h } };
    const Vec3 front = { { p[0] + half * f[0], p[1] + half * f[1], p[2] + half * f[2] + h } };
    const vtkIdType first = this->Points->GetNumberOfPoints();
    this->Add(id, rear, q, s);
    this->Add(id, front, q, s);
    this->Lines->InsertNextCell({ first, first + 1 });
  }

  void Add(vtkIdType id, const Vec3& p, const Quat& q, double s)
  {
    this->Points->InsertNextPoint(p.data());
    this->Scale->InsertNextValue(static_cast<float>(s));
    this->Turn->InsertNextTuple(q.data());
    for (auto& c : this->Copied)
    {
      c.second->InsertNextTuple(id, c.first);
    }
  }

  void Write(vtkPolyData* out)
  {
    out->Initialize();
    out->SetPoints(this->Points);
    if (this->Lines->GetNumberOfCells() > 0)
    {
      out->SetLines(this->Lines);
    }
    out->GetPointData()->AddArray(this->Scale);
    out->GetPointData()->AddArray(this->Turn);
    for (auto& c : this->Copied)
    {
      out->GetPointData()->AddArray(c.second);
    }
    out->Modified();
  }
};
}

//------------------------------------------------------------------------------
vtkMiniBayCarLOD::vtkMiniBayCarLOD()
{
  for (auto& out : this->Output)
  {
    out = vtkSmartPointer<vtkPolyData>::New();
  }
}

//------------------------------------------------------------------------------
vtkMiniBayCarLOD::~vtkMiniBayCarLOD() = default;

//------------------------------------------------------------------------------
void vtkMiniBayCarLOD::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Input.Get() << "\n";
  os << indent << "CarLength: " << this->CarLength << "\n";
  os << indent << "MinPixels: " << this->MinPixels << "\n";
  os << indent << "ModelPixels: " << this->ModelPixels << "\n";
  os << indent << "CullPixels: " << this->CullPixels << "\n";
  os << indent << "LinePixels: " << this->LinePixels << "\n";
  os << indent << "LineHeight: " << this->LineHeight << "\n";
  os << indent << "MaxScale: " << this->MaxScale << "\n";
  os << indent << "Lift: " << this->Lift << "\n";
  os << indent << "HighlightArrayName: " << this->HighlightArrayName << "\n";
}

//------------------------------------------------------------------------------
void vtkMiniBayCarLOD::SetInputData(vtkPolyData* cars)
{
  if (this->Input != cars)
  {
    this->Input = cars;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMiniBayCarLOD::GetInput() const
{
  return this->Input;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMiniBayCarLOD::GetLevel(int level) const
{
  return level >= 0 && level < NUMBER_OF_LEVELS ? this->Output[level].Get() : nullptr;
}

//------------------------------------------------------------------------------
int vtkMiniBayCarLOD::ChooseLevel(double pixels, bool highlighted) const
{
  const bool drawn =
    (pixels >= this->CullPixels && pixels > 0.0) || highlighted || this->CullPixels <= 0.0;
  if (!drawn)
  {
    return -1;
  }
  return pixels >= this->ModelPixels ? MODEL : (pixels >= this->LinePixels ? BOX : LINE);
}

//------------------------------------------------------------------------------
double vtkMiniBayCarLOD::PixelsPerMeter(vtkRenderer* renderer, const double p[3])
{
  vtkCamera* camera = renderer ? renderer->GetActiveCamera() : nullptr;
  if (!camera)
  {
    return 0.0;
  }
  const int* size = renderer->GetSize();
  const double height = camera->GetUseHorizontalViewAngle() ? size[0] : size[1];
  if (camera->GetParallelProjection())
  {
    return camera->GetParallelScale() > 0.0 ? height / (2.0 * camera->GetParallelScale()) : 0.0;
  }
  double eye[3], dir[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(dir);
  const double depth = (p[0] - eye[0]) * dir[0] + (p[1] - eye[1]) * dir[1] + (p[2] - eye[2]) * dir[2];
  const double t = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  return depth > 0.0 && t > 0.0 ? height / (2.0 * depth * t) : 0.0;
}

//------------------------------------------------------------------------------
bool vtkMiniBayCarLOD::IsUpToDate(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer ? renderer->GetActiveCamera() : nullptr;
  const int* size = renderer ? renderer->GetSize() : nullptr;
  return this->Input && camera && this->Stamp[0] == this->Input->GetMTime() &&
    this->Stamp[1] == camera->GetMTime() && this->Stamp[2] == this->GetMTime() &&
    this->Size[0] == size[0] && this->Size[1] == size[1];
}

//------------------------------------------------------------------------------
void vtkMiniBayCarLOD::Update(vtkRenderer* renderer)
{
  if (!this->Input || !renderer || !renderer->GetActiveCamera())
  {
    return;
  }
  const vtkIdType n = this->Input->GetNumberOfPoints();
  LevelWriter model(this->Input, n), box(this->Input, n), line(this->Input, 0);
  // No screen (a renderer in no window, as a scene built for ParaView): every car the model, true size.
  const bool screen = renderer->GetSize()[1] > 0;
  vtkDataArray* highlight = this->Input->GetPointData()->GetArray(this->HighlightArrayName.c_str());
  for (Train& t : Trains(this->Input))
  {
    Vec3 head = t.Centers[0];
    head[2] += this->Lift;
    const double headPixels = this->CarLength * PixelsPerMeter(renderer, head.data());
    double s = 1.0;
    if (screen && this->MinPixels > 0.0 && headPixels > 0.0 && headPixels < this->MinPixels)
    {
      s = std::min(this->MinPixels / headPixels, this->MaxScale);
      Lengthen(t, s);
    }
    for (size_t k = 0; k < t.Ids.size(); ++k)
    {
      Vec3 p = t.Centers[k];
      p[2] += this->Lift;
      const double pixels = this->CarLength * s * PixelsPerMeter(renderer, p.data());
      const bool lit = highlight && highlight->GetTuple1(t.Ids[k]) != 0.0;
      const int level = screen ? this->ChooseLevel(pixels, lit) : MODEL;
      if (level == LINE)
      {
        line.AddLine(t.Ids[k], p, t.Turns[k], s, this->CarLength, this->LineHeight);
      }
      else if (level >= 0)
      {
        (level == MODEL ? model : box).Add(t.Ids[k], p, t.Turns[k], s);
      }
    }
  }
  model.Write(this->Output[MODEL]);
  box.Write(this->Output[BOX]);
  line.Write(this->Output[LINE]);
  const int* size = renderer->GetSize();
  this->Stamp[0] = this->Input->GetMTime();
  this->Stamp[1] = renderer->GetActiveCamera()->GetMTime();
  this->Stamp[2] = this->GetMTime();
  this->Size[0] = size[0];
  this->Size[1] = size[1];
}
