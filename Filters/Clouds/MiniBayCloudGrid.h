// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudGrid.h
 * @brief Dense float volumes to sparse OpenVDB fog-volume grids (and back).
 *
 * Shared by vtkMiniBayCloudSource, vtkMiniBayVDBWriter and vtkMiniBayVDBReader.
 * VTK's x-fastest point layout is OpenVDB's tools::Dense LayoutXYZ, and a VTK
 * structured index (i, j, k) is the grid's index coordinate, so extents stay
 * global both ways.
 */
#ifndef MiniBayCloudGrid_h
#define MiniBayCloudGrid_h

#include <openvdb/openvdb.h>

#include <string>

namespace minibay
{
/// openvdb::initialize(), once per process (thread-safe).
void InitializeOpenVDB();

/**
 * A FloatGrid named `name`, class fog volume, background 0, holding `data`
 * (x fastest) over `extent` with a linear transform: world = origin +
 * direction * (index * spacing). Voxels equal to 0 are left inactive and
 * constant tiles pruned. `threads` > 0 limits TBB's threads. `data` may be
 * null for an empty extent. `direction` (row-major 3x3) may be null (identity).
 */
openvdb::FloatGrid::Ptr MakeDensityGrid(const float* data, const int extent[6],
  const double origin[3], const double spacing[3], const double* direction,
  const std::string& name, int threads = 0);

/// The same with a uniform voxel size and the origin at the scene origin.
openvdb::FloatGrid::Ptr MakeDensityGrid(
  const float* data, const int extent[6], double voxelSize, const std::string& name, int threads = 0);
}

#endif
