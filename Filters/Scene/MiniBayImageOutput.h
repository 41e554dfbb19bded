// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayImageOutput.h
 * @brief Atomic PNG output (MiniBayAtomicFile.h), errors as SceneError; numbered file names.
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
/**
 * Check up front that a file can be created in its folder (throws SceneError):
 * the folder exists and is writable, the name is not a folder, a FIFO or a
 * device, and it is not a file this process has read as input (a scene file,
 * a DEM, a model: `minibay render self.json -o self.json` is refused).
 */
void CheckWritable(const std::string& fileName, const char* what);

/**
 * The name of frame i of a sequence. The one placeholder is a decimal
 * conversion `%d`, `%Nd` or `%0Nd` (N at most 2 digits): its first occurrence
 * is replaced by i; `%%` is a literal `%`; every other character of the
 * pattern is literal. Without a placeholder, `_0000` (i in four digits) is
 * inserted before the extension (`out.png` -> `out_0000.png`; a name without
 * an extension gets `_0000.png`).
 */
std::string NumberedFileName(const std::string& pattern, int i);
}

#endif
