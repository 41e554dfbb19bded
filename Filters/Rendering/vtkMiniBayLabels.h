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
 * Both kinds first declutter on the ground when DeclutterDistance is above
 * 0 (default 0: no label is dropped so). The labels are taken from the
 * highest PriorityArrayName down, equal priorities in input order (without
 * the array: all in input order), and a label is kept unless one kept before
 * it lies closer than DeclutterDistance in X and Y (metres in a MiniBay
 * scene frame; Z does not count). So of two labels closer than the distance
 * the lower-priority one is dropped, of two equal ones the later point; the
 * kept labels stay in input order. The transit section declutters its
 * station names so (its `stations.labelSpacing`).
 *
 * Billboard labels also declutter on the screen when ScreenDeclutter is on
 * (default off): before each render, when the camera or the viewport's
 * size changed, every kept label's text box is projected (its anchor in
 * display pixels plus the text's extent and justification) and, from the
 * highest priority down (equal priorities: input order), a label whose box
 * overlaps the box of one drawn before it is not drawn; the drawn boxes are
 * kept in a grid of screen cells, so the pass costs about one look-up per
 * label. So no two drawn labels overlap on screen at any zoom, and a label
 * dropped far away comes back as the camera comes closer. The transit
 * section's station names are drawn so.
 *
 * The command line's scene sections and ParaView's "MiniBay Labels"
 * representation both draw their labels with this class, so both show the
 * same picture. Text sizes are in pixels: whoever sets them scales them with
 * the picture's size. Points without text (an empty string) are skipped (and
 * crowd no other label out); an input without the label array draws nothing.
 *
 * @sa vtkBillboardTextActor3D, vtkLabelPlacementMapper
 */
#ifndef vtkMiniBayLabels_h
#define vtkMiniBayLabels_h

#include "MiniBayLabelsParameters.h" // For the DeclutterDistance's default and range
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
class vtkIdList;
class vtkPolyData;
class vtkStringArray;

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
  /**
   * The numeric point array ordering labels (its first component, higher
   * wins): of two that overlap on screen (Placed) or lie closer than
   * DeclutterDistance. Default `Priority`; without it every label is equal.
   */
  vtkSetStdStringFromCharMacro(PriorityArrayName);
  vtkGetCharFromStdStringMacro(PriorityArrayName);
  ///@}

  ///@{
  /**
   * Ground distance (X and Y, metres in a MiniBay scene frame) below which
   * the lower-priority label of two is dropped, before either kind draws;
   * see the class description. Default 0: no label is dropped so.
   * Range MiniBayLabelsParameters.h.
   */
  vtkSetClampMacro(DeclutterDistance, double, minibay::LabelsParameters::DeclutterDistance.Min,
    minibay::LabelsParameters::DeclutterDistance.Max);
  vtkGetMacro(DeclutterDistance, double);
  ///@}

  ///@{
  /**
   * Billboard: drop labels whose projected text boxes overlap one of higher
   * priority (equal: earlier), recomputed when the camera moves. Default off.
   */
  vtkSetMacro(ScreenDeclutter, bool);
  vtkGetMacro(ScreenDeclutter, bool);
  vtkBooleanMacro(ScreenDeclutter, bool);
  ///@}

  ///@{
  /**
   * ScreenDeclutter's result at the last render: the number of labels
   * drawn, and the i-th one's input point id with its text box in display
   * pixels (x0, y0, x1, y1; -1 and an empty box beyond the count).
   */
  int GetNumberOfDrawnLabels() const;
  vtkIdType GetDrawnLabel(int i, double box[4]) const;
  ///@}

  /// The text's font, size (pixels), color, justification, shadow and background, shared by every label.
  vtkTextProperty* GetTextProperty() const { return this->TextProperty; }

  /// The number of labels drawn in Billboard mode (points with text, decluttered); Placed: the candidates.
  int GetNumberOfLabels();

  /**
   * Fill `ids` with the input's points whose labels DeclutterDistance keeps
   * (points with text, in input order): the labels both kinds start from.
   */
  void GetKeptLabels(vtkIdList* ids);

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

  /// Rebuild the props when the input, the arrays, the mode, the distance or the text changed.
  void Update();
  /// DeclutterDistance as the labels use it: 0 for NaN (set-clamps keep NaN).
  double Distance() const { return this->DeclutterDistance > 0.0 ? this->DeclutterDistance : 0.0; }
  /// The points with text among the first `n`, decluttered by DeclutterDistance (input order).
  std::vector<vtkIdType> Declutter(vtkStringArray* text, vtkIdType n) const;
  /// Placed: the input (DeclutterDistance 0), else the kept points with their point data.
  vtkSmartPointer<vtkPolyData> PlacedInput() const;
  /// Placed: the label hierarchy and placement mapper in the overlay actor.
  void BuildPlaced(vtkIdType n);
  /// Billboard: one text actor per kept label.
  void BuildBillboards(vtkStringArray* text);
  /// ScreenDeclutter: which billboards `viewport` shows (cached by camera, size and build).
  void UpdateScreen(vtkViewport* viewport);
  /// One render pass over the labels' props (billboards whose anchor is in view, the overlay).
  int Forward(vtkViewport* viewport, int (vtkProp::*render)(vtkViewport*));

  int Mode = Billboard;
  vtkSmartPointer<vtkPolyData> Input;
  std::string LabelArrayName = "Label";
  std::string PriorityArrayName = "Priority";
  double DeclutterDistance = minibay::LabelsParameters::DeclutterDistance.Default;
  vtkNew<vtkTextProperty> TextProperty;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> Billboards;
  vtkSmartPointer<vtkActor2D> Overlay;
  int Candidates = 0;
  std::vector<vtkIdType> Kept; ///< the points whose labels are drawn (Declutter's result)
  /// What the props were built from (the input, its MTime, the arrays, the distance, the text's MTime).
  struct Settings
  {
    int Mode;
    vtkPolyData* Input;
    vtkMTimeType InputTime;
    std::string LabelArray, PriorityArray;
    double DeclutterDistance;
    vtkMTimeType TextTime;
    bool operator==(const Settings& other) const;
  };
  std::unique_ptr<Settings> Built;
  bool ScreenDeclutter = false;
  unsigned long Builds = 0;            ///< counts the rebuilds of the props
  std::vector<char> Shown;             ///< per billboard: drawn by ScreenDeclutter
  std::vector<std::vector<double>> ScreenBoxes; ///< per billboard: x0, y0, x1, y1 at the last render
  std::vector<vtkIdType> DrawnLabels;  ///< indices into Billboards, drawn at the last render
  vtkMTimeType ScreenStamp[2] = { 0, 0 }; ///< the camera's MTime, Builds
  int ScreenSize[2] = { 0, 0 };
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };

private:
  vtkMiniBayLabels(const vtkMiniBayLabels&) = delete;
  void operator=(const vtkMiniBayLabels&) = delete;
};

#endif
