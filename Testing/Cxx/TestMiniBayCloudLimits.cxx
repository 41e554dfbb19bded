// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayCloudSource and vtkMiniBayCloudFieldSource within the documented
// ranges: a bake the machine cannot hold fails before allocating, a field of
// 100,000 clouds bakes in bounded time, and the indexed bake still equals
// the plain loop over every voxel.
#include "MiniBayCloudModel.h"
#include "MiniBayCloudTestUtilities.h"
#include "MiniBayTestUtilities.h"

#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMiniBayCloudFieldSource.h>
#include <vtkMiniBayCloudSource.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <chrono>
#include <cstring>
#include <vector>

int TestMiniBayCloudLimits(int, char*[])
{
  std::string error;

  // 1. The largest budget (1e7 MiB) does not let a bake past real memory:
  // 10,802^3 voxels (4.6 TiB) fit the budget, not any machine.
  {
    vtkNew<vtkMiniBayCloudSource> source;
    source->SetRadius(4500.0);
    source->SetVoxelSize(1.0);
    source->SetMemoryBudget(1e7);
    MINIBAY_CHECK(source->GetMemoryBudget() == 1e7);
    MINIBAY_CHECK(!minibay_test::UpdateCapturing(source, error));
    std::cout << "expected error: " << error << "\n";
    MINIBAY_CHECK(minibay_test::Mentions(error, "MemoryBudget: "));
    MINIBAY_CHECK(minibay_test::Mentions(error, "process's memory"));
    MINIBAY_CHECK(!source->GetGrid());
  }

  // 2. 100,000 clouds over the whole globe at 100 km voxels: every value in
  // range, baked in seconds (the clouds meet few rows each; only 1000 are
  // stamped one by one).
  {
    vtkNew<vtkMiniBayCloudFieldSource> field;
    field->SetNumberOfClouds(100000);
    field->SetLongitudeRange(-180.0, 180.0);
    field->SetLatitudeRange(-85.0, 85.0);
    field->SetVoxelSize(1e5);
    field->SetNumberOfTimeSteps(0);
    const auto t0 = std::chrono::steady_clock::now();
    MINIBAY_CHECK(minibay_test::UpdateCapturing(field, error));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "100,000 clouds over the globe: " << s << " s\n";
    MINIBAY_CHECK(field->GetCloudCount() == 100000);
    vtkFieldData* fd = field->GetOutput()->GetFieldData();
    MINIBAY_CHECK(fd->GetArray("MiniBayCloudCount")->GetComponent(0, 0) == 100000.0);
    MINIBAY_CHECK(fd->GetArray("MiniBayCloud999Radius"));
    MINIBAY_CHECK(!fd->GetArray("MiniBayCloud1000Radius"));
    MINIBAY_CHECK(s < 60.0);
  }

  // 3. Work past the limit fails before baking: 100,000 clouds of 1-2 km
  // at 25 m voxels over San Francisco are ~1e12 density evaluations.
  {
    vtkNew<vtkMiniBayCloudFieldSource> field;
    field->SetNumberOfClouds(100000);
    field->SetRadiusRange(1000.0, 2000.0);
    field->SetVoxelSize(25.0);
    const auto t0 = std::chrono::steady_clock::now();
    MINIBAY_CHECK(!minibay_test::UpdateCapturing(field, error));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "expected error (" << s << " s): " << error << "\n";
    MINIBAY_CHECK(minibay_test::Mentions(error, "density evaluations, over the limit"));
    MINIBAY_CHECK(s < 30.0);
  }

  // 4. The indexed bake of a field of many clouds is bit for bit the plain loop.
  {
    vtkNew<vtkMiniBayCloudFieldSource> field;
    field->SetNumberOfClouds(400);
    field->SetVoxelSize(100.0);
    field->SetSeed(5);
    MINIBAY_CHECK(minibay_test::UpdateCapturing(field, error));
    vtkImageData* out = field->GetOutput();
    int ext[6];
    out->GetExtent(ext);
    auto* values = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("density"));
    MINIBAY_CHECK(values);
    const size_t n = static_cast<size_t>(values->GetNumberOfValues());
    std::vector<float> naive(n);
    minibay::CloudModel(field->GetNoiseParameters(), field->GetClouds())
      .BakeNaive(0.0, 100.0, ext, naive.data());
    MINIBAY_CHECK(std::memcmp(naive.data(), values->GetPointer(0), n * sizeof(float)) == 0);
    // And a piece far from most clouds equals its part of the whole.
    vtkNew<vtkMiniBayCloudFieldSource> piece;
    piece->SetNumberOfClouds(400);
    piece->SetVoxelSize(100.0);
    piece->SetSeed(5);
    MINIBAY_CHECK(minibay_test::UpdateCapturing(piece, error, 3, 8));
    int pext[6];
    piece->GetOutput()->GetExtent(pext);
    auto* pv = vtkFloatArray::SafeDownCast(piece->GetOutput()->GetPointData()->GetArray("density"));
    MINIBAY_CHECK(pv);
    size_t m = 0;
    for (int k = pext[4]; k <= pext[5]; ++k)
    {
      for (int j = pext[2]; j <= pext[3]; ++j)
      {
        for (int i = pext[0]; i <= pext[1]; ++i)
        {
          const size_t w = (static_cast<size_t>(k - ext[4]) * (ext[3] - ext[2] + 1) + (j - ext[2])) *
              (ext[1] - ext[0] + 1) + (i - ext[0]);
          MINIBAY_CHECK(pv->GetValue(static_cast<vtkIdType>(m++)) == naive[w]);
        }
      }
    }
  }
  return EXIT_SUCCESS;
}
