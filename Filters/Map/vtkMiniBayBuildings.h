// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayBuildings
 * @brief   building prisms from map footprints, standing on the terrain
 *
 * Input 0: footprints as vtkMiniBayMapLayerReader writes them (one polygon
 * cell per ring; cell data `FeatureId`, `PartId`, `RingId` group the rings of
 * a polygon, its holes included) with a height attribute. Input 1
 * (optional): the terrain (vtkMiniBayTerrainSource), in the same frame.
 *
 * Each footprint polygon becomes one prism: the base level is the lowest
 * terrain point under the footprint (GroundHeight without a terrain), the
 * walls run from base + MinHeightArrayName (`render_min_height`, building
 * parts; 0 where absent) to base + HeightArrayName (`render_height`), in
 * meters above the ground. The lowest terrain point is the minimum of the
 * terrain's own vertices inside the footprint and of the terrain sampled
 * along the footprint's rings every SampleSpacing meters: the terrain is
 * linear between its vertices, so this is within slope × SampleSpacing / 2
 * of the exact minimum.
 *
 * Output: one polydata for the whole city (draw it with one actor). Flat
 * roofs are triangulated once with their holes (vtkContourTriangulator);
 * walls are one quad per footprint edge. Points are duplicated per face so
 * the point `Normals` are flat (walls outward, roof up). A part raised above
 * the ground (min height > 0) gets a floor. Cell data: `BuildingId` (the
 * footprint's FeatureId), `Height` and `MinHeight` (float, m above the
 * base), `Base` (float, the base level z, m) and `HeightKnown` (1, or 0 where the height is missing or equals
 * DefaultHeight, 3.66 m, the tile builder's value for "no height tagged";
 * such buildings are drawn at DefaultHeight).
 *
 * The height columns may be numbers or text: OGR types a whole GeoJSON
 * column as text when one value is not a number, so text is parsed per
 * value ("12", "12.5 m"; metres only).
 *
 * Requirements on the input, with what happens otherwise (all reported in
 * one warning per run naming the features by FeatureId, and in
 * GetWarnings()):
 * - a height is a number in (0, 1000] m (the tallest building is 828 m): any
 *   other value (text that is no number, infinite, negative, zero, 1e30) is
 *   ignored and the footprint drawn at DefaultHeight, as one with no height
 *   (one absurd value would otherwise blow up the city's bounds); a min
 *   height outside [0, 1000] m is taken as 0;
 * - a footprint has at most 2048 vertices over all its rings (the largest in
 *   the San Francisco data has 460): a larger one is simplified, vertices
 *   closer than a tolerance (1 cm, doubled until it fits) merged, so that the
 *   roof's triangulation, quadratic in the vertices (vtkContourTriangulator:
 *   14 s for 50,000), stays bounded (about 25 ms per roof);
 * - the ground search takes at most 100,000 terrain samples along one
 *   footprint's rings (the spacing grows beyond SampleSpacing);
 * - footprints with a non-finite coordinate, fewer than three points, wider
 *   than 10 km on an axis, or a min height not below the height are
 *   skipped and counted in NumberOfSkippedBuildings.
 * Footprints off the terrain are left out and counted apart (not an error).
 * An input without FeatureId treats every polygon as its own footprint.
 *
 * @sa vtkMiniBayMapLayerReader, vtkMiniBayTerrainSource
 */
#ifndef vtkMiniBayBuildings_h
#define vtkMiniBayBuildings_h

#include "MiniBayMapModule.h" // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class vtkAlgorithmOutput;
class vtkStringArray;

class MINIBAYMAP_EXPORT vtkMiniBayBuildings : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayBuildings* New();
  vtkTypeMacro(vtkMiniBayBuildings, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The terrain (input port 1, optional).
  void SetTerrainConnection(vtkAlgorithmOutput* port);
  void SetTerrainData(vtkDataObject* terrain);

  ///@{
  /// Cell array with the height above the ground (m). Default "render_height".
  vtkSetStdStringFromCharMacro(HeightArrayName);
  vtkGetCharFromStdStringMacro(HeightArrayName);
  ///@}

  ///@{
  /// Cell array with the part's bottom above the ground (m). Default "render_min_height".
  vtkSetStdStringFromCharMacro(MinHeightArrayName);
  vtkGetCharFromStdStringMacro(MinHeightArrayName);
  ///@}

  ///@{
  /// Height (m) of footprints with none, and the value that means "unknown". Default 3.66.
  vtkSetClampMacro(DefaultHeight, double, minibay::BuildingsParameters::DefaultHeight.Min,
    minibay::BuildingsParameters::DefaultHeight.Max);
  vtkGetMacro(DefaultHeight, double);
  ///@}

  ///@{
  /// Ground level (m) without a terrain input. Default 0.
  vtkSetMacro(GroundHeight, double);
  vtkGetMacro(GroundHeight, double);
  ///@}

  ///@{
  /// Spacing (m) of the terrain samples along the footprint. Default 2.
  vtkSetClampMacro(SampleSpacing, double, minibay::BuildingsParameters::SampleSpacing.Min,
    minibay::BuildingsParameters::SampleSpacing.Max);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// Counts of the last run.
  vtkGetMacro(NumberOfBuildings, vtkIdType);
  vtkGetMacro(NumberOfSkippedBuildings, vtkIdType);
  /// Footprints left out because no terrain lies under them (not an error).
  vtkGetMacro(NumberOfBuildingsOffTerrain, vtkIdType);
  ///@}

  /// Warnings of the last run (one line each, without the file name).
  void GetWarnings(vtkStringArray* warnings) const;

protected:
  vtkMiniBayBuildings();
  ~vtkMiniBayBuildings() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string HeightArrayName = "render_height";
  std::string MinHeightArrayName = "render_min_height";
  double DefaultHeight = minibay::BuildingsParameters::DefaultHeight.Default;
  double GroundHeight = 0.0;
  double SampleSpacing = minibay::BuildingsParameters::SampleSpacing.Default;
  vtkIdType NumberOfBuildings = 0;
  vtkIdType NumberOfSkippedBuildings = 0;
  vtkIdType NumberOfBuildingsOffTerrain = 0;
  std::vector<std::string> Warnings;

private:
  vtkMiniBayBuildings(const vtkMiniBayBuildings&) = delete;
  void operator=(const vtkMiniBayBuildings&) = delete;
};

#endif
