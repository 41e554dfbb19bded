// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayExport.h"

#include <vtkMiniBayWebExporter.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace minibay
{
namespace
{
/// "WxH" as two positive sides up to 16384, or throws naming --size.
void ParseSize(const std::string& text, int size[2])
{
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &size[0], &size[1], &tail) != 2 || size[0] < 1 ||
    size[1] < 1 || size[0] > 16384 || size[1] > 16384)
  {
    throw std::runtime_error("--size: expected WxH with sides 1 to 16384, got '" + text + "'");
  }
}
}

std::string Export(const ExportOptions& o, std::vector<std::string>* warnings)
{
  if (o.Web.empty())
  {
    throw std::runtime_error("--web: the output folder is required");
  }
  if (!o.Box.empty() && o.Box.size() != 4)
  {
    throw std::runtime_error("--box: expected west south east north (4 numbers)");
  }
  int size[2];
  ParseSize(o.Size, size);
  vtkNew<vtkMiniBayWebExporter> exporter;
  exporter->SetSceneFile(o.Scene.c_str());
  exporter->SetOutputDirectory(o.Web.c_str());
  exporter->SetMaxZoom(o.MaxZoom);
  if (o.MaxTiles < 1 || o.MaxTiles > 1000000)
  {
    throw std::runtime_error("--max-tiles: " + std::to_string(o.MaxTiles) + " is outside [1, 1000000]");
  }
  exporter->SetMaxTiles(o.MaxTiles);
  exporter->SetNumberOfThreads(o.Threads);
  if (o.Box.size() == 4)
  {
    exporter->SetLonLatBox(o.Box[0], o.Box[1], o.Box[2], o.Box[3]);
  }
  exporter->SetImageSize(size);
  const bool display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff(); // the error comes back as one line
  const auto start = std::chrono::steady_clock::now();
  const bool ok = exporter->Write();
  vtkObject::SetGlobalWarningDisplay(display);
  if (!ok)
  {
    throw std::runtime_error(exporter->GetErrorMessage());
  }
  for (int i = 0; warnings && i < exporter->GetNumberOfWarnings(); ++i)
  {
    warnings->push_back(exporter->GetWarning(i));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream summary;
  summary.precision(3);
  summary << o.Web << ": " << exporter->GetNumberOfTiles() << " tiles, "
          << exporter->GetNumberOfBytes() / 1048576.0 << " MiB in " << seconds << " s";
  return summary.str();
}

int RunExport(const ExportOptions& o, bool quiet)
{
  try
  {
    std::vector<std::string> warnings;
    const std::string summary = Export(o, &warnings);
    for (const std::string& w : warnings)
    {
      std::cerr << "minibay: warning: " << w << "\n";
    }
    if (!quiet)
    {
      std::cerr << "minibay: " << summary << "\n";
    }
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "minibay: error: " << e.what() << "\n";
    return 1;
  }
}
}
