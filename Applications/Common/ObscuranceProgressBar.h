// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef ObscuranceProgressBar_h
#define ObscuranceProgressBar_h

#include "vtkNew.h"

#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;

/**
 * @brief A one-line progress bar on stderr for the algorithms it watches.
 *
 * "LABEL [#####.....]  42%", redrawn in place when the percentage changes; Finish() clears
 * the line so that what follows (an error, the summary) starts a line of its own.  Disabled,
 * it watches nothing and draws nothing.
 */
class ObscuranceProgressBar
{
public:
  explicit ObscuranceProgressBar(bool enabled);
  ~ObscuranceProgressBar();

  /// Shows the progress and end events of `algorithm` under `label`.
  void Watch(vtkAlgorithm* algorithm, const std::string& label);

  /// Steps that are not VTK algorithms (the renders): the bar at `fraction` under `label`.
  void Report(const std::string& label, double fraction);

  /// Clears the bar's line, if it is shown.
  void Finish();

private:
  static void OnEvent(vtkObject* caller, unsigned long event, void* self, void* data);
  void Show(vtkObject* caller, double fraction);
  void Draw(double fraction);

  bool Enabled;
  int Shown = -1;
  std::string Current;
  std::vector<std::pair<vtkObject*, std::string>> Labels; // who reports, under which name
  vtkNew<vtkCallbackCommand> Callback;
};

#endif
