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

  const vtkIdType n = inPoints->GetNumberOfPoints();
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  outPoints->SetNumberOfPoints(n);
  vtkDataArray* inArray = inPoints->GetData();
  vtkDoubleArray* outArray = vtkDoubleArray::SafeDownCast(outPoints->GetData());
  const minibay::geodesy::Datum datum = ToDatum(this->InputDatum);
  const bool toScene = this->Direction == TO_SCENE;
  std::atomic<vtkIdType> firstBad(std::numeric_limits<vtkIdType>::max());

  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double p[3], q[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      inArray->GetTuple(i, p);
      bool ok;
      if (toScene)
      {
        // The datum shift is horizontal: heights stay as given (above sea level).
        double w[3] = { p[0], p[1], p[2] };
        minibay::geodesy::HorizontalToWGS84(datum, p[1], p[0], w[1], w[0]);
        ok = vtkMiniBayFrame::GeographicToScene(origin, w, q);
      }
      else
      {
        double w[3];
        ok = vtkMiniBayFrame::SceneToGeographic(origin, p, w);
        if (ok)
        {
          minibay::geodesy::HorizontalFromWGS84(datum, w[1], w[0], q[1], q[0]);
          q[2] = w[2];
        }
      }
      if (!ok)
      {
        vtkIdType cur = firstBad.load();
        while (i < cur && !firstBad.compare_exchange_weak(cur, i))
        {
        }
        q[0] = q[1] = q[2] = 0.0;
      }
      outArray->SetTypedTuple(i, q);
    }
  });

  if (firstBad.load() != std::numeric_limits<vtkIdType>::max())
  {
    double p[3];
    inArray->GetTuple(firstBad.load(), p);
    vtkErrorMacro("Points: point " << firstBad.load() << " ("
                                   << p[0] << ", " << p[1] << ", " << p[2]
                                   << ") has a latitude outside Web Mercator's +/-"
                                   << minibay::mercator::MaxLatitudeText()
                                   << " degrees or a non-finite coordinate.");
    output->Initialize();
    return 0;
  }

  output->SetPoints(outPoints);
  // Never touch the input's field data: give the output its own.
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
