// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef ObscuranceMessageCollector_h
#define ObscuranceMessageCollector_h

#include "vtkNew.h"

#include <string>

class vtkCallbackCommand;
class vtkObject;

/**
 * @brief Collects the VTK error and warning events of the objects it watches.
 *
 * So that VTK does not print its own multi-line messages: the first error's text is kept
 * (without VTK's "ERROR: In file, line N" prefix) for the program's one-line message, and
 * each warning is written to stderr as "warning: TEXT".
 */
class ObscuranceMessageCollector
{
public:
  ObscuranceMessageCollector();
  ~ObscuranceMessageCollector();

  void Watch(vtkObject* object);

  /// The first error since the last call (then forgotten), empty when none.
  std::string Take();

private:
  static void OnEvent(vtkObject*, unsigned long event, void* self, void* data);

  vtkNew<vtkCallbackCommand> Callback;
  std::string Errors;
};

#endif
