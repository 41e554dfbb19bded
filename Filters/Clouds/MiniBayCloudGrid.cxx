// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCloudGrid.h"

#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>

#include <tbb/task_arena.h>

#include <mutex>

namespace minibay
{
void InitializeOpenVDB()
{
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

openvdb::FloatGrid::Ptr MakeDensityGrid(const float* data, const int extent[6],
  const double origin[3], const double spacing[3], const double* direction,
  const std::string& name, int threads)
{
  InitializeOpenVDB();
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(0.0f);
  grid->setName(name);
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);

  bool identity = true;
  if (direction)
  {
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        identity = identity && direction[3 * r + c] == (r == c ? 1.0 : 0.0);
      }
    }
  }
  openvdb::math::Transform::Ptr xform;
  if (identity && spacing[0] == spacing[1] && spacing[1] == spacing[2])
  {
    xform = openvdb::math::Transform::createLinearTransform(spacing[0]);
    xform->postTranslate(openvdb::Vec3d(origin[0], origin[1], origin[2]));
  }
  else
  {
    // OpenVDB maps row vectors: world = index * M, translation in the last row.
    openvdb::Mat4d m = openvdb::Mat4d::identity();
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = direction ? direction[3 * c + r] : (r == c ? 1.0 : 0.0);
        m[r][c] = d * spacing[r];
      }
      m[3][r] = origin[r];
    }
    xform = openvdb::math::Transform::createLinearTransform(m);
  }
  grid->setTransform(xform);

  if (!data || extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    return grid;
  }
  const openvdb::CoordBBox bbox(openvdb::Coord(extent[0], extent[2], extent[4]),
    openvdb::Coord(extent[1], extent[3], extent[5]));
  // Dense only reads here; it has no const-data constructor.
  const openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(
    bbox, const_cast<float*>(data));
  auto fill = [&] {
    openvdb::tools::copyFromDense(dense, *grid, 0.0f);
    openvdb::tools::prune(grid->tree());
  };
  if (threads > 0)
  {
    tbb::task_arena arena(threads);
    arena.execute(fill);
  }
  else
  {
    fill();
  }
  return grid;
}

openvdb::FloatGrid::Ptr MakeDensityGrid(
  const float* data, const int extent[6], double voxelSize, const std::string& name, int threads)
{
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double spacing[3] = { voxelSize, voxelSize, voxelSize };
  return MakeDensityGrid(data, extent, origin, spacing, nullptr, name, threads);
}
}
