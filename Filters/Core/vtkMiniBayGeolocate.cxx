// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayGeolocate.h"

#include "MiniBayGeodesy.h"
#include "MiniBayMercator.h"
#include "vtkMiniBayFrame.h"

#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <atomic>
#include <limits>

vtkStandardNewMacro(vtkMiniBayGeolocate);

namespace
{
minibay::geodesy::Datum ToDatum(int d)
{
  switch (d)
  {
    case vtkMiniBayGeolocate::NAD83:
      return minibay::geodesy::Datum::NAD83;
    case vtkMiniBayGeolocate::NAD27:
      return minibay::geodesy::Datum::NAD27;
    default:
      return minibay::geodesy::Datum::WGS84;
  }
}

constexpr vtkIdType NoBadPoint = std::numeric_limits<vtkIdType>::max();

/// One point: lon/lat/alt on `datum` to the scene frame at `origin`
/// (toScene), or back; false when it has no image (latitude, non-finite).
bool Transform(const double origin[3], minibay::geodesy::Datum datum, bool toScene,
  const double p[3], double q[3])
{
  if (toScene)
  {
    // The datum shift is horizontal: heights stay as given (above sea level).
    double w[3] = { p[0], p[1], p[2] };
    minibay::geodesy::HorizontalToWGS84(datum, p[1], p[0], w[1], w[0]);
    return vtkMiniBayFrame::GeographicToScene(origin, w, q);
  }
  double w[3];
  if (!vtkMiniBayFrame::SceneToGeographic(origin, p, w))
  {
    return false;
  }
  minibay::geodesy::HorizontalFromWGS84(datum, w[1], w[0], q[1], q[0]);
  q[2] = w[2];
  return true;
}

/// Every point of `in` into `out` (in parallel); a point without an image
/// becomes (0, 0, 0). Returns the first such point, or NoBadPoint.
vtkIdType TransformAll(vtkDataArray* in, vtkDoubleArray* out, const double origin[3],
  minibay::geodesy::Datum datum, bool toScene)
{
  std::atomic<vtkIdType> firstBad(NoBadPoint);
  vtkSMPTools::For(0, in->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
    double p[3], q[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      in->GetTuple(i, p);
      if (!Transform(origin, datum, toScene, p, q))
      {
        vtkIdType cur = firstBad.load();
        while (i < cur && !firstBad.compare_exchange_weak(cur, i))
        {
        }
        q[0] = q[1] = q[2] = 0.0;
      }
      out->SetTypedTuple(i, q);
    }
  });
  return firstBad.load();
}

/// The output's own field data (never the input's): the input's arrays with
/// the frame stamped (toScene) or removed (back to geographic).
void SetFrameFieldData(vtkPointSet* input, vtkPointSet* output, const double origin[3], bool toScene)
{
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
  output->SetFieldData(fd);
  if (toScene)
  {
    vtkMiniBayFrame::StampFieldData(output, origin);
  }
  else
  {
    fd->RemoveArray(vtkMiniBayFrame::FieldDataName());
  }
}
}

//------------------------------------------------------------------------------
vtkMiniBayGeolocate::vtkMiniBayGeolocate()
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
}

//------------------------------------------------------------------------------
int vtkMiniBayGeolocate::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output point set.");
    return 0;
  }
  output->ShallowCopy(input);
  vtkPoints* inPoints = input->GetPoints();
  if (!inPoints)
  {
    return 1;
  }

  double origin[3] = { this->Origin[0], this->Origin[1], this->Origin[2] };
  if (this->Direction == TO_GEOGRAPHIC && this->UseInputFrame)
  {
    double fromData[3];
    if (vtkMiniBayFrame::ReadFieldData(input, fromData))
    {
      std::copy(fromData, fromData + 3, origin);
    }
  }
  {
    vtkNew<vtkMiniBayFrame> frame;
    frame->SetOrigin(origin);
    if (!frame->IsValid())
    {
      vtkErrorMacro("Origin: invalid scene origin (" << origin[0] << ", " << origin[1] << ", "
                                                     << origin[2] << ").");
      return 0;
    }
  }

  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  outPoints->SetNumberOfPoints(inPoints->GetNumberOfPoints());
  vtkDataArray* inArray = inPoints->GetData();
  const bool toScene = this->Direction == TO_SCENE;
  const vtkIdType firstBad = TransformAll(inArray,
    vtkDoubleArray::SafeDownCast(outPoints->GetData()), origin, ToDatum(this->InputDatum), toScene);
  if (firstBad != NoBadPoint)
  {
    double p[3];
    inArray->GetTuple(firstBad, p);
    vtkErrorMacro("Points: point " << firstBad << " ("
                                   << p[0] << ", " << p[1] << ", " << p[2]
                                   << ") has a latitude outside Web Mercator's +/-"
                                   << minibay::mercator::MaxLatitudeText()
                                   << " degrees or a non-finite coordinate.");
    output->Initialize();
    return 0;
  }
  output->SetPoints(outPoints);
  SetFrameFieldData(input, output, origin, toScene);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayGeolocate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: " << (this->Direction == TO_SCENE ? "ToScene" : "ToGeographic")
     << "\n";
  os << indent << "InputDatum: " << this->InputDatum << "\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "UseInputFrame: " << this->UseInputFrame << "\n";
}
