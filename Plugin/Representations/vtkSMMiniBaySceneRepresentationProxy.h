// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSMMiniBaySceneRepresentationProxy
 * @brief   the server-manager side of the "MiniBay Scene" representation: the scene's view settings
 *
 * The proxy of vtkMiniBaySceneRepresentation (XML tag
 * MiniBaySceneRepresentationProxy). Before its properties are pushed it
 * copies its input's SceneDescription (the information property of the
 * MiniBaySceneReader proxy) into its own SceneDescription property, so each
 * process's representation builds the same sub-representations; a changed
 * description (a new file, say) is picked up after the next view update.
 * For a reader of one object (ObjectName set) only that object is kept
 * (filtered once per description, not at every push).
 *
 * When the representation is first added to a render view, the proxy sets
 * that view's properties from the description, as `minibay render` draws the
 * scene: the sun as the view's one light (a Scene-coordinates directional
 * light proxy in AdditionalLights, the light kit off), the camera, the
 * gradient background; the orientation axes and depth peeling off (the
 * command line draws neither). Nothing is set again afterwards: the user's
 * changes stay, but the sun shines only while the scene is visible (its
 * light's Enable follows the representation's Visibility, and it goes out
 * when the representation leaves the view). Reset Camera in a view where
 * the scene is visible returns to the scene's camera, the scene's home view
 * (fitting the scene's bounds, whose sea plane reaches far beyond the
 * picture, is no view of it): so the resets ParaView does right after Apply
 * (GUI) and at pvpython's first Render keep the scene's camera. A
 * representation loaded from a state file leaves its views as the state
 * has them (and their camera resets as ParaView's).
 *
 * The view settings are read and checked whole before any is set: a
 * description with an unusable camera, sun or background field leaves the
 * view as it was, with one error naming the field. The settings of the last
 * few descriptions are kept, keyed by their text, so camera resets and new
 * views do not parse the description again.
 *
 * The proxy reserves one global id per possible scene object (MaximumObjects)
 * so each sub-representation has its own identifier (see
 * vtkPVDataRepresentation::Initialize).
 *
 * @sa vtkMiniBaySceneRepresentation, vtkMiniBaySceneReader
 */
#ifndef vtkSMMiniBaySceneRepresentationProxy_h
#define vtkSMMiniBaySceneRepresentationProxy_h

#include "MiniBayRepresentationsModule.h" // For export macro
#include "vtkSMRepresentationProxy.h"
#include "vtkWeakPointer.h" // For the views

#include <string> // For the description
#include <vector> // For the views

class MINIBAYREPRESENTATIONS_EXPORT vtkSMMiniBaySceneRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMMiniBaySceneRepresentationProxy* New();
  vtkTypeMacro(vtkSMMiniBaySceneRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The most objects a scene shown with this representation may have.
  static constexpr unsigned int MaximumObjects = 255;

  /// Overridden to copy the input's scene description first.
  void UpdateVTKObjects() override;

  /// Overridden to pick up a changed scene description.
  void ViewUpdated(vtkSMProxy* view) override;

  /// Overridden to reserve the sub-representations' identifiers.
  vtkTypeUInt32 GetGlobalID() override;

  /**
   * Set a render view's camera, sun and background (and no axes, no depth
   * peeling) from a scene description, as the proxy does when first shown in
   * it; the sun's light proxy is returned in `sun` when given. Returns false,
   * the view unchanged, when the description is empty or any of those fields
   * is unusable (an error names the first: `sun.intensity`, say).
   */
  static bool ApplyViewSettings(
    vtkSMProxy* view, const std::string& description, vtkSMProxy** sun = nullptr);

  /// Set a render view's camera properties from a scene description (false, unchanged: unusable).
  static bool ApplyCamera(vtkSMProxy* view, const std::string& description);

protected:
  vtkSMMiniBaySceneRepresentationProxy();
  ~vtkSMMiniBaySceneRepresentationProxy() override;

  void CreateVTKObjects() override;
  /// Overridden to leave the views of a loaded state as the state has them.
  int LoadXMLState(vtkPVXMLElement* element, vtkSMProxyLocator* locator) override;
  void AddConsumer(vtkSMProperty* property, vtkSMProxy* proxy) override;
  void RemoveConsumer(vtkSMProperty* property, vtkSMProxy* proxy) override;

private:
  vtkSMMiniBaySceneRepresentationProxy(const vtkSMMiniBaySceneRepresentationProxy&) = delete;
  void operator=(const vtkSMMiniBaySceneRepresentationProxy&) = delete;

  /// Copy the input's description into SceneDescription; true when it changed.
  bool CopyInputDescription();
  /// A camera reset of a view where the scene is visible: back to the scene's camera.
  void OnResetCamera(vtkObject* view, unsigned long, void*);

  struct ViewEntry
  {
    vtkWeakPointer<vtkSMProxy> View;
    unsigned long ResetObserver; ///< ResetCameraEvent of the view
    vtkWeakPointer<vtkSMProxy> Sun; ///< the light added to the view
  };
  /// The suns shine while the representation is visible.
  void SwitchSuns();
  std::vector<ViewEntry> Views; ///< views the settings were applied to
  bool FromState = false;       ///< loaded from a state file: views keep their settings
  std::string InputDescription; ///< the input's description last copied
  std::string InputObject;      ///< the input's ObjectName then
  std::string Description;      ///< InputDescription with only InputObject kept
};

#endif
