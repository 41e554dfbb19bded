// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayImageOutput.h"

#include "MiniBayJson.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <MiniBayAtomicFile.h>

namespace minibay
{
void CheckWritable(const std::string& fileName, const char* what)
{
  std::string error;
  if (!CheckWritableFile(fileName, error))
  {
    throw SceneError(fileName + ": " + what + ": " + error);
  }
}

void WritePNGAtomically(vtkImageData* image, const std::string& fileName)
{
  std::string error;
  const bool written = WriteFileAtomically(
    fileName,
    [&](const std::string& temp, std::string& why)
    {
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(temp.c_str());
      writer->SetInputData(image);
      writer->Write();
      if (writer->GetErrorCode() != 0)
      {
        why = "writing failed (disk full?)";
        return false;
      }
      return true;
    },
    error);
  if (!written)
  {
    throw SceneError(fileName + ": output image: " + error);
  }
}

void WriteWindowPNG(vtkRenderWindow* window, const std::string& fileName)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  WritePNGAtomically(grab->GetOutput(), fileName);
}
}
