// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// obscurance: the command-line renderer of VTK Obscurance.  `obscurance --help` lists the
// options; ObscuranceCommandLineOptions.cxx parses them (a file per group of options) and
// ObscuranceCommandLineRun.cxx runs the steps (a file per step, ObscuranceCommand.h).
#include "ObscuranceArgumentParser.h"
#include "ObscuranceCommandLineOptions.h"
#include "ObscuranceCommandLineRun.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  ObscuranceCommandLineOptions options;
  std::string error;
  switch (ParseObscuranceCommandLine(arguments, options, error))
  {
    case ParseOutcome::Help:
      std::cout << ObscuranceCommandLineHelp("obscurance");
      return ObscuranceExitSuccess;
    case ParseOutcome::Version:
      std::cout << "obscurance (VTK Obscurance) " OBSCURANCE_VERSION "\n";
      return ObscuranceExitSuccess;
    case ParseOutcome::Error:
      // The same output as every program of the project (ObscuranceArgumentParser).
      static_assert(ObscuranceExitBadOptions == EXIT_FAILURE, "UsageError's status");
      return ObscuranceArgumentParser::UsageError("obscurance", error);
    case ParseOutcome::Run:
      break;
  }
  return RunObscuranceCommand(options);
}
