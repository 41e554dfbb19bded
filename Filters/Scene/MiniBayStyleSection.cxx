// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayStyleSection.h"

namespace minibay
{
void StyleSection::Parse(const nlohmann::json& value, const JsonReader& reader)
{
  this->Style = ParseStyle(value, "style", reader);
}

void StyleSection::Build(SceneContext& context)
{
  context.DefaultStyle = std::make_shared<const StyleSettings>(this->Style);
}
}
