// SPDX-License-Identifier: BSD-3-Clause
// Shared by the world scene tests: find the data, build a scene file of the
// world, project lon/lat into the picture, classify its pixels.
#ifndef TestMiniBayWorldSceneUtilities_h
#define TestMiniBayWorldSceneUtilities_h

#include "MiniBayRenderTestUtilities.h"
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayWorldSection.h"

#include <vtkActor2DCollection.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMiniBayFrame.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

namespace minibay_test
{
/// Whether the whole Bay's data is there (SRTM tiles, USGS quads, z14 tiles); a message when not.
inline bool HaveWorldData()
{
  const std::string srtm = Env("MINIBAY_SRTM_DIR"), dem = Env("MINIBAY_DEM_DIR"),
                    osm = Env("MINIBAY_OSM_DIR");
  const bool ok = FileExists(srtm + "/N37W123.hgt") && FileExists(srtm + "/N38W123.hgt") &&
    FileExists(dem + "/sf_north.dem") && FileExists(osm + "/tiles/14/2620/6333.pbf");
  if (!ok)
  {
    std::cerr << "world data not found (MINIBAY_SRTM_DIR, MINIBAY_DEM_DIR, MINIBAY_OSM_DIR); skipping\n";
  }
  return ok;
}

/// Data/scenes/<name> of the source tree.
inline std::string SceneFile(const std::string& name)
{
  return Env("MINIBAY_SOURCE_DIR") + "/Data/scenes/" + name;
}

/// A scene loaded and built in a window of w x h (null after a message on failure).
inline std::unique_ptr<minibay::Scene> BuildWorldScene(const std::string& file, int w, int h)
{
  auto scene = std::unique_ptr<minibay::Scene>(new minibay::Scene);
  try
  {
    scene->Load(file);
    scene->Build(w, h);
  }
  catch (const minibay::SceneError& e)
  {
    std::cerr << e.what() << "\n";
    return nullptr;
  }
  for (const std::string& warning : scene->GetContext().Warnings)
  {
    std::cout << "warning: " << warning << "\n";
  }
  return scene;
}

/// The display pixel of lon/lat on the scene's ground; false when it is off the picture.
inline bool ProjectGround(minibay::Scene& scene, double lon, double lat, int& x, int& y)
{
  const double lla[3] = { lon, lat, 0.0 };
  double p[3];
  minibay::SceneContext& ctx = scene.GetContext();
  if (!ctx.Frame->GeographicToScene(lla, p) || !ctx.TerrainHeight ||
    !ctx.TerrainHeight(p[0], p[1], p[2]))
  {
    return false;
  }
  vtkRenderer* ren = scene.GetRenderer();
  ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  x = static_cast<int>(std::floor(d[0]));
  y = static_cast<int>(std::floor(d[1]));
  const int* size = scene.GetRenderWindow()->GetSize();
  return x >= 0 && y >= 0 && x < size[0] && y < size[1];
}

/// The RGB of a grabbed pixel.
inline void Pixel(vtkImageData* image, int x, int y, int rgb[3])
{
  auto* a = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = a->GetNumberOfComponents();
  const vtkIdType i = static_cast<vtkIdType>(y) * image->GetDimensions()[0] + x;
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = a->GetValue(i * nc + c);
  }
}

/**
 * Water-colored: the terrain's water (0.17, 0.39, 0.58) lit by the sun is
 * blue well above red and above green; land (grass, scrub, rock, the city's
 * grey) is not.
 */
inline bool IsWater(const int rgb[3])
{
  return rgb[2] > rgb[0] + 60 && rgb[2] > rgb[1] + 20;
}

/// The "© OpenStreetMap contributors" credit among the renderer's 2D actors, or null.
inline vtkTextActor* FindCredit(vtkRenderer* renderer)
{
  vtkActor2DCollection* actors = renderer->GetActors2D();
  actors->InitTraversal();
  while (vtkActor2D* a = actors->GetNextActor2D())
  {
    auto* t = vtkTextActor::SafeDownCast(a);
    if (t && t->GetInput() && std::string(t->GetInput()) == "\xC2\xA9 OpenStreetMap contributors")
    {
      return t;
    }
  }
  return nullptr;
}

/// Fraction of the picture drawn by geometry north of `lat` and above `alt` meters (from the depth buffer).
inline double FractionNorthOf(minibay::Scene& scene, double lat, double alt)
{
  vtkRenderWindow* win = scene.GetRenderWindow();
  vtkRenderer* ren = scene.GetRenderer();
  win->Render();
  const int* size = win->GetSize();
  const int w = size[0], h = size[1];
  vtkNew<vtkFloatArray> depth;
  win->GetZbufferData(0, 0, w - 1, h - 1, depth);
  const double* origin = scene.GetContext().Frame->GetOrigin();
  long long north = 0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const double z = depth->GetValue(static_cast<vtkIdType>(y) * w + x);
      if (z >= 0.999999)
      {
        continue; // the sky
      }
      ren->SetDisplayPoint(x + 0.5, y + 0.5, z);
      ren->DisplayToWorld();
      const double* p = ren->GetWorldPoint();
      const double xyz[3] = { p[0] / p[3], p[1] / p[3], p[2] / p[3] };
      double lla[3];
      if (vtkMiniBayFrame::SceneToGeographic(origin, xyz, lla) && lla[1] > lat && lla[2] > alt)
      {
        ++north;
      }
    }
  }
  return static_cast<double>(north) / (static_cast<double>(w) * h);
}
}

#endif
