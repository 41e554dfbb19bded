// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayImageOutput.h
 * @brief Atomic PNG output (MiniBayAtomicFile.h), errors as SceneError.
 */
#ifndef MiniBayImageOutput_h
#define MiniBayImageOutput_h

#include <string>

class vtkImageData;
class vtkRenderWindow;

namespace minibay
{
/// Throws SceneError naming the file when it cannot be written; never leaves a partial file.
void WritePNGAtomically(vtkImageData* image, const std::string& fileName);
/// Grab the window's RGB image and write it as above.
void WriteWindowPNG(vtkRenderWindow* window, const std::string& fileName);
/// Check up front that a file can be created in its folder (throws SceneError).
void CheckWritable(const std::string& fileName, const char* what);
}

#endif
