// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayDrape
 * @brief   roads and rail as ribbons draped on the terrain, bridges at deck height
 *
 * Input 0: lines (vtkMiniBayMapLayerReader of OpenMapTiles `transportation`)
 * with text cell arrays `class` and `brunnel`. Input 1: the terrain.
 *
 * Each line becomes a flat ribbon of its class's width (meters: motorway 18,
 * trunk 15, primary 12, secondary 10, tertiary 9, minor 6, service 4,
 * track/path 2, rail 3, light_rail/tram 2.5, pier 6; other classes 3) times
 * WidthScale, resampled every SampleSpacing meters so that it follows the
 * terrain: each ribbon vertex sits at the terrain height under it plus Lift
 * (a little more for bigger roads, so crossings do not flicker). A bridge
 * (`brunnel` = bridge) takes its deck height from the terrain at the free
 * ends of its chain (bridge lines joined end to end, like the Golden Gate's
 * spans), interpolated by inverse distance, never below the terrain + Lift;
 * a tunnel is left out (counted).
 * Classes in SkipClasses (default "ferry,subway") are left out too.
 *
 * Output: triangles with point `Normals` up, cell data `Colors` (unsigned
 * char RGB by class), `Width` (float, m) and `Bridge` (unsigned char).
 *
 * @sa vtkMiniBayMapLayerReader, vtkMiniBayBuildings
 */
#ifndef vtkMiniBayDrape_h
#define vtkMiniBayDrape_h

#include "MiniBayMapModule.h" // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class vtkAlgorithmOutput;

class MINIBAYMAP_EXPORT vtkMiniBayDrape : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayDrape* New();
  vtkTypeMacro(vtkMiniBayDrape, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The terrain (input port 1).
  void SetTerrainConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }

  ///@{
  /// Height (m) of the ribbon above the terrain. Default 0.5.
  vtkSetClampMacro(Lift, double, minibay::DrapeParameters::Lift.Min,
    minibay::DrapeParameters::Lift.Max);
  vtkGetMacro(Lift, double);
  ///@}

  ///@{
  /// Resampling step (m) along the lines. Default 3.
  vtkSetClampMacro(SampleSpacing, double, minibay::DrapeParameters::SampleSpacing.Min,
    minibay::DrapeParameters::SampleSpacing.Max);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// Factor on every class width. Default 1.
  vtkSetClampMacro(WidthScale, double, minibay::DrapeParameters::WidthScale.Min,
    minibay::DrapeParameters::WidthScale.Max);
  vtkGetMacro(WidthScale, double);
  ///@}

  ///@{
  /// Comma-separated classes to leave out. Default "ferry,subway".
  vtkSetStdStringFromCharMacro(SkipClasses);
  vtkGetCharFromStdStringMacro(SkipClasses);
  ///@}

  ///@{
  /// Counts of the last run: ribbons made, tunnels left out, lines off the terrain.
  vtkGetMacro(NumberOfRibbons, vtkIdType);
  vtkGetMacro(NumberOfTunnels, vtkIdType);
  vtkGetMacro(NumberOfLinesOffTerrain, vtkIdType);
  ///@}

  /// The ribbon width (m, before WidthScale) and color (RGB, [0, 1]) of a class.
  static double ClassWidth(const std::string& cls);
  static void ClassColor(const std::string& cls, double rgb[3]);

protected:
  vtkMiniBayDrape();
  ~vtkMiniBayDrape() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Lift = minibay::DrapeParameters::Lift.Default;
  double SampleSpacing = minibay::DrapeParameters::SampleSpacing.Default;
  double WidthScale = minibay::DrapeParameters::WidthScale.Default;
  std::string SkipClasses = "ferry,subway";
  vtkIdType NumberOfRibbons = 0;
  vtkIdType NumberOfTunnels = 0;
  vtkIdType NumberOfLinesOffTerrain = 0;

private:
  vtkMiniBayDrape(const vtkMiniBayDrape&) = delete;
  void operator=(const vtkMiniBayDrape&) = delete;
};

#endif
