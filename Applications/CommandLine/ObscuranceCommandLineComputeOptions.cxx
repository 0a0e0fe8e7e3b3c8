// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The computation options of the `obscurance` program: the transfer function, the
// obscurance (vtkImageObscurance) and the saliency (vtkImageSaliency, vtkViewpointSaliency).
#include "ObscuranceArgumentParser.h"
#include "ObscuranceCommandLineOptionGroups.h"

#include "obscurance/Directions.h"
#include "obscurance/Settings.h"

namespace
{
/// The icosphere's direction counts, which vtkImageObscurance and vtkViewpointSaliency take.
bool IcosphereCount(
  ObscuranceArgumentParser& p, const std::string& f, const std::string& v, int& count)
{
  long long n = 0;
  if (!ObscuranceArgumentParser::ParseInteger(v, 1, 1 << 30, n) ||
    !obscurance::IsValidDirectionCount(static_cast<int>(n)))
  {
    return p.Fail(f + ": expected " + obscurance::DirectionCountsText() + ", got '" + v + "'");
  }
  count = static_cast<int>(n);
  return true;
}

void AddTransferFunctionOptions(ObscuranceArgumentParser& p, ObscuranceCommandLineOptions& o)
{
  p.AddOption("--preset",
    [&](const std::string& f, const std::string& v)
    {
      int index = 0;
      if (!p.Choice(f, v, { "ct-bone", "ct-soft-tissue", "angiography", "mri" }, index))
      {
        return false;
      }
      o.Preset = v;
      return true;
    });
  p.AddOption("--tf",
    [&](const std::string& f, const std::string& v)
    {
      if (v.empty())
      {
        return p.Fail(f + ": empty file name");
      }
      o.TransferFunctionFile = v;
      return true;
    });
  p.AddOption("--tf-units",
    [&](const std::string& f, const std::string& v)
    {
      int index = 0;
      if (!p.Choice(f, v, { "auto", "data", "relative" }, index))
      {
        return false;
      }
      o.TransferFunctionUnits = v;
      return true;
    });
}

void AddObscuranceOptions(ObscuranceArgumentParser& p, ObscuranceCommandLineOptions& o)
{
  p.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    { return IcosphereCount(p, f, v, o.Directions); });
  p.AddOption("--dmax",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, o.MaxDistance, true); });
  p.AddOption("--rho",
    [&](const std::string& f, const std::string& v)
    {
      std::vector<std::string> names; // in the enum's order: the index is the function
      for (int function = 0; function < obscurance::NumberOfDistanceFunctions; ++function)
      {
        names.emplace_back(obscurance::DistanceFunctionOptionName(function));
      }
      return p.Choice(f, v, names, o.DistanceFunction);
    });
  p.AddOption("--density",
    [&](const std::string& f, const std::string& v) {
      return p.Choice(f, v, { "intensity", "opacity" }, o.DensityMode);
    });
  p.AddOption("--ambient",
    [&](const std::string& f, const std::string& v)
    { return p.Triple(f, v, 0.0, 1.0, o.AmbientColor); });
  p.AddSwitch("--spectral", [&] { o.SpectralObscurance = true; });
}

void AddSaliencyOptions(ObscuranceArgumentParser& p, ObscuranceCommandLineOptions& o)
{
  p.AddSwitch("--saliency", [&] { o.ComputeSaliency = true; });
  p.AddOption("--saliency-radius",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 2, o.SaliencyRadius); });
  p.AddOption("--saliency-weight",
    [&](const std::string& f, const std::string& v) {
      return p.Choice(f, v, { "distance", "inverse-distance", "uniform" }, o.SaliencyWeight);
    });
  p.AddOption("--viewpoints",
    [&](const std::string& f, const std::string& v)
    { return IcosphereCount(p, f, v, o.Viewpoints); });
}
} // namespace

void AddCommandLineComputeOptions(ObscuranceCommandLineParse& parse)
{
  AddTransferFunctionOptions(parse.Parser, parse.Options);
  AddObscuranceOptions(parse.Parser, parse.Options);
  AddSaliencyOptions(parse.Parser, parse.Options);
}

bool CheckCommandLineComputeOptions(ObscuranceCommandLineParse& parse, std::string& error)
{
  const ObscuranceCommandLineOptions& o = parse.Options;
  if (!o.Preset.empty() && !o.TransferFunctionFile.empty())
  {
    error = "--preset and --tf: give one transfer function, not both";
    return false;
  }
  return true;
}
