// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBaySceneRepresentation
 * @brief   ParaView's "MiniBay Scene" representation: a scene multiblock drawn as `minibay render` draws it
 *
 * Takes the multiblock of a vtkMiniBaySceneReader (one block per object,
 * named by the object's id) and the reader's scene description
 * (SetSceneDescription, the JSON of vtkMiniBaySceneReader::GetSceneDescription),
 * and holds one sub-representation per object of the description, fed with
 * that object's block (vtkMiniBaySceneBlock) and set from the object's
 * entry: a surface as vtkMiniBayStylizedRepresentation (style, material,
 * coloring, polygon offset, backface culling, the scene's haze), a cloud
 * field as vtkMiniBayCloudVolumeRepresentation (the cloud mapper's
 * settings), labels as vtkMiniBayLabelsRepresentation. The description's
 * text decorations (attribution) are drawn as the command line draws them,
 * a vtkTextActor at their normalized viewport position.
 *
 * The sub-representations are added to the view beside this one, as
 * vtkCompositeRepresentation does, so the view delivers, composites and
 * renders each of them as it does for their own proxies; visibility, time
 * and cache settings are forwarded. Each sub-representation takes one of the
 * identifiers Initialize hands this representation (the server-manager
 * proxy, vtkSMMiniBaySceneRepresentationProxy, reserves them).
 *
 * The view settings of the scene (the sun as the view's light, the camera,
 * the gradient background) are ParaView view properties: the proxy sets them
 * (see vtkSMMiniBaySceneRepresentationProxy); this class draws the objects.
 *
 * @sa vtkSMMiniBaySceneRepresentationProxy, vtkMiniBaySceneReader,
 * vtkMiniBayStylizedRepresentation, vtkMiniBayCloudVolumeRepresentation,
 * vtkMiniBayLabelsRepresentation
 */
#ifndef vtkMiniBaySceneRepresentation_h
#define vtkMiniBaySceneRepresentation_h

#include "MiniBayRepresentationsModule.h" // For export macro
#include "vtkPVDataRepresentation.h"

#include <memory> // For the internals
#include <string> // For the description

class MINIBAYREPRESENTATIONS_EXPORT vtkMiniBaySceneRepresentation : public vtkPVDataRepresentation
{
public:
  static vtkMiniBaySceneRepresentation* New();
  vtkTypeMacro(vtkMiniBaySceneRepresentation, vtkPVDataRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The scene description (JSON, as vtkMiniBaySceneReader::GetSceneDescription).
   * A new description replaces the sub-representations by those it lists;
   * an empty or unreadable one (reported with an error) leaves none.
   */
  void SetSceneDescription(const char* description);
  const char* GetSceneDescription() const { return this->SceneDescription.c_str(); }

  ///@{
  /// The sub-representations, in the description's order, and their object ids.
  int GetNumberOfObjects() const;
  vtkPVDataRepresentation* GetObjectRepresentation(int index) const;
  const char* GetObjectId(int index) const;
  ///@}

  ///@{
  /// Forwarded to every sub-representation (as vtkCompositeRepresentation does).
  void SetVisibility(bool visible) override;
  void SetUpdateTime(double time) override;
  void SetForceUseCache(bool use) override;
  void SetForcedCacheKey(double key) override;
  void MarkModified() override;
  unsigned int Initialize(unsigned int minIdAvailable, unsigned int maxIdAvailable) override;
  void SetInputConnection(int port, vtkAlgorithmOutput* input) override;
  using Superclass::SetInputConnection;
  int ProcessViewRequest(vtkInformationRequestKey* request, vtkInformation* inInfo,
    vtkInformation* outInfo) override;
  ///@}

protected:
  vtkMiniBaySceneRepresentation();
  ~vtkMiniBaySceneRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

private:
  vtkMiniBaySceneRepresentation(const vtkMiniBaySceneRepresentation&) = delete;
  void operator=(const vtkMiniBaySceneRepresentation&) = delete;

  /// Drop the sub-representations (and decorations), out of the view.
  void ClearObjects();
  /// Make the sub-representations and decorations of the description.
  void BuildObjects();
  /// Give each sub-representation its identifier (from those Initialize was given).
  void AssignIdentifiers();

  std::string SceneDescription;
  unsigned int FirstChildId = 0; ///< 0 before Initialize
  unsigned int MaxId = 0;
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
