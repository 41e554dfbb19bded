// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayHazeSection.h
 * @brief The scene file's `haze` section: distance haze (aerial perspective).
 *
 * `"haze": false` turns it off; `true` or an object (`enabled`, `density`
 * per meter, `color`, `heightFalloff` per meter) sets it. Without the key the
 * scene has haze with vtkMiniBayAtmosphere's defaults: it is part of the
 * scene's look. Build() sets the scene's vtkMiniBayAtmosphere, which every
 * MiniBay mapper (surfaces in every style, clouds) reads.
 */
#ifndef MiniBayHazeSection_h
#define MiniBayHazeSection_h

#include "MiniBayScene.h"

namespace minibay
{
class HazeSection : public SceneSection
{
public:
  const char* Key() const override { return "haze"; }
  int Order() const override { return 5; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;

private:
  bool Enabled = true;
  double Density = -1.0;        ///< < 0: the atmosphere's default
  double Color[3] = { -1, -1, -1 };
  double HeightFalloff = -1.0;
};
}

#endif
