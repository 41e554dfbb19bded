// SPDX-License-Identifier: BSD-3-Clause
// The terrain source's parameter table (MiniBayTerrainParameters.h) against
// the ParaView XML (Plugin/MiniBayTerrain.xml: the reader and the source
// proxies) and the source: each property the table names has its default and
// range domain, every one-value property with a range domain is in the
// table, and the source starts at the defaults and clamps to the ranges.
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayTerrainParameters.h>
#include <vtkMiniBayTerrainSource.h>
#include <vtkNew.h>

#include <cstdlib>

int TestMiniBayTerrainParameters(int, char*[])
{
  using namespace minibay::test;
  namespace T = minibay::TerrainSourceParameters;
  auto xml = ReadPluginXML("MiniBayTerrain.xml");
  MINIBAY_CHECK(xml);
  int errors = CheckTable("TerrainSourceParameters", T::All);
  errors += CheckProxy(xml, "MiniBayTerrainReader", Properties(T::All));
  errors += CheckProxy(xml, "MiniBayTerrainSource", Properties(T::All));
  MINIBAY_CHECK(errors == 0);

  vtkNew<vtkMiniBayTerrainSource> s;
  MINIBAY_CHECK(s->GetTargetTriangleCount() == T::TargetTriangleCount.IntDefault());
  MINIBAY_CHECK(s->GetSeaLevel() == T::SeaLevel.Default);
  s->SetTargetTriangleCount(-5);
  MINIBAY_CHECK(s->GetTargetTriangleCount() == 0);
  s->SetTargetTriangleCount(static_cast<vtkIdType>(4e9));
  MINIBAY_CHECK(s->GetTargetTriangleCount() == static_cast<vtkIdType>(T::TargetTriangleCount.Max));
  s->SetSeaLevel(-1e4);
  MINIBAY_CHECK(s->GetSeaLevel() == T::SeaLevel.Min);
  return EXIT_SUCCESS;
}
