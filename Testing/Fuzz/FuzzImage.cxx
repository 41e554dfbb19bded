// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: a glTF texture (PNG or JPEG bytes) through MiniBayImageCheck,
// the validation that runs before VTK's image readers see a texture; what
// passes is then decoded from memory by vtkPNGReader or vtkJPEGReader, as
// the glTF reader would, which must never crash or abort either.
#include "MiniBayFuzzUtilities.h"

#include <MiniBayImageCheck.h>

#include <vtkImageData.h>
#include <vtkJPEGReader.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  std::string error;
  std::uint64_t bytes = 0;
  if (!minibay::CheckImage(data, size, error, &bytes))
  {
    return 0;
  }
  if (minibay::DetectImageType(data, size) == minibay::ImageType::PNG)
  {
    vtkNew<vtkPNGReader> reader;
    reader->SetMemoryBuffer(data);
    reader->SetMemoryBufferLength(size);
    reader->Update();
  }
  else
  {
    vtkNew<vtkJPEGReader> reader;
    reader->SetMemoryBuffer(data);
    reader->SetMemoryBufferLength(size);
    reader->Update();
  }
  return 0;
}
