// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayScene.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>

#include <exception>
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
    *message = text;
  }
}
}

void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& what)
{
  std::string message;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(CollectError);
  cb->SetClientData(&message);
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ErrorEvent, cb);
  const unsigned long tag2 = algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, cb);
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
  algorithm->RemoveObserver(tag);
  algorithm->GetExecutive()->RemoveObserver(tag2);
  if (!thrown.empty())
  {
    throw SceneError(what + ": " + (message.empty() ? thrown : message));
  }
  if (!ok || !message.empty())
  {
    throw SceneError(what + ": " + (message.empty() ? std::string("pipeline request failed") : message));
  }
}
}
