// SPDX-License-Identifier: BSD-3-Clause
// `minibay render` of Testing/Web/downtown.json at the size the export gives
// the page (640 x 360), for the page test to compare with
// (PageScreenshot.mjs): web/render.png as rendered, and web/render-mask.png
// with the same tiles drawn flat, buildings red and the rest black (the
// page's "mask" style), so the building masks of the two do not depend on
// lighting. Fixture web_render; skips (125) without the world's data.
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayWorldSection.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <filesystem>
#include <iostream>

namespace
{
/// Draws a tile actor flat: red for buildings (their cell data BuildingId), black otherwise.
bool PaintMask(vtkActor* actor)
{
  auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
  const bool building = data && data->GetCellData()->GetArray("BuildingId");
  actor->GetMapper()->ScalarVisibilityOff();
  vtkProperty* p = actor->GetProperty();
  p->LightingOff();
  p->SetColor(building ? 1.0 : 0.0, 0.0, 0.0);
  p->SetAmbientColor(building ? 1.0 : 0.0, 0.0, 0.0);
  return building;
}
}

int TestMiniBayWebRenderMasks(int, char*[])
{
  using minibay_test::Env;
  using minibay_test::FileExists;
  if (!FileExists(Env("MINIBAY_SRTM_DIR") + "/N37W123.hgt") ||
    !FileExists(Env("MINIBAY_DEM_DIR") + "/sf_north.dem") ||
    !FileExists(Env("MINIBAY_OSM_DIR") + "/tiles/14/2621/6331.pbf"))
  {
    std::cerr << "world data not found (MINIBAY_SRTM_DIR, MINIBAY_DEM_DIR, MINIBAY_OSM_DIR); skipping\n";
    return minibay_test::Skip;
  }
  std::filesystem::create_directories(minibay_test::Temp("web"));
  minibay::Scene scene;
  try
  {
    scene.Load(Env("MINIBAY_SOURCE_DIR") + "/Testing/Web/downtown.json");
    scene.Build(640, 360);
    scene.RenderToPNG(minibay_test::Temp("web/render.png"));
    vtkMiniBayWorld* world = scene.FindSection<minibay::WorldSection>()->GetWorld();
    MINIBAY_CHECK(world != nullptr);
    vtkNew<vtkPropCollection> shown;
    world->GetShownActors(shown);
    int buildings = 0;
    shown->InitTraversal();
    while (vtkProp* prop = shown->GetNextProp())
    {
      if (auto* actor = vtkActor::SafeDownCast(prop))
      {
        buildings += PaintMask(actor) ? 1 : 0;
      }
    }
    std::cout << shown->GetNumberOfItems() << " tile actors, " << buildings << " of buildings\n";
    MINIBAY_CHECK(buildings > 0);
    scene.GetRenderer()->GradientBackgroundOff();
    scene.GetRenderer()->SetBackground(0, 0, 0);
    scene.RenderToPNG(minibay_test::Temp("web/render-mask.png"));
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
