// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayImageOutput.h"

#include "MiniBayJson.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <MiniBayAtomicFile.h>
#include <MiniBayInputFile.h>

#include <cctype>
#include <cstdio>

namespace minibay
{
void CheckWritable(const std::string& fileName, const char* what)
{
  std::string error;
  if (!CheckWritableFile(fileName, error))
  {
    throw SceneError(fileName + ": " + what + ": " + error);
  }
  if (IsInputFile(fileName))
  {
    throw SceneError(fileName + ": " + what + ": is one of the scene's input files; refusing to overwrite it");
  }
}

namespace
{
/// Length of a frame placeholder (%d, %Nd, %0Nd) at pattern[at], or 0.
std::size_t Placeholder(const std::string& pattern, std::size_t at, int& width, bool& zeros)
{
  std::size_t j = at + 1;
  zeros = j < pattern.size() && pattern[j] == '0';
  j += zeros ? 1 : 0;
  width = 0;
  const std::size_t digits = j;
  while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])) && j - digits < 2)
  {
    width = width * 10 + (pattern[j++] - '0');
  }
  return j < pattern.size() && pattern[j] == 'd' ? j + 1 - at : 0;
}
}

std::string NumberedFileName(const std::string& pattern, int i)
{
  std::string out;
  bool replaced = false;
  for (std::size_t k = 0; k < pattern.size(); ++k)
  {
    int width = 0;
    bool zeros = false;
    std::size_t n = 0;
    if (pattern[k] == '%' && k + 1 < pattern.size() && pattern[k + 1] == '%')
    {
      out += '%';
      ++k;
    }
    else if (pattern[k] == '%' && !replaced && (n = Placeholder(pattern, k, width, zeros)) > 0)
    {
      // The format is built here from checked parts, never from the user's text.
      char num[160];
      std::snprintf(num, sizeof(num), zeros ? "%0*d" : "%*d", width, i);
      out += num;
      replaced = true;
      k += n - 1;
    }
    else
    {
      out += pattern[k];
    }
  }
  if (replaced)
  {
    return out;
  }
  char num[16];
  std::snprintf(num, sizeof(num), "_%04d", i);
  const auto dot = out.rfind('.');
  if (dot == std::string::npos || out.find('/', dot) != std::string::npos)
  {
    return out + num + ".png";
  }
  return out.substr(0, dot) + num + out.substr(dot);
}

void WritePNGAtomically(vtkImageData* image, const std::string& fileName)
{
  CheckWritable(fileName, "output image");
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
