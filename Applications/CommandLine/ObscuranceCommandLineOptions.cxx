// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceCommandLineOptions.h"

#include "ObscuranceArgumentParser.h"
#include "ObscuranceCommandLineOptionGroups.h"

#include <cerrno>
#include <cstdlib>
#include <utility>

namespace
{
const std::vector<std::pair<RenderMode, const char*>> ModeNames = { { RenderMode::Plain, "plain" },
  { RenderMode::Obscurance, "obscurance" }, { RenderMode::ObscuranceOnly, "obscurance-only" },
  { RenderMode::LowHigh, "low-high" }, { RenderMode::Spectral, "spectral" },
  { RenderMode::Saliency, "saliency" }, { RenderMode::SaliencyMap, "saliency-map" } };
} // namespace

//------------------------------------------------------------------------------
const char* RenderModeName(RenderMode mode)
{
  for (const auto& entry : ModeNames)
  {
    if (entry.first == mode)
    {
      return entry.second;
    }
  }
  return "unknown";
}

bool RenderModeFromName(const std::string& name, RenderMode& mode)
{
  for (const auto& entry : ModeNames)
  {
    if (name == entry.second)
    {
      mode = entry.first;
      return true;
    }
  }
  return false;
}

bool RenderModeNeedsObscurance(RenderMode mode)
{
  return mode != RenderMode::Plain;
}

bool RenderModeNeedsSaliency(RenderMode mode)
{
  return mode == RenderMode::Saliency || mode == RenderMode::SaliencyMap;
}

//------------------------------------------------------------------------------
ParseOutcome ParseObscuranceCommandLine(const std::vector<std::string>& arguments,
  ObscuranceCommandLineOptions& options, std::string& error)
{
  options = ObscuranceCommandLineOptions();
  error.clear();
  // One parser for every program (ObscuranceArgumentParser, CLI11 underneath): arguments in
  // order, the first problem reported; --input and --mode may repeat (--input then says
  // "only one input"), every other option only once.
  ObscuranceArgumentParser parser;
  ObscuranceCommandLineParse parse{ parser, options };
  AddCommandLineInputOptions(parse);
  AddCommandLineComputeOptions(parse);
  AddCommandLineRenderOptions(parse);
  AddCommandLineOutputOptions(parse);
  parser.AddHelp("-h,--help");
  parser.AddVersion("--version");
  switch (parser.Parse(arguments, error))
  {
    case ObscuranceArgumentParser::Result::Help:
      return ParseOutcome::Help;
    case ObscuranceArgumentParser::Result::Version:
      return ParseOutcome::Version;
    case ObscuranceArgumentParser::Result::Error:
      return ParseOutcome::Error;
    case ObscuranceArgumentParser::Result::Run:
      break;
  }

  // Combinations, in this order: the first problem is the one reported.
  if (!CheckCommandLineInputOptions(parse, error) ||
    !CheckCommandLineComputeOptions(parse, error) || !CheckCommandLineRenderOptions(parse, error) ||
    !CheckCommandLineOutputOptions(parse, error))
  {
    return ParseOutcome::Error;
  }
  return ParseOutcome::Run;
}
