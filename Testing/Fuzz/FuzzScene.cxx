// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the scene file (minibay::Scene::Load: JSON parsing and every
// section's validation, without a window or an X display).
#include "MiniBayFuzzUtilities.h"

#include "MiniBayScene.h"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  const std::string file = minibay::fuzz::WriteInput(data, size, ".json");
  try
  {
    minibay::Scene scene;
    scene.Load(file);
  }
  catch (const minibay::SceneError&)
  {
    // The one way a scene file may fail.
  }
  return 0;
}
