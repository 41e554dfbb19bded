// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayModelsSection.h
 * @brief The scene file's `models` section: glTF models placed by lon/lat, in the scene catalog.
 */
#ifndef MiniBayModelsSection_h
#define MiniBayModelsSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"

#include <vtkActor.h>
#include <vtkMiniBayGLTFModelReader.h>
#include <vtkSmartPointer.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace minibay
{
class ModelsSection : public SceneSection
{
public:
  const char* Key() const override { return "models"; }
  int Order() const override { return 50; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;

  /// One placed object.
  struct Instance
  {
    std::string Id;
    double Lon = 0, Lat = 0, Alt = 0, Heading = 0, Pitch = 0, Roll = 0, Scale = 1;
  };
  /// One entry of the section: a file and one instance (id) or several (idPrefix).
  struct Entry
  {
    std::string Path; ///< JSON path, for messages
    std::string File;
    std::optional<StyleSettings> Style; ///< own style; else the scene default
    bool Terrain = false; ///< altitude relative to the terrain
    bool Show = true;
    std::vector<Instance> Instances;
  };
  const std::vector<Entry>& GetEntries() const { return this->Entries; }

  /**
   * Let the camera come close to models in scenes hundreds of km wide: the
   * renderer's near clipping plane tolerance, NearPlaneTolerance of the far
   * plane. The one near-plane rule: every clipping-range reset of the scene's
   * renderer (the command line's frames, the viewer's flight style) follows it.
   */
  static void KeepNearPlaneClose(vtkRenderer* renderer);
  static constexpr double NearPlaneTolerance = 1e-5;
  /// Material-like lighting for stock-shaded models (the glTF colors come from point data).
  static void ApplyStockLighting(vtkActor* actor);

private:
  std::string File;
  std::vector<Entry> Entries;
  std::map<std::string, vtkSmartPointer<vtkMiniBayGLTFModelReader>> Readers;
  std::vector<vtkSmartPointer<vtkActor>> Actors;
};
}

#endif
