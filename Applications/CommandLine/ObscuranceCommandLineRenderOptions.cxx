// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The rendering options of the `obscurance` program: the camera and the look of the images.
#include "ObscuranceArgumentParser.h"
#include "ObscuranceCommandLineOptionGroups.h"

#include <cmath>
#include <sstream>

namespace
{
void AddCameraOptions(ObscuranceCommandLineParse& parse)
{
  ObscuranceArgumentParser& p = parse.Parser;
  ObscuranceCommandLineOptions& o = parse.Options;
  bool& anglesGiven = parse.AnglesGiven;
  int& viewFlags = parse.ViewFlags;
  p.AddSwitch("--best-view",
    [&]
    {
      o.View = ViewChoice::Best;
      ++viewFlags;
    });
  p.AddSwitch("--worst-view",
    [&]
    {
      o.View = ViewChoice::Worst;
      ++viewFlags;
    });
  p.AddOption("--azimuth",
    [&](const std::string& f, const std::string& v)
    {
      anglesGiven = true;
      return p.Number(f, v, -360.0, 360.0, o.Azimuth);
    });
  p.AddOption("--elevation",
    [&](const std::string& f, const std::string& v)
    {
      anglesGiven = true;
      return p.Number(f, v, -90.0, 90.0, o.Elevation);
    });
  p.AddOption("--roll",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, -360.0, 360.0, o.Roll); });
  p.AddOption("--view-up",
    [&](const std::string& f, const std::string& v)
    {
      if (!p.Triple(f, v, -1e30, 1e30, o.ViewUp))
      {
        return false;
      }
      const double length = std::sqrt(
        o.ViewUp[0] * o.ViewUp[0] + o.ViewUp[1] * o.ViewUp[1] + o.ViewUp[2] * o.ViewUp[2]);
      if (!(length > 1e-12) || !std::isfinite(length))
      {
        return p.Fail(f + ": the up vector must not be zero, got '" + v + "'");
      }
      o.ViewUpGiven = true;
      return true;
    });
  p.AddOption("--zoom",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.01, 100.0, o.Zoom); });
}

void AddLookOptions(ObscuranceArgumentParser& p, ObscuranceCommandLineOptions& o)
{
  p.AddOption("--background",
    [&](const std::string& f, const std::string& v)
    { return p.Triple(f, v, 0.0, 1.0, o.Background); });
  p.AddOption("--low",
    [&](const std::string& f, const std::string& v)
    {
      o.LowHighGiven = true;
      return p.Number(f, v, 0.0, 1.0, o.Low);
    });
  p.AddOption("--high",
    [&](const std::string& f, const std::string& v)
    {
      o.LowHighGiven = true;
      return p.Number(f, v, 0.0, 1.0, o.High);
    });
  p.AddSwitch("--ambient-only", [&] { o.AmbientOnly = true; });
  p.AddOption("--saliency-opacity",
    [&](const std::string& f, const std::string& v)
    {
      int index = 0;
      if (!p.Choice(f, v, { "multiply", "threshold-gain" }, index))
      {
        return false;
      }
      o.SaliencyOpacityMode = index + 1;
      return true;
    });
  p.AddOption("--saliency-threshold",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1.0, o.SaliencyThreshold); });
  p.AddOption("--saliency-gain",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1000.0, o.SaliencyGain); });
  p.AddOption("--sample-distance",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, o.SampleDistance, true); });
  p.AddSwitch("--no-jittering", [&] { o.Jittering = false; });
  p.AddSwitch("--no-shading", [&] { o.Shading = false; });
}
} // namespace

void AddCommandLineRenderOptions(ObscuranceCommandLineParse& parse)
{
  AddCameraOptions(parse);
  AddLookOptions(parse.Parser, parse.Options);
}

bool CheckCommandLineRenderOptions(ObscuranceCommandLineParse& parse, std::string& error)
{
  const ObscuranceCommandLineOptions& o = parse.Options;
  if (o.Low > o.High)
  {
    std::ostringstream message;
    message << "--low " << o.Low << " is above --high " << o.High;
    error = message.str();
    return false;
  }
  if (parse.ViewFlags > 1)
  {
    error = "--best-view and --worst-view: give one";
    return false;
  }
  if (o.View != ViewChoice::Angles && parse.AnglesGiven)
  {
    error = std::string(o.View == ViewChoice::Best ? "--best-view" : "--worst-view") +
      " chooses the camera: leave out --azimuth and --elevation";
    return false;
  }
  return true;
}
