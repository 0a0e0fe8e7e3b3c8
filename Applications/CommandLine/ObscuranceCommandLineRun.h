// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Runs the `obscurance` program for parsed options: read, compute, write, render.
#ifndef ObscuranceCommandLineRun_h
#define ObscuranceCommandLineRun_h

#include "ObscuranceCommandLineOptions.h"

/// Exit statuses of the program.
enum ObscuranceExitStatus
{
  ObscuranceExitSuccess = 0,
  ObscuranceExitBadOptions = 1,
  ObscuranceExitBadInput = 2,
  ObscuranceExitFailure = 3
};

/// Does the work; messages go to stderr (errors, progress) and stdout (timing summary).
int RunObscuranceCommand(const ObscuranceCommandLineOptions& options);

#endif
