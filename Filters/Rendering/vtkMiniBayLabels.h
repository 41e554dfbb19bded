// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayLabels
 * @brief   text labels at the points of a polydata, as a MiniBay scene draws them
 *
 * One prop for every label of a set: the text of point i is the value i of
 * the input's string point array LabelArrayName (default `Label`), drawn at
 * the point, with one text property for all. Two kinds:
 *
 * - **Billboard** (default): one vtkBillboardTextActor3D per point, the text
 *   pixel-aligned and facing the viewer, hidden by what stands in front of it,
 *   unlit (the sun does not darken it); a label whose point is out of view is
 *   not drawn. The station names of a transit network are drawn so.
 * - **Placed**: a vtkPointSetToLabelHierarchy and vtkLabelPlacementMapper in
 *   the overlay: drawn over everything, decluttered (a label that overlaps one
 *   of higher PriorityArrayName, default `Priority`, is left out; without the
 *   array every label is equal). Map labels are drawn so.
 *
 * The command line's scene sections and ParaView's "MiniBay Labels"
 * representation both draw their labels with this class, so both show the
 * same picture. Text sizes are in pixels: whoever sets them scales them with
 * the picture's size. Points without text (an empty string) are skipped; an
 * input without the label array draws nothing.
 *
 * @sa vtkBillboardTextActor3D, vtkLabelPlacementMapper
 */
#ifndef vtkMiniBayLabels_h
#define vtkMiniBayLabels_h

#include "MiniBayRenderingModule.h" // For export macro
#include "vtkNew.h"                 // For vtkNew
#include "vtkProp.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkTextProperty.h" // For vtkNew<vtkTextProperty>

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkActor2D;
class vtkBillboardTextActor3D;
class vtkPolyData;

class MINIBAYRENDERING_EXPORT vtkMiniBayLabels : public vtkProp
{
public:
  static vtkMiniBayLabels* New();
  vtkTypeMacro(vtkMiniBayLabels, vtkProp);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    Billboard = 0,
    Placed = 1
  };

  ///@{
  /// How the labels are drawn: Billboard (0, default) or Placed (1); see the class description.
  vtkSetClampMacro(Mode, int, Billboard, Placed);
  vtkGetMacro(Mode, int);
  void SetModeToBillboard() { this->SetMode(Billboard); }
  void SetModeToPlaced() { this->SetMode(Placed); }
  ///@}

  ///@{
  /// The label anchors (points) and their text (a string point array). Not copied.
  void SetInputData(vtkPolyData* input);
  vtkPolyData* GetInput() const;
  ///@}

  ///@{
  /// The string point array with the text. Default `Label`.
  vtkSetStdStringFromCharMacro(LabelArrayName);
  vtkGetCharFromStdStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// Placed: the numeric point array ordering labels that overlap (higher wins). Default `Priority`.
  vtkSetStdStringFromCharMacro(PriorityArrayName);
  vtkGetCharFromStdStringMacro(PriorityArrayName);
  ///@}

  /// The text's font, size (pixels), color, justification, shadow and background, shared by every label.
  vtkTextProperty* GetTextProperty() const { return this->TextProperty; }

  /// The number of labels drawn in Billboard mode (points with text); Placed: the candidates.
  int GetNumberOfLabels();

  ///@{
  /// Billboard: the text actors, one per label, in input order (for tests and C++ users).
  int GetNumberOfBillboards();
  vtkBillboardTextActor3D* GetBillboard(int i);
  ///@}

  ///@{
  /// vtkProp: rendering is forwarded to the labels' own props.
  double* GetBounds() override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override;
  int RenderOverlay(vtkViewport* viewport) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  void GetActors(vtkPropCollection* actors) override;
  vtkMTimeType GetMTime() override;
  ///@}

protected:
  vtkMiniBayLabels();
  ~vtkMiniBayLabels() override;

  /// Rebuild the props when the input, the arrays, the mode or the text changed.
  void Update();
  /// One render pass over the labels' props (billboards whose anchor is in view, the overlay).
  int Forward(vtkViewport* viewport, int (vtkProp::*render)(vtkViewport*));

  int Mode = Billboard;
  vtkSmartPointer<vtkPolyData> Input;
  std::string LabelArrayName = "Label";
  std::string PriorityArrayName = "Priority";
  vtkNew<vtkTextProperty> TextProperty;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> Billboards;
  vtkSmartPointer<vtkActor2D> Overlay;
  int Candidates = 0;
  /// What the props were built from (the input, its MTime, the arrays, the text's MTime).
  struct Settings
  {
    int Mode;
    vtkPolyData* Input;
    vtkMTimeType InputTime;
    std::string LabelArray, PriorityArray;
    vtkMTimeType TextTime;
    bool operator==(const Settings& other) const;
  };
  std::unique_ptr<Settings> Built;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };

private:
  vtkMiniBayLabels(const vtkMiniBayLabels&) = delete;
  void operator=(const vtkMiniBayLabels&) = delete;
};

#endif
