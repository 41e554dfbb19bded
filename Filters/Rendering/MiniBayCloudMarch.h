// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudMarch.h
 * @brief The cloud ray march's parameters, computed without OpenGL.
 *
 * vtkMiniBayCloudMapper draws in three named steps: ComputeCloudMarch() turns
 * the mapper's settings and the scene (grid, volume matrix, camera, viewport,
 * sun) into CloudMarchParameters, everything one frame's rays depend on;
 * CloudOccupancy() marks the empty-space skipping blocks of the grid; and
 * the GL code uploads the textures and sets every uniform of
 * CloudMarchUniforms(), one table naming each uniform of
 * Shaders/MiniBayCloudFS.glsl (and quadRect of MiniBayCloudVS.glsl) and the
 * field of CloudMarchParameters it comes from. The CPU reference march of the
 * tests and vtkMiniBayCloudShadowMap read the same parameters; a test checks
 * the table against the shader's declarations.
 */
#ifndef MiniBayCloudMarch_h
#define MiniBayCloudMarch_h

#include "MiniBayRenderingModule.h" // For export macro

#include "MiniBayCloudMapperParameters.h" // For the settings' defaults

#include <cstddef> // For std::size_t
#include <string>  // For the error message
#include <vector>  // For the tables

namespace minibay
{
/// Side, in trilinear cells, of the empty-space skipping blocks.
constexpr int CloudBlockSize = 8;

/// The mapper's settings a march depends on (vtkMiniBayCloudMapper's properties, same units
/// and defaults).
struct CloudMarchSettings
{
  int BoundsShape = 0; ///< 0 sphere, 1 box
  double ReferenceLength = CloudMapperParameters::ReferenceLength.Default;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 };
  bool ClampColorToOpacity = false;
  double StepFraction = 2.0 / CloudMapperParameters::Steps.Default;
  int MaximumNumberOfSteps = CloudMapperParameters::MaximumNumberOfSteps.IntDefault();
  double OpacityThreshold = CloudMapperParameters::OpacityThreshold.Default;
  double Extinction = CloudMapperParameters::Extinction.Default;
  bool UseOpacityPerVoxel = false;
  double OpacityPerVoxel = CloudMapperParameters::OpacityPerVoxel.Default;
  double CloudColor[3] = { 1.0, 1.0, 1.0 };
  double SkyColor[3] = { 0.62, 0.72, 0.86 };
  double Ambient = CloudMapperParameters::Ambient.Default;
  int LightingMode = 0;
  double LightOffset = CloudMapperParameters::LightOffset.Default;
  double ShadowDensityRange = CloudMapperParameters::ShadowDensityRange.Default;
  int LightSteps = CloudMapperParameters::LightSteps.IntDefault();
  double LightMarchLength = CloudMapperParameters::LightMarchLength.Default;
  double ForwardG = CloudMapperParameters::ForwardG.Default;
  double BackwardG = CloudMapperParameters::BackwardG.Default;
  double ForwardWeight = CloudMapperParameters::ForwardWeight.Default;
  int ScatterOctaves = CloudMapperParameters::ScatterOctaves.IntDefault();
  bool Dithering = true;
  int DitherFrame = 0; ///< the dither index of the frame (CloudDitherOffset)
};

/// What a march needs of the scene. Matrices are row-major (VTK's convention).
struct CloudMarchScene
{
  int Extent[6];                ///< the input grid's index extent
  double IndexToPhysical[16];   ///< the grid's
  double PhysicalToIndex[16];   ///< the grid's
  double ModelToWorld[16];      ///< the volume's matrix
  double WorldToNdc[16];        ///< the camera's composite projection
  int Viewport[4];              ///< x, y, width, height in window pixels
  double SunDir[3];             ///< toward the sun, unit
  double SunRadiance[3];        ///< color × intensity
};

/**
 * Everything one frame's rays depend on, as the shader receives it.
 * Matrices are row-major. Lengths are in world units.
 */
struct CloudMarchParameters
{
  double InvViewProj[16];  ///< NDC -> local (world minus Center)
  double LocalToTex[16];   ///< local -> 3D texture coordinates
  double Center[3];        ///< bounding-sphere center, world
  double Radius;           ///< bounding-sphere radius, world units
  int UseBox;
  double TexLo[3], TexHi[3]; ///< the whole grid's box (first, last voxel centers)
  double PieceLo[3], PieceHi[3]; ///< the drawn piece: samples outside are not taken
  double StepSize;         ///< world units
  int MaxSteps;
  double AlphaThreshold;
  double Extinction;       ///< per world unit at density 1
  int LightingMode;
  double SunDir[3], SunRadiance[3], AmbientRadiance[3], CloudColor[3];
  double LightOffset, ShadowDensityRange;
  int LightSteps;
  double LightMarchLength;
  double ForwardG, BackwardG, ForwardWeight;
  int ScatterOctaves;
  double ZLo, ZHi;
  int Viewport[4];         ///< x, y, width, height in window pixels
  double QuadRect[4];      ///< NDC rectangle drawn
  int ClampToAlpha;        ///< ClampColorToOpacity
  int GridDims[3];         ///< the input's dimensions (the 3D texture's)
  double TexSupportLo[3], TexSupportHi[3]; ///< beyond, the trilinear density is 0
  int OccupancyDims[3];    ///< blocks of CloudBlockSize³ cells (CloudOccupancyDims)
  int BlockSize;           ///< CloudBlockSize
  int NoiseSize;           ///< side of the blue-noise mask
  int UseDither;
  double DitherOffset;     ///< CloudDitherOffset of the frame's dither index
  double FragOrigin[2];    ///< window pixel of gl_FragCoord (0, 0) in the target drawn
  double PixelScale;       ///< window pixels per target pixel (1: full resolution)
};

/**
 * Fill `p` (fields only: a zero-initialized `p` keeps zero padding) from the
 * settings and the scene. FragOrigin is the viewport's origin and PixelScale
 * 1 (drawing straight into the frame); the reduced-resolution layer changes
 * both. Returns false with a one-line `error` on bad settings or extents.
 */
MINIBAYRENDERING_EXPORT bool ComputeCloudMarch(const CloudMarchSettings& settings,
  const CloudMarchScene& scene, CloudMarchParameters& p, std::string& error);

/**
 * The temporal dither offset of dither frame `frame`, in [0, 1):
 * fract(frame × 0.618…), the golden-ratio sequence (frame 0: 0). A function
 * of the index alone: a frame's dither depends only on the index its caller
 * gives, never on how many frames were drawn before.
 */
MINIBAYRENDERING_EXPORT double CloudDitherOffset(int frame);

/// Extinction per world unit that gives a voxel of `voxelSize` world units the
/// opacity `opacity` at density 1 (−ln(1 − opacity) / voxelSize, opacity ≤ 0.999999).
MINIBAYRENDERING_EXPORT double CloudExtinctionFromOpacity(double opacity, double voxelSize);

/// Blocks of CloudBlockSize³ trilinear cells along each axis of a grid of `dims` points.
MINIBAYRENDERING_EXPORT void CloudOccupancyDims(const int dims[3], int blocks[3]);

/**
 * Occupancy of the blocks (CloudOccupancyDims, x fastest): 255 where a
 * trilinear read inside the block touches a density > 0, else 0.
 */
MINIBAYRENDERING_EXPORT std::vector<unsigned char> CloudOccupancy(
  const float* values, const int dims[3]);

/// A shader uniform of the march and the CloudMarchParameters field it comes from.
struct CloudUniform
{
  enum Types
  {
    Int,   ///< int field
    Float, ///< double field
    Vec2,  ///< 2 doubles, or 2 ints with FromInt
    Vec3,  ///< 3 doubles, or 3 ints with FromInt
    Vec4,  ///< 4 doubles
    Mat4   ///< 16 doubles, row-major (uploaded column-major)
  };
  const char* Name;   ///< GLSL name
  int Type;           ///< Types
  bool FromInt;       ///< a float vector read from int fields
  std::size_t Offset; ///< offsetof(CloudMarchParameters, field)
};

/// Every uniform the march sets from CloudMarchParameters (samplers and haze are set apart).
MINIBAYRENDERING_EXPORT const std::vector<CloudUniform>& CloudMarchUniforms();

/// The march's samplers (bound to texture units by the GL code).
MINIBAYRENDERING_EXPORT const std::vector<const char*>& CloudMarchSamplers();
}

#endif
