// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayMapLabels
 * @brief   label anchors of a map: places, peaks and landmarks, by priority
 *
 * Input port 0: one or more map layers (vtkMiniBayMapLayerReader outputs:
 * vertices with the cell arrays TextArrayName, default `name:latin`,
 * `class` and `rank`), in the order given. Each layer's rules come from its
 * name (the field array vtkMiniBayMapLayerReader::LayerNameFieldName()):
 *
 * | layer           | kept                                  | priority                    |
 * |-----------------|---------------------------------------|-----------------------------|
 * | `place`         | every named point                     | city 100, town and island 80, neighbourhood 70, else 30 |
 * | `mountain_peak` | every named point                     | 60 − rank                   |
 * | `poi`           | landmark classes (GetLandmarkClass)   | 40 − rank                   |
 * | any other       | every named point                     | 40 − rank                   |
 *
 * (rank 10 where a point has none). A layer without the text array, or a
 * point whose text is empty, gives no label.
 *
 * Input port 1 (optional): the terrain (same scene frame); each anchor
 * stands Lift meters above the terrain under it (above 0 off the terrain or
 * without one).
 *
 * Output: one point per label, no cells, sorted by priority (highest first;
 * equal priorities keep the layers' and the points' order), at most
 * MaximumNumberOfLabels, with the point arrays `Name` (text), `Priority`
 * (int) and `Size` (int, FontSize for every label), and the inputs' frame
 * (vtkMiniBayFrame field data). Layers and terrain of different frames
 * fail the request. Draw it with
 * vtkMiniBayLabels in its Placed mode (label array `Name`), which drops a
 * label that overlaps one of higher priority.
 *
 * @sa vtkMiniBayMapLayerReader, vtkMiniBayLabels
 */
#ifndef vtkMiniBayMapLabels_h
#define vtkMiniBayMapLabels_h

#include "MiniBayMapModule.h"     // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class MINIBAYMAP_EXPORT vtkMiniBayMapLabels : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayMapLabels* New();
  vtkTypeMacro(vtkMiniBayMapLabels, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The terrain (port 1, optional).
  void SetTerrainConnection(vtkAlgorithmOutput* terrain) { this->SetInputConnection(1, terrain); }

  ///@{
  /// The text cell array of the layers. Default `name:latin`.
  vtkSetStdStringFromCharMacro(TextArrayName);
  vtkGetCharFromStdStringMacro(TextArrayName);
  ///@}

  ///@{
  /// Most labels output, the highest priorities. Default 60; 0 outputs none.
  vtkSetClampMacro(MaximumNumberOfLabels, int,
    minibay::MapLabelsParameters::MaximumNumberOfLabels.IntMin(),
    minibay::MapLabelsParameters::MaximumNumberOfLabels.IntMax());
  vtkGetMacro(MaximumNumberOfLabels, int);
  ///@}

  ///@{
  /// Height (m) of the anchors above the terrain. Default 25.
  vtkSetClampMacro(Lift, double, minibay::MapLabelsParameters::Lift.Min,
    minibay::MapLabelsParameters::Lift.Max);
  vtkGetMacro(Lift, double);
  ///@}

  ///@{
  /// The `Size` of every label: font size (pixels at a 900-pixel-high view). Default 16.
  vtkSetClampMacro(FontSize, int, minibay::MapLabelsParameters::FontSize.IntMin(),
    minibay::MapLabelsParameters::FontSize.IntMax());
  vtkGetMacro(FontSize, int);
  ///@}

  ///@{
  /// The point-of-interest classes the `poi` layer keeps (attraction,
  /// museum, stadium, theatre, monument, castle, tower); null past the last.
  static int GetNumberOfLandmarkClasses();
  static const char* GetLandmarkClass(int i);
  ///@}

  /// The priority of a point of a layer (see the class description).
  static int ComputePriority(const std::string& layer, const std::string& cls, double rank);

protected:
  vtkMiniBayMapLabels();
  ~vtkMiniBayMapLabels() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string TextArrayName = "name:latin";
  int MaximumNumberOfLabels = minibay::MapLabelsParameters::MaximumNumberOfLabels.IntDefault();
  double Lift = minibay::MapLabelsParameters::Lift.Default;
  int FontSize = minibay::MapLabelsParameters::FontSize.IntDefault();

private:
  vtkMiniBayMapLabels(const vtkMiniBayMapLabels&) = delete;
  void operator=(const vtkMiniBayMapLabels&) = delete;
};

#endif
