// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayScene.h"

#include <vtkAlgorithm.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>

#include <algorithm>
#include <exception>
#include <utility>
#include <vector>
#include <new>

namespace minibay
{
namespace
{
void CollectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* message = static_cast<std::string*>(clientData);
  if (message->empty() && callData)
  {
    std::string text = static_cast<const char*>(callData);
    // vtkErrorMacro prefixes "ERROR: In file, line N\nclass (ptr): ": keep the message.
    const auto pos = text.find("): ");
    if (pos != std::string::npos)
    {
      text = text.substr(pos + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    // One line, printable, bounded: a reason, never a dump.
    *message = JsonReader::Printable(text, JsonReader::MaxMessage);
  }
}

/// "what: message", the file named once when the message starts with it.
std::string Joined(const std::string& what, const std::string& message)
{
  const auto cut = what.rfind(": ");
  const std::string tail = cut == std::string::npos ? what : what.substr(cut + 2);
  if (!tail.empty() && message.compare(0, tail.size(), tail) == 0)
  {
    return (cut == std::string::npos ? std::string() : what.substr(0, cut + 2)) + message;
  }
  return what + ": " + message;
}

/// algorithm and every algorithm upstream of it, each once.
void Upstream(vtkAlgorithm* algorithm, std::vector<vtkAlgorithm*>& all)
{
  if (!algorithm || std::find(all.begin(), all.end(), algorithm) != all.end())
  {
    return;
  }
  all.push_back(algorithm);
  for (int port = 0; port < algorithm->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; c < algorithm->GetNumberOfInputConnections(port); ++c)
    {
      vtkAlgorithmOutput* input = algorithm->GetInputConnection(port, c);
      Upstream(input ? input->GetProducer() : nullptr, all);
    }
  }
}
}

void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& what)
{
  std::string message;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(CollectError);
  cb->SetClientData(&message);
  // The first error anywhere upstream is the one to report: a reader's
  // reason ("b.geojson: is a FIFO"), not the downstream filter's "request failed".
  std::vector<vtkAlgorithm*> all;
  Upstream(algorithm, all);
  std::vector<std::pair<vtkObject*, unsigned long>> tags;
  for (vtkAlgorithm* a : all)
  {
    tags.emplace_back(a, a->AddObserver(vtkCommand::ErrorEvent, cb));
    tags.emplace_back(a->GetExecutive(), a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, cb));
  }
  int ok = 0;
  std::string thrown;
  try
  {
    ok = algorithm->GetExecutive()->Update();
  }
  catch (const std::bad_alloc&)
  {
    thrown = "out of memory";
  }
  catch (const std::exception& e)
  {
    // A library's exception that escaped a reader: still one named line.
    thrown = e.what();
  }
  for (const auto& tag : tags)
  {
    tag.first->RemoveObserver(tag.second);
  }
  if (!thrown.empty())
  {
    throw SceneError(Joined(what, message.empty() ? thrown : message));
  }
  if (!ok || !message.empty())
  {
    throw SceneError(Joined(what, message.empty() ? std::string("pipeline request failed") : message));
  }
}
}
