// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef ObscuranceViewerOptions_h
#define ObscuranceViewerOptions_h

#include "ObscuranceInputOptions.h"

#include <string>

/// The viewer's options (ObscuranceViewer --help).
struct ObscuranceViewerOptions
{
  // The input flags of the obscurance program, read by the same vtkObscuranceVolumeReader
  // (Source.Input is the file or folder; empty: a phantom).
  ObscuranceInputOptions Source;
  bool PrintGeometry = false;
  double ViewUp[3] = { 0.0, 0.0, 0.0 }; // --view-up; zero: the scene's default
  std::string Phantom = "vessels";
  std::string Preset; // empty: the phantom's own look, ct-bone for files
  int Volume = 128;
  int Width = 800;
  int Coarse = 12;
  int Fine = 162;
  bool Preview = true;
  double PreviewBudget = 0.25; // seconds; 0: always 2x2x2 blocks
  bool Test = false;
  std::string Screenshot;
  std::string Timings; // --timings: JSON of the test's computation times
  double Timeout = 300.0;
};

/**
 * Parses the viewer's arguments with the project's one parser; false when the program
 * should end (help, or a problem reported on stderr), with `status` what main() returns.
 */
bool ParseObscuranceViewerOptions(
  int argc, char* argv[], ObscuranceViewerOptions& options, int& status);

#endif
