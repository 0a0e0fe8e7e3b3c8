// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceMessageCollector.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObject.h"

#include <iostream>
#include <utility>

ObscuranceMessageCollector::ObscuranceMessageCollector()
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(&ObscuranceMessageCollector::OnEvent);
}

ObscuranceMessageCollector::~ObscuranceMessageCollector() = default;

void ObscuranceMessageCollector::OnEvent(vtkObject*, unsigned long event, void* self, void* data)
{
  auto collector = static_cast<ObscuranceMessageCollector*>(self);
  std::string text = data ? static_cast<const char*>(data) : "";
  // "ERROR: In file, line N\nvtkClass (0x...): message": keep the message.
  const auto at = text.find("): ");
  if (at != std::string::npos)
  {
    text = text.substr(at + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  if (event == vtkCommand::ErrorEvent)
  {
    if (collector->Errors.empty())
    {
      collector->Errors = text;
    }
  }
  else
  {
    std::cerr << "warning: " << text << "\n";
  }
}

void ObscuranceMessageCollector::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  object->AddObserver(vtkCommand::WarningEvent, this->Callback);
}

std::string ObscuranceMessageCollector::Take()
{
  std::string first;
  std::swap(first, this->Errors);
  return first;
}
