// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayWebGLB.h
 * @brief One 3D Tiles content file: triangle primitives as a binary glTF 2.0
 * (GLB) in memory. Plain C++ (nlohmann-json).
 *
 * The file has one scene, one node and one mesh of one primitive per
 * WebPrimitive (a material each, named after it). Positions are float
 * meters relative to the node's translation (doubles in the JSON, so tile
 * centres far from the tileset's origin keep float precision); glTF's axes
 * (+Y up): a tile builder converts from east-north-up as (E, U, -N), the
 * rotation 3D Tiles undoes when it places glTF content (y-up to z-up).
 * Normals are unit vectors, colors (COLOR_0) linear RGBA as normalized
 * unsigned shorts, indices 32-bit. Accessor bounds are exact (the glTF
 * validator checks them).
 */
#ifndef MiniBayWebGLB_h
#define MiniBayWebGLB_h

#include "MiniBayWebModule.h" // For export macro

#include <cstdint>
#include <string>
#include <vector>

namespace minibay
{
/// One triangle primitive of a tile.
struct WebPrimitive
{
  std::string Name;                ///< the material's name (ground, buildings, roads)
  std::vector<float> Positions;    ///< x y z per vertex, glTF axes, meters
  std::vector<float> Normals;      ///< unit x y z per vertex (empty: none)
  std::vector<std::uint16_t> Colors; ///< linear r g b a per vertex, 0..65535 (empty: none)
  std::vector<std::uint32_t> Indices; ///< three per triangle
  float BaseColor[4] = { 1, 1, 1, 1 }; ///< linear RGBA
  float Roughness = 0.9f;
};

/// Linear value of an sRGB component in [0, 1] (the glTF colors are linear).
MINIBAYWEB_EXPORT double SrgbToLinear(double c);

/**
 * The GLB bytes of `primitives` (empty ones left out) under one node at
 * `translation` (glTF axes). Throws std::invalid_argument when a primitive's
 * arrays disagree in size or an index is out of range.
 */
MINIBAYWEB_EXPORT std::vector<char> MakeGLB(const std::vector<WebPrimitive>& primitives,
  const double translation[3], const std::string& generator);
}

#endif
