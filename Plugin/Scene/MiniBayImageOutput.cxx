// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayImageOutput.h"

#include "MiniBayJson.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>
#include <vtksys/SystemTools.hxx>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace minibay
{
void CheckWritable(const std::string& fileName, const char* what)
{
  std::string dir = vtksys::SystemTools::GetFilenamePath(fileName);
  if (dir.empty())
  {
    dir = ".";
  }
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    throw SceneError(fileName + ": " + what + ": folder '" + dir + "' does not exist");
  }
  if (vtksys::SystemTools::FileIsDirectory(fileName))
  {
    throw SceneError(fileName + ": " + what + ": is a folder, not a file");
  }
  if (access(dir.c_str(), W_OK) != 0)
  {
    throw SceneError(fileName + ": " + what + ": folder '" + dir + "' is not writable (" +
      std::strerror(errno) + ")");
  }
}

void WritePNGAtomically(vtkImageData* image, const std::string& fileName)
{
  CheckWritable(fileName, "output image");
  const std::string tmp = fileName + ".tmp-" + std::to_string(getpid());
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::remove(tmp.c_str());
    throw SceneError(fileName + ": output image: writing failed (disk full?)");
  }
  if (std::rename(tmp.c_str(), fileName.c_str()) != 0)
  {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw SceneError(fileName + ": output image: cannot rename into place (" + why + ")");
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
