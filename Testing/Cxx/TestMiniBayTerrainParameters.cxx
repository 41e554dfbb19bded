// SPDX-License-Identifier: BSD-3-Clause
// The terrain's parameter tables (MiniBayTerrainParameters.h) against
// the ParaView XML (Plugin/MiniBayTerrain.xml: the reader, the source and
// the LOD proxies) and the classes: each property the table names has its default and
// range domain, every one-value property with a range domain is in the
// table, and the source starts at the defaults and clamps to the ranges.
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayTerrainParameters.h>
#include <vtkMiniBayTerrainLOD.h>
#include <vtkMiniBayTerrainSource.h>
#include <vtkNew.h>

#include <cstdlib>

int TestMiniBayTerrainParameters(int, char*[])
{
  using namespace minibay::test;
  namespace T = minibay::TerrainSourceParameters;
  namespace L = minibay::TerrainLODParameters;
  auto xml = ReadPluginXML("MiniBayTerrain.xml");
  MINIBAY_CHECK(xml);
  int errors = CheckTable("TerrainSourceParameters", T::All) +
    CheckTable("TerrainLODParameters", L::All);
  errors += CheckProxy(xml, "MiniBayTerrainReader", Properties(T::All));
  errors += CheckProxy(xml, "MiniBayTerrainSource", Properties(T::All));
  errors += CheckProxy(xml, "MiniBayTerrainLOD", Properties(L::All));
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

  vtkNew<vtkMiniBayTerrainLOD> lod;
  MINIBAY_CHECK(lod->GetTargetTriangleCount() == L::TargetTriangleCount.IntDefault());
  lod->SetTargetTriangleCount(0);
  MINIBAY_CHECK(lod->GetTargetTriangleCount() == static_cast<vtkIdType>(L::TargetTriangleCount.Min));
  return EXIT_SUCCESS;
}
