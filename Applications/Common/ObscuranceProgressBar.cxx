// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceProgressBar.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <algorithm>
#include <iomanip>
#include <iostream>

ObscuranceProgressBar::ObscuranceProgressBar(bool enabled)
  : Enabled(enabled)
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(&ObscuranceProgressBar::OnEvent);
}

ObscuranceProgressBar::~ObscuranceProgressBar() = default;

void ObscuranceProgressBar::OnEvent(vtkObject* caller, unsigned long event, void* self, void* data)
{
  auto bar = static_cast<ObscuranceProgressBar*>(self);
  if (event == vtkCommand::ProgressEvent && data)
  {
    bar->Show(caller, *static_cast<double*>(data));
  }
  else if (event == vtkCommand::EndEvent)
  {
    bar->Finish();
  }
}

void ObscuranceProgressBar::Watch(vtkAlgorithm* algorithm, const std::string& label)
{
  if (!this->Enabled)
  {
    return;
  }
  this->Labels.emplace_back(algorithm, label);
  algorithm->AddObserver(vtkCommand::ProgressEvent, this->Callback);
  algorithm->AddObserver(vtkCommand::EndEvent, this->Callback);
}

void ObscuranceProgressBar::Report(const std::string& label, double fraction)
{
  if (this->Enabled)
  {
    this->Current = label;
    this->Draw(fraction);
  }
}

void ObscuranceProgressBar::Finish()
{
  if (this->Shown >= 0)
  {
    this->Shown = -1;
    std::cerr << "\r" << std::string(64, ' ') << "\r" << std::flush;
  }
}

void ObscuranceProgressBar::Show(vtkObject* caller, double fraction)
{
  for (const auto& entry : this->Labels)
  {
    if (entry.first == caller)
    {
      this->Current = entry.second;
    }
  }
  this->Draw(fraction);
}

void ObscuranceProgressBar::Draw(double fraction)
{
  const int percent = std::max(0, std::min(100, static_cast<int>(fraction * 100.0)));
  if (percent == this->Shown)
  {
    return;
  }
  this->Shown = percent;
  const int width = 30;
  const int filled = percent * width / 100;
  std::cerr << "\r" << std::left << std::setw(24) << this->Current.substr(0, 24) << " ["
            << std::string(filled, '#') << std::string(width - filled, '.') << "] " << std::right
            << std::setw(3) << percent << "%" << std::flush;
}
