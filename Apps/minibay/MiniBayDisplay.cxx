// SPDX-License-Identifier: BSD-3-Clause
// Kept apart from the rest: Xlib's macros (Bool, None, Status) clash with C++ names.
#include "MiniBayDisplay.h"

#include "MiniBayScene.h" // for SceneError

#include <X11/Xlib.h>

#include <cstdlib>
#include <string>

namespace minibay
{
void CheckDisplay()
{
  // VTK's GLX window aborts the process without an X server: say so instead.
  Display* display = XOpenDisplay(nullptr);
  if (!display)
  {
    const char* name = std::getenv("DISPLAY");
    throw SceneError(std::string("cannot open the X display '") + (name ? name : "") +
      "': MiniBay renders through GLX; run under an X server (e.g. xvfb-run -a minibay ...)");
  }
  XCloseDisplay(display);
}
}
