// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayGroundMap
 * @brief   land, water and land cover of the map painted on the terrain
 *
 * Input 0: the terrain (vtkMiniBayTerrainSource). Input 1 (optional): land
 * polygons (vtkMiniBayMapLayerReader of OSM's land polygon, `land.geojson`).
 * Input 2 (optional): land cover polygons (`landcover.geojson`, with a
 * `class` attribute: grass, wood, sand, wetland, farmland, rock; parks are
 * grass). Input 3 (optional): water polygons (OpenMapTiles `water`: lakes,
 * rivers, bays): a post inside one is water, at its own height (a lake is
 * not at sea level), wherever it is.
 *
 * Inside the land polygons' extent the map, not the DEM, says where the
 * water is: a post outside every land polygon is water and is set to
 * SeaLevel (a DEM coast that runs into the Bay is cut back to the map's
 * shoreline), a post inside one that the DEM has at or below SeaLevel (piers,
 * fill) is raised to SeaLevel + LandLift. Outside that extent the DEM's own
 * `Water` flag stays. Water is WaterColor. Land is colored by LandColorMode:
 * LAND_COLOR (the default, the city scenes' flat map) paints land LandColor
 * and land cover its class's tint; TERRAIN_COLORS keeps the input's
 * `TerrainColors` on land (the terrain's hypsometric tint, so a map over
 * part of a larger terrain joins it without a seam) and mixes land cover's
 * tint over it with LandCoverOpacity. Posts beyond the map (outside the land
 * polygons' extent, in no land cover or water polygon) keep the input's
 * colors in both modes.
 *
 * Output: the terrain with its point arrays `Water` (unsigned char, 1 for
 * water) and `TerrainColors` (unsigned char RGB) replaced, and `MapClass`
 * (unsigned char: 0 water, 1 land, 2 grass, 3 wood, 4 sand, 5 wetland,
 * 6 farmland, 7 rock, 255 beyond the map). Normals are kept.
 *
 * @sa vtkMiniBayMapLayerReader, vtkMiniBayTerrainSource
 */
#ifndef vtkMiniBayGroundMap_h
#define vtkMiniBayGroundMap_h

#include "MiniBayMapModule.h" // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class vtkAlgorithmOutput;

class MINIBAYMAP_EXPORT vtkMiniBayGroundMap : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayGroundMap* New();
  vtkTypeMacro(vtkMiniBayGroundMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MapClasses
  {
    WATER = 0,
    LAND = 1,
    GRASS = 2,
    WOOD = 3,
    SAND = 4,
    WETLAND = 5,
    FARMLAND = 6,
    ROCK = 7,
    BEYOND_MAP = 255
  };

  /// How land posts are colored (LandColorMode).
  enum LandColorModes
  {
    LAND_COLOR = 0,    ///< LandColor; land cover its class's tint
    TERRAIN_COLORS = 1 ///< the input's TerrainColors; land cover mixed over them
  };

  ///@{
  /// The land polygons (port 1) and land cover (port 2), both optional.
  void SetLandConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }
  void SetLandCoverConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(2, port); }
  ///@}

  /// The water polygons (port 3, optional).
  void SetWaterConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(3, port); }

  ///@{
  /// Sea level (m). Default 0.
  vtkSetMacro(SeaLevel, double);
  vtkGetMacro(SeaLevel, double);
  ///@}

  ///@{
  /// Height (m) above SeaLevel of map land the DEM has under water. Default 0.3.
  vtkSetClampMacro(LandLift, double, minibay::GroundMapParameters::LandLift.Min,
    minibay::GroundMapParameters::LandLift.Max);
  vtkGetMacro(LandLift, double);
  ///@}

  ///@{
  /// Colors (RGB in [0, 1]). Defaults: land (0.78, 0.76, 0.72), water (0.17, 0.39, 0.58).
  vtkSetVector3Macro(LandColor, double);
  vtkGetVector3Macro(LandColor, double);
  vtkSetVector3Macro(WaterColor, double);
  vtkGetVector3Macro(WaterColor, double);
  ///@}

  ///@{
  /**
   * How land is colored: LAND_COLOR (default) or TERRAIN_COLORS.
   *
   * LAND_COLOR: land is LandColor, land cover its class's tint (GetClassColor).
   *
   * TERRAIN_COLORS: land keeps the input's `TerrainColors`; a post the input
   * has as water but the map as land (fill, piers), or any land post when
   * the input has no `TerrainColors`, takes the terrain's hypsometric tint
   * at its height (vtkMiniBayTerrainSource::GetLandTint of its `Elevation`,
   * at least SeaLevel + LandLift). Land cover is a tint over that base,
   * per channel: base + LandCoverOpacity * (class tint - base). At the
   * default 0.6 a park (grass) over the lowland tint (0.58, 0.62, 0.44)
   * becomes (0.56, 0.68, 0.44) and over the summit tint (0.68, 0.64, 0.58)
   * (0.60, 0.69, 0.50): green on every height, with the relief's light and
   * dark still showing through.
   *
   * Water is WaterColor in both modes.
   */
  vtkSetClampMacro(LandColorMode, int,
    minibay::GroundMapParameters::LandColorMode.IntMin(),
    minibay::GroundMapParameters::LandColorMode.IntMax());
  vtkGetMacro(LandColorMode, int);
  void SetLandColorModeToLandColor() { this->SetLandColorMode(LAND_COLOR); }
  void SetLandColorModeToTerrainColors() { this->SetLandColorMode(TERRAIN_COLORS); }
  ///@}

  ///@{
  /// Weight of land cover's tint over the terrain colors (TERRAIN_COLORS only), in [0, 1]. Default 0.6.
  vtkSetClampMacro(LandCoverOpacity, double, minibay::GroundMapParameters::LandCoverOpacity.Min,
    minibay::GroundMapParameters::LandCoverOpacity.Max);
  vtkGetMacro(LandCoverOpacity, double);
  ///@}

  /**
   * The color of a land post in TERRAIN_COLORS mode: `base` (RGB in [0, 1],
   * the terrain's color) with class `mapClass`'s tint mixed over it by
   * LandCoverOpacity when it is a land cover class (GRASS to ROCK), else
   * `base` itself.
   */
  void BlendClassColor(int mapClass, const double base[3], double rgb[3]) const;

  ///@{
  /// Land cover attribute naming the class. Default "class".
  vtkSetStdStringFromCharMacro(ClassArrayName);
  vtkGetCharFromStdStringMacro(ClassArrayName);
  ///@}

  /// The tint of a MapClasses value (RGB in [0, 1]).
  void GetClassColor(int mapClass, double rgb[3]) const;

protected:
  vtkMiniBayGroundMap();
  ~vtkMiniBayGroundMap() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SeaLevel = 0.0;
  double LandLift = minibay::GroundMapParameters::LandLift.Default;
  double LandColor[3] = { 0.78, 0.76, 0.72 };
  double WaterColor[3] = { 0.17, 0.39, 0.58 };
  int LandColorMode = minibay::GroundMapParameters::LandColorMode.IntDefault();
  double LandCoverOpacity = minibay::GroundMapParameters::LandCoverOpacity.Default;
  std::string ClassArrayName = "class";

private:
  vtkMiniBayGroundMap(const vtkMiniBayGroundMap&) = delete;
  void operator=(const vtkMiniBayGroundMap&) = delete;
};

#endif
