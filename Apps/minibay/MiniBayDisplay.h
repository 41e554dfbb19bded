// SPDX-License-Identifier: BSD-3-Clause
// The X display check of `minibay render` and `view`: the only X11 code of
// MiniBay, kept in the command line so that the libraries and the plugin
// link no windowing system of their own.
#ifndef MiniBayDisplay_h
#define MiniBayDisplay_h

namespace minibay
{
/// Throws SceneError when no X display can be opened (VTK's GLX window would abort the process).
void CheckDisplay();
}

#endif
