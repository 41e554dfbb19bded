// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCarGlyphs.h
 * @brief Train cars drawn by instancing, for the `trains` and `transit` sections.
 *
 * A car model's parts in the scene's axes (CarModelParts), or a plain box
 * when a scene gives no model (CarBoxPart), each drawn at every car by one
 * vtkGlyph3DMapper (NewCarGlyphMapper): the cars' points carry an
 * `Orientation` quaternion (w, x, y, z), as vtkMiniBayTrainSource and
 * vtkMiniBayGTFSReader make them, so every car is one draw per part. Far
 * cars are drawn as one box each (CarProxyPart: the model's bounds in its
 * average color), sorted by vtkMiniBayCarLOD; every car glyph is scaled by
 * the points' `Scale` array when they have one (the screen-size floor).
 */
#ifndef MiniBayCarGlyphs_h
#define MiniBayCarGlyphs_h

#include <vtkActor.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkDataObject;
class vtkRenderer;

namespace minibay
{
/// One part of a car: its geometry in scene axes and meters, and its base color.
struct CarPart
{
  vtkSmartPointer<vtkPolyData> Shape;
  std::array<double, 3> Color;
};

/**
 * The polydata parts of a glTF car model (+Y up; polydata or a composite of
 * them) turned to scene axes (+Z up, +Y forward) and scaled by `scale`,
 * without their point scalars; each part's color is its `BaseColor` field
 * data (light gray without one).
 */
std::vector<CarPart> CarModelParts(vtkDataObject* model, double scale);

/// A plain car body, 3.2 m wide and 3.6 m high, `length` long on the track, scaled by `scale`.
CarPart CarBoxPart(double length, double scale);

/**
 * One box over the bounds of `parts` (scene axes), in their colors averaged
 * by surface area: a far car, where the model's details are under a pixel.
 */
CarPart CarProxyPart(const std::vector<CarPart>& parts);

/**
 * Add to `cars` one `Tint<i>` RGB byte array per color of `colors`: the
 * color blended `tint` of the way toward the car's `RouteColor`.
 */
void AddCarTints(vtkPolyData* cars, const std::vector<std::array<double, 3>>& colors, double tint);

/// A glyph mapper drawing `shape` unscaled at every input point, turned by its `Orientation`.
vtkSmartPointer<vtkGlyph3DMapper> NewCarGlyphMapper(vtkPolyData* shape);

/// As NewCarGlyphMapper, each glyph scaled by the points' `Scale` array.
vtkSmartPointer<vtkGlyph3DMapper> NewScaledCarGlyphMapper(vtkPolyData* shape);

/// An actor for a car mapper, lit like the models (ModelsSection::ApplyStockLighting), in `renderer`.
vtkSmartPointer<vtkActor> AddCarActor(vtkGlyph3DMapper* mapper, vtkRenderer* renderer);
}

#endif
