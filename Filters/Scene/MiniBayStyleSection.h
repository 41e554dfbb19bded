// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayStyleSection.h
 * @brief The scene file's top-level `style`: the default style of every object.
 *
 * Objects without their own `style` key are drawn with this one (see
 * MiniBayStyle.h); without it they use VTK's stock shading.
 */
#ifndef MiniBayStyleSection_h
#define MiniBayStyleSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"

namespace minibay
{
class StyleSection : public SceneSection
{
public:
  const char* Key() const override { return "style"; }
  /// Before every section that draws objects.
  int Order() const override { return 0; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;

private:
  StyleSettings Style;
};
}

#endif
