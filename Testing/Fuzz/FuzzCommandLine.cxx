// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The `obscurance` program's argument parser (ParseObscuranceCommandLine), raw-volume header
// flags included: the bytes are the argument list, NUL-separated.  The parser must return
// (never exit, throw or crash); when it accepts, the options must be in their documented
// ranges, and an error must come with a message.
#include "ObscuranceCommandLineOptions.h"
#include "ObscuranceFuzzTarget.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
void Require(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "fuzz: %s\n", what);
    std::abort();
  }
}
}

OBSCURANCE_FUZZ_TARGET(CommandLine)(const std::uint8_t* data, std::size_t size)
{
  std::vector<std::string> arguments(1);
  for (std::size_t i = 0; i < size && arguments.size() < 64; ++i)
  {
    if (data[i] == 0)
    {
      arguments.emplace_back();
    }
    else
    {
      arguments.back().push_back(static_cast<char>(data[i]));
    }
  }
  ObscuranceCommandLineOptions options;
  std::string error;
  const ParseOutcome outcome = ParseObscuranceCommandLine(arguments, options, error);
  if (outcome == ParseOutcome::Error)
  {
    Require(!error.empty(), "an error without a message");
    return 0;
  }
  if (outcome != ParseOutcome::Run)
  {
    return 0;
  }
  const int d = options.Directions;
  Require(d == 12 || d == 42 || d == 162 || d == 642 || d == 2562, "directions");
  Require(std::isfinite(options.MaxDistance) && options.MaxDistance >= 0, "max distance");
  Require(options.Low >= 0 && options.Low <= options.High && options.High <= 1, "low/high");
  Require(options.Width > 0 && options.Height > 0, "image size");
  if (options.Raw)
  {
    for (int j = 0; j < 3; ++j)
    {
      Require(options.RawDimensions[j] >= 1, "raw dimensions");
      Require(options.RawSpacing[j] > 0 && std::isfinite(options.RawSpacing[j]), "raw spacing");
      Require(std::isfinite(options.RawOrigin[j]), "raw origin");
    }
    Require(options.RawHeaderBytes >= 0, "raw header bytes");
  }
  const double* up = options.ViewUp;
  Require(std::isfinite(up[0]) && std::isfinite(up[1]) && std::isfinite(up[2]) &&
      up[0] * up[0] + up[1] * up[1] + up[2] * up[2] > 0.0,
    "view up");
  Require(options.DICOMSeries.empty() || (!options.Input.empty() && !options.Raw),
    "DICOM series without a DICOM folder");
  for (RenderMode mode : options.Modes)
  {
    Require(RenderModeName(mode) != nullptr, "mode name");
  }
  return 0;
}
