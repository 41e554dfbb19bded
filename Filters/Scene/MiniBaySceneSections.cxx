// SPDX-License-Identifier: BSD-3-Clause
// The list of scene-file sections beyond the built-in ones. One line each.
#include "MiniBayScene.h"

#include "MiniBayBuildingsSection.h"
#include "MiniBayCloudsSection.h"
#include "MiniBayHazeSection.h"
#include "MiniBayMapSection.h"
#include "MiniBayModelsSection.h"
#include "MiniBayStyleSection.h"
#include "MiniBayTerrainSection.h"
#include "MiniBayTrainsSection.h"
#include "MiniBayTransitSection.h"
#include "MiniBayWorldSection.h"

namespace minibay
{
std::vector<std::unique_ptr<SceneSection>> MakeSceneSections()
{
  std::vector<std::unique_ptr<SceneSection>> sections;
  sections.emplace_back(new StyleSection);
  sections.emplace_back(new WorldSection);
  sections.emplace_back(new TerrainSection);
  sections.emplace_back(new ModelsSection);
  sections.emplace_back(new TrainsSection);
  sections.emplace_back(new CloudsSection);
  sections.emplace_back(new HazeSection);
  sections.emplace_back(new TransitSection);
  sections.emplace_back(new MapSection);
  sections.emplace_back(new BuildingsSection);
  return sections;
}
}
