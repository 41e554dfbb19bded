// SPDX-License-Identifier: BSD-3-Clause
// Every proxy of the ParaView XML (Plugin/MiniBay*.xml) with a one-value
// property that has a range domain is checked against a parameter table by
// one of the tables' tests; a new proxy with ranges needs its table and its
// check (MiniBayParameterXMLCheck.h) before this passes.
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

int TestMiniBayParameterCoverage(int, char*[])
{
  using namespace minibay::test;
  // The proxies the tables' tests check (TestMiniBayCloudParameters and
  // TestMiniBay{Terrain,Models,Map,Transit,Stylized}Parameters).
  const std::set<std::string> checked = { "MiniBayCloudSource", "MiniBayCloudFieldSource",
    "MiniBayVDBReader", "MiniBayCloudVolumeRepresentation", "MiniBayTerrainReader",
    "MiniBayTerrainSource", "MiniBayModelPlacement", "MiniBayTrainSource", "MiniBayTrainCars",
    "MiniBayMapLayer", "MiniBayBuildings", "MiniBayDrape", "MiniBayMapLabels", "MiniBayRoadsLOD",
    "MiniBayTerrainLOD", "MiniBayGTFSFeed",
    "MiniBayTransitLines", "MiniBayStylizedRepresentation", "MiniBayLabelsRepresentation" };
  std::set<std::string> found;
  for (const char* file : { "MiniBayClouds.xml", "MiniBayGeolocate.xml", "MiniBayMap.xml",
         "MiniBayModels.xml", "MiniBayRepresentations.xml", "MiniBayScene.xml",
         "MiniBayTerrain.xml", "MiniBayTransit.xml" })
  {
    auto root = ReadPluginXML(file);
    MINIBAY_CHECK(root);
    ProxiesWithRanges(root, found);
  }
  int errors = 0;
  for (const std::string& name : found)
  {
    if (checked.count(name) == 0)
    {
      std::cerr << name << ": has range domains but no parameter table checks it\n";
      ++errors;
    }
  }
  MINIBAY_CHECK(errors == 0);
  MINIBAY_CHECK(found.size() >= 10);
  return EXIT_SUCCESS;
}
