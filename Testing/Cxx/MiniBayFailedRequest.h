// SPDX-License-Identifier: BSD-3-Clause
// A bad-input check shared by MiniBay's C++ tests: a polydata source's
// request fails with one error carrying every expected word, and its output
// is empty.
#ifndef MiniBayFailedRequest_h
#define MiniBayFailedRequest_h

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkTestErrorObserver.h"

#include <iostream>
#include <string>
#include <vector>

namespace minibay_test
{
/// Updates `source`; true when the request failed, with an error holding every word and no points out.
inline bool ExpectFailedRequest(vtkPolyDataAlgorithm* source, const std::vector<std::string>& words)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  source->AddObserver(vtkCommand::ErrorEvent, errors);
  source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  const int ok = source->GetExecutive()->Update();
  const std::string msg = errors->GetErrorMessage();
  const std::size_t tag = msg.find("): ");
  std::cout << "-> " << msg.substr(tag == std::string::npos ? 0 : tag + 3) << "\n";
  if (ok != 0 || !errors->GetError() || source->GetOutput()->GetNumberOfPoints() != 0)
  {
    std::cerr << "expected a failed request\n";
    return false;
  }
  for (const auto& w : words)
  {
    if (msg.find(w) == std::string::npos)
    {
      std::cerr << "error message lacks '" << w << "'\n";
      return false;
    }
  }
  return true;
}
}

#endif
