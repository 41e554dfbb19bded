// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayLabelsRepresentation
 * @brief   ParaView's "MiniBay Labels" representation: text at the points of a polydata
 *
 * Draws the points of its input as text labels with vtkMiniBayLabels, the
 * class `minibay render` draws a scene's labels with: the text of each point
 * is its LabelArrayName string array (default `Label`); Mode Billboard (0,
 * default) faces the viewer at the point, Placed (1) is an overlay
 * decluttered by PriorityArrayName. Both first drop the lower-priority
 * label of two closer on the ground than DeclutterDistance (metres, default
 * 0: none; vtkMiniBayLabels' rule, as `minibay render` declutters a
 * transit scene's station names). The text settings are those of a
 * vtkTextProperty (font size in pixels, color, opacity, bold, italic,
 * shadow, background, justification). minibay.scene.OpenScene shows a
 * scene's `labels` objects with it, set as the scene description says.
 *
 * The labels' anchors count in the view's bounds (Billboard only: placed
 * labels are an overlay). In parallel each rank draws the labels of its
 * own piece.
 *
 * @sa vtkMiniBayLabels, vtkMiniBaySceneReader
 */
#ifndef vtkMiniBayLabelsRepresentation_h
#define vtkMiniBayLabelsRepresentation_h

#include "MiniBayRepresentationsModule.h" // For export macro
#include "vtkNew.h"                       // For vtkNew
#include "vtkPVDataRepresentation.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

class vtkMiniBayLabels;
class vtkPolyData;

class MINIBAYREPRESENTATIONS_EXPORT vtkMiniBayLabelsRepresentation : public vtkPVDataRepresentation
{
public:
  static vtkMiniBayLabelsRepresentation* New();
  vtkTypeMacro(vtkMiniBayLabelsRepresentation, vtkPVDataRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetVisibility(bool visible) override;

  ///@{
  /// Forwarded to vtkMiniBayLabels (mode, arrays, declutter distance) and its text property.
  void SetMode(int mode);
  void SetLabelArrayName(const char* name);
  void SetPriorityArrayName(const char* name);
  /// Clamped to MiniBayLabelsParameters.h's range.
  void SetDeclutterDistance(double distance);
  /// Billboards of overlapping boxes on the screen: the lower priority is dropped (vtkMiniBayLabels::ScreenDeclutter).
  void SetScreenDeclutter(bool declutter);
  void SetFontSize(int size);
  void SetColor(double r, double g, double b);
  void SetOpacity(double opacity);
  void SetBold(bool bold);
  void SetItalic(bool italic);
  void SetShadow(bool shadow);
  void SetBackgroundColor(double r, double g, double b);
  void SetBackgroundOpacity(double opacity);
  /// 0 left, 1 centered, 2 right (VTK_TEXT_LEFT...).
  void SetJustification(int justification);
  /// 0 bottom, 1 centered, 2 top (VTK_TEXT_BOTTOM...).
  void SetVerticalJustification(int justification);
  ///@}

  /// The labels prop (for tests and C++ users).
  vtkMiniBayLabels* GetLabels() const { return this->Labels; }

  int ProcessViewRequest(vtkInformationRequestKey* request, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkMiniBayLabelsRepresentation();
  ~vtkMiniBayLabelsRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  vtkNew<vtkMiniBayLabels> Labels;
  vtkNew<vtkPolyData> Data; ///< this rank's labels, as delivered to the view

private:
  vtkMiniBayLabelsRepresentation(const vtkMiniBayLabelsRepresentation&) = delete;
  void operator=(const vtkMiniBayLabelsRepresentation&) = delete;
};

#endif
