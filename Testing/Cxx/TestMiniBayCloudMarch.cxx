// SPDX-License-Identifier: BSD-3-Clause
// The cloud march's plain C++ core (MiniBayCloudMarch): the uniform table
// against the shaders' declarations, the opacity per voxel against the
// formula the command line used before, and the steps setter.
#include "MiniBayTestUtilities.h"

#include <MiniBayCloudMarch.h>
#include <vtkMatrix4x4.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace
{
// name -> GLSL type of every `uniform <type> <name>;` of a shader file.
std::map<std::string, std::string> Uniforms(const std::string& path)
{
  std::ifstream in(path);
  std::map<std::string, std::string> out;
  const std::regex decl(R"(^\s*uniform\s+(\w+)\s+(\w+)\s*;)");
  std::string line;
  while (std::getline(in, line))
  {
    std::smatch m;
    if (std::regex_search(line, m, decl))
    {
      out[m[2]] = m[1];
    }
  }
  return out;
}

const char* GlslType(int type)
{
  switch (type)
  {
    case minibay::CloudUniform::Int:
      return "int";
    case minibay::CloudUniform::Float:
      return "float";
    case minibay::CloudUniform::Vec2:
      return "vec2";
    case minibay::CloudUniform::Vec3:
      return "vec3";
    case minibay::CloudUniform::Vec4:
      return "vec4";
    default:
      return "mat4";
  }
}

// A 41^3 grid of 25 m voxels at the origin, seen from 5 km south.
minibay::CloudMarchScene MakeScene()
{
  minibay::CloudMarchScene scene;
  const int extent[6] = { 0, 40, 0, 40, 0, 40 };
  std::copy(extent, extent + 6, scene.Extent);
  vtkMatrix4x4::Identity(scene.IndexToPhysical);
  vtkMatrix4x4::Identity(scene.PhysicalToIndex);
  for (int k = 0; k < 3; ++k)
  {
    scene.IndexToPhysical[5 * k] = 25.0;
    scene.PhysicalToIndex[5 * k] = 1.0 / 25.0;
  }
  vtkMatrix4x4::Identity(scene.ModelToWorld);
  // A simple perspective-free world -> NDC: scale by 1/2000 and look down -z.
  vtkMatrix4x4::Identity(scene.WorldToNdc);
  for (int k = 0; k < 3; ++k)
  {
    scene.WorldToNdc[5 * k] = 1.0 / 2000.0;
    scene.WorldToNdc[4 * k + 3] = -0.5;
  }
  const int viewport[4] = { 0, 0, 320, 240 };
  std::copy(viewport, viewport + 4, scene.Viewport);
  const double sun[3] = { 0.0, 0.0, 1.0 };
  std::copy(sun, sun + 3, scene.SunDir);
  scene.SunRadiance[0] = scene.SunRadiance[1] = scene.SunRadiance[2] = 1.0;
  return scene;
}
}

int TestMiniBayCloudMarch(int, char*[])
{
  // 1. Every uniform of the table is declared by the shaders with its type,
  // and every uniform the shaders declare is set: from the table, as a
  // sampler, or by vtkMiniBayAtmosphere::SetCloudUniforms (the haze).
  const std::string shaders = std::string(MINIBAY_SOURCE_DIR) + "/Shaders/";
  std::map<std::string, std::string> declared = Uniforms(shaders + "MiniBayCloudFS.glsl");
  const std::map<std::string, std::string> vertex = Uniforms(shaders + "MiniBayCloudVS.glsl");
  declared.insert(vertex.begin(), vertex.end());
  MINIBAY_CHECK(declared.size() > 40);
  std::set<std::string> set;
  for (const minibay::CloudUniform& u : minibay::CloudMarchUniforms())
  {
    MINIBAY_CHECK(set.insert(u.Name).second);
    MINIBAY_CHECK(u.Offset + (u.Type == minibay::CloudUniform::Mat4 ? 16 * sizeof(double) : 0) <=
      sizeof(minibay::CloudMarchParameters));
    MINIBAY_CHECK(!(u.FromInt && (u.Type == minibay::CloudUniform::Int ||
                                  u.Type == minibay::CloudUniform::Mat4)));
    if (declared.count(u.Name) == 0 || declared[u.Name] != GlslType(u.Type))
    {
      std::cerr << "uniform " << u.Name << " (" << GlslType(u.Type)
                << ") is not declared so by the cloud shaders\n";
      return EXIT_FAILURE;
    }
  }
  for (const char* name : minibay::CloudMarchSamplers())
  {
    MINIBAY_CHECK(set.insert(name).second);
    MINIBAY_CHECK(declared.count(name) == 1 && declared[name].rfind("sampler", 0) == 0);
  }
  for (const char* name :
    { "hazeDensity", "hazeColor", "hazeFalloff", "hazeEye", "hazeCenterZ", "hazeEyeZ" })
  {
    MINIBAY_CHECK(set.insert(name).second);
  }
  for (const auto& d : declared)
  {
    if (set.count(d.first) == 0)
    {
      std::cerr << "the shaders declare uniform " << d.first << ", which nothing sets\n";
      return EXIT_FAILURE;
    }
  }

  // 2. Opacity per voxel: the mapper's property gives the extinction the
  // command line computed before, -ln(1 - opacity) / voxel * radius per
  // reference length (the radius).
  const minibay::CloudMarchScene scene = MakeScene();
  for (const double opacity : { 0.0, 0.3, 0.8, 0.95, 1.0 })
  {
    for (const double radius : { 0.0, 300.0, 700.0 })
    {
      vtkNew<vtkMiniBayCloudMapper> mapper;
      mapper->SetReferenceLength(radius);
      mapper->UseOpacityPerVoxelOn();
      mapper->SetOpacityPerVoxel(opacity);
      minibay::CloudMarchParameters p{};
      std::string error;
      MINIBAY_CHECK(minibay::ComputeCloudMarch(mapper->GetMarchSettings(), scene, p, error));
      const double length = radius > 0.0 ? radius : p.Radius;
      const double old = -std::log(1.0 - std::min(opacity, 0.999999)) / 25.0 * length;
      MINIBAY_CHECK_NEAR(p.Extinction, old / length, 1e-12 * (1.0 + old / length));
      // The same extinction given per reference length.
      mapper->UseOpacityPerVoxelOff();
      mapper->SetExtinction(old);
      minibay::CloudMarchParameters q{};
      MINIBAY_CHECK(minibay::ComputeCloudMarch(mapper->GetMarchSettings(), scene, q, error));
      MINIBAY_CHECK(static_cast<float>(p.Extinction) == static_cast<float>(q.Extinction));
    }
  }
  {
    vtkNew<vtkMiniBayCloudMapper> mapper;
    MINIBAY_CHECK(!mapper->GetUseOpacityPerVoxel());
    MINIBAY_CHECK(mapper->GetOpacityPerVoxel() == 0.8);
    mapper->SetOpacityPerVoxel(1.5);
    MINIBAY_CHECK(mapper->GetOpacityPerVoxel() == 1.0);
  }

  // 3. Steps: StepFraction = 2 / steps, as the command line set it.
  {
    vtkNew<vtkMiniBayCloudMapper> mapper;
    MINIBAY_CHECK(mapper->GetSteps() == 100 && mapper->GetStepFraction() == 0.02);
    for (const int steps : { 1, 7, 37, 100, 256, 65536 })
    {
      mapper->SetSteps(steps);
      MINIBAY_CHECK(mapper->GetStepFraction() == 2.0 / steps);
      MINIBAY_CHECK(mapper->GetSteps() == steps);
    }
    mapper->SetSteps(0);
    MINIBAY_CHECK(mapper->GetSteps() == 1);
  }

  // 4. The march's validation, as the mapper reports it.
  {
    minibay::CloudMarchSettings s;
    minibay::CloudMarchParameters p{};
    std::string error;
    MINIBAY_CHECK(minibay::ComputeCloudMarch(s, scene, p, error));
    MINIBAY_CHECK_NEAR(p.StepSize, 0.02 * p.Radius, 1e-12 * p.Radius);
    MINIBAY_CHECK(p.GridDims[0] == 41 && p.OccupancyDims[0] == 6 && p.BlockSize == 8);
    s.StepFraction = 0.0;
    MINIBAY_CHECK(!minibay::ComputeCloudMarch(s, scene, p, error));
    MINIBAY_CHECK(error.find("StepFraction must be > 0") == 0);
    s.StepFraction = 0.02;
    s.MaximumNumberOfSteps = 70000;
    MINIBAY_CHECK(!minibay::ComputeCloudMarch(s, scene, p, error));
    MINIBAY_CHECK(error.find("MaximumNumberOfSteps must be in [1, 65536]") == 0);
  }

  // 5. Occupancy: one non-zero voxel marks the blocks whose trilinear reads touch it.
  {
    const int dims[3] = { 20, 20, 20 };
    std::vector<float> values(20 * 20 * 20, 0.0f);
    values[(7 * 20 + 7) * 20 + 7] = 1.0f; // voxel 7: read by blocks 1 and 0
    const std::vector<unsigned char> occ = minibay::CloudOccupancy(values.data(), dims);
    int blocks[3];
    minibay::CloudOccupancyDims(dims, blocks);
    MINIBAY_CHECK(occ.size() == static_cast<size_t>(blocks[0] * blocks[1] * blocks[2]));
    int marked = 0;
    for (unsigned char c : occ)
    {
      marked += c == 255 ? 1 : 0;
    }
    MINIBAY_CHECK(marked == 8 && occ[0] == 255);
  }
  return EXIT_SUCCESS;
}
