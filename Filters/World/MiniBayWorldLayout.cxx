// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWorldLayout.h"

#include "MiniBayElevationModel.h"
#include "MiniBayMercator.h"
#include "MiniBayTiles.h"
#include "vtkMiniBayFrame.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace minibay
{
namespace
{
void LonLatBounds(const TileKey& key, double box[4])
{
  TileBounds(key.X, key.Y, key.Z, box);
}

bool Overlap(const double a[4], const double b[4])
{
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

/// The tile's width in meters at its centre latitude.
double TileWidth(const TileKey& key)
{
  double box[4];
  LonLatBounds(key, box);
  const double lat = 0.5 * (box[1] + box[3]);
  return mercator::EarthCircumference * std::cos(lat * mercator::Pi / 180.0) /
    static_cast<double>(std::uint64_t(1) << key.Z);
}
}

//------------------------------------------------------------------------------
WorldLayout::WorldLayout(std::shared_ptr<const ElevationModel> model, const double box[4],
  const double origin[3], const std::vector<TileKey>& cityTiles, int gridSize)
  : Model(std::move(model))
  , GridSize(std::max(gridSize, 1))
{
  std::copy(box, box + 4, this->Box);
  std::copy(origin, origin + 3, this->Origin);
  for (int z = 0; z <= MaxLeafZoom; ++z)
  {
    const TileRange r = TilesForBox(this->Box, z);
    if (r.XMax - r.XMin + 1 > MaxRootsPerSide || r.YMax - r.YMin + 1 > MaxRootsPerSide)
    {
      break;
    }
    this->RootZoom = z;
  }
  const TileRange r = TilesForBox(this->Box, this->RootZoom);
  for (int y = r.YMin; y <= r.YMax; ++y)
  {
    for (int x = r.XMin; x <= r.XMax; ++x)
    {
      const TileKey key{ this->RootZoom, x, y };
      if (this->InWorld(key))
      {
        this->Roots.push_back(key);
      }
    }
  }
  for (TileKey key : cityTiles)
  {
    for (; key.Z >= 0 && this->CityCodes.insert(key.Code()).second; key = key.Parent())
    {
    }
  }
}

//------------------------------------------------------------------------------
double WorldLayout::PostSpacing(const TileKey& key) const
{
  return TileWidth(key) / this->GridSize;
}

//------------------------------------------------------------------------------
double WorldLayout::FinestResolution(const TileKey& key) const
{
  double tile[4];
  LonLatBounds(key, tile);
  double finest = 0.0;
  for (int i = 0; this->Model && i < this->Model->GetNumberOfSources(); ++i)
  {
    double source[4];
    this->Model->GetSourceBox(i, source);
    const double spacing = this->Model->GetSourceSpacing(i);
    if (spacing > 0.0 && Overlap(tile, source) && (finest == 0.0 || spacing < finest))
    {
      finest = spacing;
    }
  }
  return finest;
}

//------------------------------------------------------------------------------
bool WorldLayout::HasCity(const TileKey& key) const
{
  if (this->CityCodes.empty())
  {
    return false;
  }
  TileKey k = key;
  while (k.Z > CityZoom)
  {
    k = k.Parent();
  }
  return this->CityCodes.count(k.Code()) > 0;
}

//------------------------------------------------------------------------------
bool WorldLayout::InWorld(const TileKey& key) const
{
  double tile[4];
  LonLatBounds(key, tile);
  return Overlap(tile, this->Box);
}

//------------------------------------------------------------------------------
bool WorldLayout::CanRefine(const TileKey& key) const
{
  if (key.Z >= MaxLeafZoom || !this->InWorld(key))
  {
    return false;
  }
  if (key.Z < CityZoom && this->HasCity(key))
  {
    return true;
  }
  const double finest = this->FinestResolution(key);
  return finest > 0.0 && this->PostSpacing(key) > finest;
}

//------------------------------------------------------------------------------
double WorldLayout::GeometricError(const TileKey& key) const
{
  const double terrain = TerrainErrorFactor * this->PostSpacing(key);
  if (key.Z < CityZoom && this->HasCity(key))
  {
    return std::max(terrain, TileWidth(key) / CityErrorDivisor);
  }
  return terrain;
}

//------------------------------------------------------------------------------
void WorldLayout::Bounds(const TileKey& key, double bounds[6]) const
{
  {
    std::lock_guard<std::mutex> lock(this->BoundsMutex);
    auto it = this->BoundsCache.find(key.Code());
    if (it != this->BoundsCache.end())
    {
      std::copy(it->second.begin(), it->second.end(), bounds);
      return;
    }
  }
  this->ComputeBounds(key, bounds);
  std::lock_guard<std::mutex> lock(this->BoundsMutex);
  this->BoundsCache[key.Code()] = std::vector<double>(bounds, bounds + 6);
}

//------------------------------------------------------------------------------
void WorldLayout::ComputeBounds(const TileKey& key, double bounds[6]) const
{
  constexpr int samples = 17;
  double mb[4];
  key.MercatorBounds(mb);
  double low = std::numeric_limits<double>::max();
  double high = std::numeric_limits<double>::lowest();
  for (int j = 0; j < samples; ++j)
  {
    const double lat = mercator::LatFromY(mb[1] + (mb[3] - mb[1]) * j / (samples - 1));
    for (int i = 0; i < samples; ++i)
    {
      const double lon = mercator::LngFromX(mb[0] + (mb[2] - mb[0]) * i / (samples - 1));
      double h = 0.0;
      if (!this->Model || !this->Model->Height(lon, lat, h))
      {
        h = 0.0;
      }
      low = std::min(low, h);
      high = std::max(high, h);
    }
  }
  const double margin = 0.75 * TileWidth(key) / (samples - 1);
  low -= margin;
  high += margin + (this->HasCity(key) ? BuildingHeightBound : 0.0);
  double box[4];
  LonLatBounds(key, box);
  bounds[0] = bounds[2] = bounds[4] = std::numeric_limits<double>::max();
  bounds[1] = bounds[3] = bounds[5] = std::numeric_limits<double>::lowest();
  for (int c = 0; c < 8; ++c)
  {
    const double lla[3] = { box[(c & 1) ? 2 : 0], box[(c & 2) ? 3 : 1], (c & 4) ? high : low };
    double xyz[3] = { 0, 0, 0 };
    vtkMiniBayFrame::GeographicToScene(this->Origin, lla, xyz);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], xyz[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], xyz[a]);
    }
  }
}

//------------------------------------------------------------------------------
TileErrorModel WorldLayout::ErrorModel() const
{
  TileErrorModel m;
  m.Roots = this->Roots;
  m.Bounds = [this](const TileKey& k, double b[6]) { this->Bounds(k, b); };
  m.GeometricError = [this](const TileKey& k) { return this->GeometricError(k); };
  m.CanRefine = [this](const TileKey& k) { return this->CanRefine(k); };
  return m;
}
}
