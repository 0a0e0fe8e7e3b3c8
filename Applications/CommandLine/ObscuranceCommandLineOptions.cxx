// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceCommandLineOptions.h"

#include "ObscuranceArgumentParser.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

namespace
{
/// A strict integer: optional sign and digits only, within [low, high].
bool ToInteger(const std::string& text, long long low, long long high, long long& value)
{
  if (text.empty() || text.size() > 20 ||
    text.find_first_not_of("+-0123456789") != std::string::npos)
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size() && value >= low && value <= high;
}

std::vector<std::string> Split(const std::string& text, char separator)
{
  return ObscuranceArgumentParser::Split(text, separator);
}

bool EndsWith(const std::string& text, const std::string& tail)
{
  if (text.size() < tail.size())
  {
    return false;
  }
  std::string end = text.substr(text.size() - tail.size());
  std::transform(
    end.begin(), end.end(), end.begin(), [](unsigned char c) { return std::tolower(c); });
  return end == tail;
}

bool IsIcosphereCount(long long n)
{
  return n == 12 || n == 42 || n == 162 || n == 642 || n == 2562;
}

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
  ObscuranceArgumentParser parse;
  ObscuranceCommandLineOptions& o = options;
  bool anglesGiven = false, rawDetailGiven = false;
  std::string rawDetailFlag;

  int viewFlags = 0;
  // Flags without a value.
  std::map<std::string, std::function<void()>> switches = {
    { "--spectral", [&] { o.SpectralObscurance = true; } },
    { "--saliency", [&] { o.ComputeSaliency = true; } },
    { "--best-view",
      [&]
      {
        o.View = ViewChoice::Best;
        ++viewFlags;
      } },
    { "--worst-view",
      [&]
      {
        o.View = ViewChoice::Worst;
        ++viewFlags;
      } },
    { "--ambient-only", [&] { o.AmbientOnly = true; } },
    { "--no-jittering", [&] { o.Jittering = false; } },
    { "--no-shading", [&] { o.Shading = false; } },
    { "--use-input-obscurance", [&] { o.UseInputObscurance = true; } },
    { "-q,--quiet", [&] { o.Quiet = true; } },
    { "--progress", [&] { o.Progress = 1; } },
    { "--no-progress", [&] { o.Progress = 0; } },
  };

  // Flags with a value: each returns false after setting the error.
  using Handler = std::function<bool(const std::string& flag, const std::string& value)>;
  std::map<std::string, Handler> valued = {
    { "--input",
      [&](const std::string& f, const std::string& v)
      {
        if (!o.Input.empty())
        {
          return parse.Fail(f + ": only one input (already '" + o.Input + "')");
        }
        if (v.empty())
        {
          return parse.Fail(f + ": empty file name");
        }
        o.Input = v;
        return true;
      } },
    { "--phantom",
      [&](const std::string& f, const std::string& v)
      {
        int index = 0;
        if (!parse.Choice(f, v, { "cube", "vessels", "spheres" }, index))
        {
          return false;
        }
        o.Phantom = v;
        return true;
      } },
    { "--phantom-size",
      [&](const std::string& f, const std::string& v)
      { return parse.Int(f, v, 8, 1024, o.PhantomSize); } },
    { "--array",
      [&](const std::string& f, const std::string& v)
      {
        if (v.empty())
        {
          return parse.Fail(f + ": empty array name");
        }
        o.ArrayName = v;
        return true;
      } },
    { "--dicom-series",
      [&](const std::string& f, const std::string& v)
      {
        if (v.empty())
        {
          return parse.Fail(f + ": empty series (give its number or its SeriesInstanceUID)");
        }
        o.DICOMSeries = v;
        return true;
      } },
    { "--component",
      [&](const std::string& f, const std::string& v)
      { return parse.Int(f, v, 0, 255, o.Component); } },
    { "--raw-dims",
      [&](const std::string& f, const std::string& v)
      {
        const auto parts = Split(v, ',');
        if (parts.size() != 3)
        {
          return parse.Fail(f + ": expected X,Y,Z (three positive integers), got '" + v + "'");
        }
        for (int i = 0; i < 3; ++i)
        {
          if (!parse.Int(f, parts[i], 1, 1 << 20, o.RawDimensions[i]))
          {
            return false;
          }
        }
        o.Raw = true;
        return true;
      } },
    { "--raw-type",
      [&](const std::string& f, const std::string& v)
      {
        int index = 0;
        rawDetailGiven = true;
        rawDetailFlag = f;
        if (!parse.Choice(f, v,
              { "uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64" },
              index))
        {
          return false;
        }
        o.RawType = v;
        return true;
      } },
    { "--raw-spacing",
      [&](const std::string& f, const std::string& v)
      {
        rawDetailGiven = true;
        rawDetailFlag = f;
        return parse.Triple(f, v, 0.0, 1e30, o.RawSpacing, true);
      } },
    { "--raw-origin",
      [&](const std::string& f, const std::string& v)
      {
        rawDetailGiven = true;
        rawDetailFlag = f;
        return parse.Triple(f, v, -1e30, 1e30, o.RawOrigin);
      } },
    { "--raw-endian",
      [&](const std::string& f, const std::string& v)
      {
        int index = 0;
        rawDetailGiven = true;
        rawDetailFlag = f;
        if (!parse.Choice(f, v, { "little", "big" }, index))
        {
          return false;
        }
        o.RawBigEndian = index == 1;
        return true;
      } },
    { "--raw-header-bytes",
      [&](const std::string& f, const std::string& v)
      {
        rawDetailGiven = true;
        rawDetailFlag = f;
        return parse.Integer(f, v, 0, (1LL << 40), o.RawHeaderBytes);
      } },
    { "--preset",
      [&](const std::string& f, const std::string& v)
      {
        int index = 0;
        if (!parse.Choice(f, v, { "ct-bone", "ct-soft-tissue", "angiography", "mri" }, index))
        {
          return false;
        }
        o.Preset = v;
        return true;
      } },
    { "--tf",
      [&](const std::string& f, const std::string& v)
      {
        if (v.empty())
        {
          return parse.Fail(f + ": empty file name");
        }
        o.TransferFunctionFile = v;
        return true;
      } },
    { "--tf-units",
      [&](const std::string& f, const std::string& v)
      {
        int index = 0;
        if (!parse.Choice(f, v, { "auto", "data", "relative" }, index))
        {
          return false;
        }
        o.TransferFunctionUnits = v;
        return true;
      } },
    { "--directions",
      [&](const std::string& f, const std::string& v)
      {
        long long n = 0;
        if (!ToInteger(v, 1, 1 << 30, n) || !IsIcosphereCount(n))
        {
          return parse.Fail(f + ": expected 12, 42, 162, 642 or 2562, got '" + v + "'");
        }
        o.Directions = static_cast<int>(n);
        return true;
      } },
    { "--dmax",
      [&](const std::string& f, const std::string& v)
      { return parse.Number(f, v, 0.0, 1e30, o.MaxDistance, true); } },
    { "--rho",
      [&](const std::string& f, const std::string& v)
      {
        return parse.Choice(
          f, v, { "all-or-nothing", "linear", "exponential", "sqrt" }, o.DistanceFunction);
      } },
    { "--density",
      [&](const std::string& f, const std::string& v) {
        return parse.Choice(f, v, { "intensity", "opacity" }, o.DensityMode);
      } },
    { "--ambient",
      [&](const std::string& f, const std::string& v)
      { return parse.Triple(f, v, 0.0, 1.0, o.AmbientColor); } },
    { "--saliency-radius",
      [&](const std::string& f, const std::string& v)
      { return parse.Int(f, v, 1, 2, o.SaliencyRadius); } },
    { "--saliency-weight",
      [&](const std::string& f, const std::string& v) {
        return parse.Choice(f, v, { "distance", "inverse-distance", "uniform" }, o.SaliencyWeight);
      } },
    { "--viewpoints",
      [&](const std::string& f, const std::string& v)
      {
        long long n = 0;
        if (!ToInteger(v, 1, 1 << 30, n) || !IsIcosphereCount(n))
        {
          return parse.Fail(f + ": expected 12, 42, 162, 642 or 2562, got '" + v + "'");
        }
        o.Viewpoints = static_cast<int>(n);
        return true;
      } },
    { "--output",
      [&](const std::string& f, const std::string& v)
      {
        if (!EndsWith(v, ".vti") && !EndsWith(v, ".vdb"))
        {
          return parse.Fail(f + ": the output must end in .vti or .vdb, got '" + v + "'");
        }
        o.Output = v;
        return true;
      } },
    { "--png",
      [&](const std::string& f, const std::string& v)
      {
        if (!EndsWith(v, ".png") || v.size() <= 4)
        {
          return parse.Fail(f + ": the image file must end in .png, got '" + v + "'");
        }
        o.Png = v;
        return true;
      } },
    { "--mode",
      [&](const std::string& f, const std::string& v)
      {
        for (const auto& name : Split(v, ','))
        {
          auto it = std::find_if(ModeNames.begin(), ModeNames.end(),
            [&](const std::pair<RenderMode, const char*>& m) { return name == m.second; });
          if (it == ModeNames.end())
          {
            return parse.Fail(f + ": unknown mode '" + name +
              "' (expected plain, obscurance, obscurance-only, low-high, spectral, saliency or "
              "saliency-map, comma-separated)");
          }
          if (std::find(o.Modes.begin(), o.Modes.end(), it->first) != o.Modes.end())
          {
            return parse.Fail(f + ": mode '" + name + "' given twice");
          }
          o.Modes.push_back(it->first);
        }
        return true;
      } },
    { "--size",
      [&](const std::string& f, const std::string& v)
      {
        auto parts = Split(v, 'x');
        if (parts.size() == 1)
        {
          parts.push_back(parts[0]);
        }
        long long w = 0, h = 0;
        if (parts.size() != 2 || !ToInteger(parts[0], 16, 8192, w) ||
          !ToInteger(parts[1], 16, 8192, h))
        {
          return parse.Fail(f + ": expected N or WxH with sizes in 16..8192, got '" + v + "'");
        }
        o.Width = static_cast<int>(w);
        o.Height = static_cast<int>(h);
        return true;
      } },
    { "--azimuth",
      [&](const std::string& f, const std::string& v)
      {
        anglesGiven = true;
        return parse.Number(f, v, -360.0, 360.0, o.Azimuth);
      } },
    { "--elevation",
      [&](const std::string& f, const std::string& v)
      {
        anglesGiven = true;
        return parse.Number(f, v, -90.0, 90.0, o.Elevation);
      } },
    { "--roll",
      [&](const std::string& f, const std::string& v)
      { return parse.Number(f, v, -360.0, 360.0, o.Roll); } },
    { "--view-up",
      [&](const std::string& f, const std::string& v)
      {
        if (!parse.Triple(f, v, -1e30, 1e30, o.ViewUp))
        {
          return false;
        }
        const double length = std::sqrt(
          o.ViewUp[0] * o.ViewUp[0] + o.ViewUp[1] * o.ViewUp[1] + o.ViewUp[2] * o.ViewUp[2]);
        if (!(length > 1e-12) || !std::isfinite(length))
        {
          return parse.Fail(f + ": the up vector must not be zero, got '" + v + "'");
        }
        o.ViewUpGiven = true;
        return true;
      } },
    { "--zoom",
      [&](const std::string& f, const std::string& v)
      { return parse.Number(f, v, 0.01, 100.0, o.Zoom); } },
    { "--background",
      [&](const std::string& f, const std::string& v)
      { return parse.Triple(f, v, 0.0, 1.0, o.Background); } },
    { "--low",
      [&](const std::string& f, const std::string& v)
      {
        o.LowHighGiven = true;
        return parse.Number(f, v, 0.0, 1.0, o.Low);
      } },
    { "--high",
      [&](const std::string& f, const std::string& v)
      {
        o.LowHighGiven = true;
        return parse.Number(f, v, 0.0, 1.0, o.High);
      } },
    { "--saliency-opacity",
      [&](const std::string& f, const std::string& v)
      {
        int index = 0;
        if (!parse.Choice(f, v, { "multiply", "threshold-gain" }, index))
        {
          return false;
        }
        o.SaliencyOpacityMode = index + 1;
        return true;
      } },
    { "--saliency-threshold",
      [&](const std::string& f, const std::string& v)
      { return parse.Number(f, v, 0.0, 1.0, o.SaliencyThreshold); } },
    { "--saliency-gain",
      [&](const std::string& f, const std::string& v)
      { return parse.Number(f, v, 0.0, 1000.0, o.SaliencyGain); } },
    { "--sample-distance",
      [&](const std::string& f, const std::string& v)
      { return parse.Number(f, v, 0.0, 1e30, o.SampleDistance, true); } },
    { "--report-json",
      [&](const std::string& f, const std::string& v)
      {
        if (v.empty())
        {
          return parse.Fail(f + ": empty file name");
        }
        o.ReportJson = v;
        return true;
      } },
  };

  // One parser for every program (ObscuranceArgumentParser, CLI11 underneath): arguments in
  // order, the first problem reported; --input and --mode may repeat (--input then says
  // "only one input"), every other option only once.
  for (const auto& entry : switches)
  {
    parse.AddSwitch(entry.first, entry.second);
  }
  for (const auto& entry : valued)
  {
    parse.AddOption(entry.first, entry.second, entry.first == "--input" || entry.first == "--mode");
  }
  parse.SetPositional("input", valued["--input"]);
  parse.AddHelp("-h,--help");
  parse.AddVersion("--version");
  switch (parse.Parse(arguments, error))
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

  // Combinations.
  if (o.Input.empty() == o.Phantom.empty())
  {
    error = o.Input.empty() ? "no input: give a volume file, a DICOM folder or --phantom NAME"
                            : "give either an input file or --phantom, not both";
    return ParseOutcome::Error;
  }
  if (rawDetailGiven && !o.Raw)
  {
    error = rawDetailFlag + ": raw input options need --raw-dims X,Y,Z";
    return ParseOutcome::Error;
  }
  if (o.Raw && o.Input.empty())
  {
    error = "--raw-dims: needs an input file";
    return ParseOutcome::Error;
  }
  if (!o.DICOMSeries.empty() && (o.Input.empty() || o.Raw))
  {
    error = "--dicom-series: needs a DICOM folder as the input";
    return ParseOutcome::Error;
  }
  if (o.UseInputObscurance && o.Input.empty())
  {
    error = "--use-input-obscurance: needs an input file (a .vti written with --output)";
    return ParseOutcome::Error;
  }
  if (!o.Preset.empty() && !o.TransferFunctionFile.empty())
  {
    error = "--preset and --tf: give one transfer function, not both";
    return ParseOutcome::Error;
  }
  if (o.Low > o.High)
  {
    std::ostringstream message;
    message << "--low " << o.Low << " is above --high " << o.High;
    error = message.str();
    return ParseOutcome::Error;
  }
  if (viewFlags > 1)
  {
    error = "--best-view and --worst-view: give one";
    return ParseOutcome::Error;
  }
  if (o.View != ViewChoice::Angles && anglesGiven)
  {
    error = std::string(o.View == ViewChoice::Best ? "--best-view" : "--worst-view") +
      " chooses the camera: leave out --azimuth and --elevation";
    return ParseOutcome::Error;
  }
  if (!o.Modes.empty() && o.Png.empty())
  {
    error = "--mode: needs --png FILE";
    return ParseOutcome::Error;
  }
  if (o.Png.empty() && o.Output.empty())
  {
    error = "nothing to do: give --png FILE (a rendering) and/or --output FILE (.vti, .vdb)";
    return ParseOutcome::Error;
  }
  if (!o.Png.empty() && o.Modes.empty())
  {
    o.Modes.push_back(RenderMode::Obscurance);
  }
  return ParseOutcome::Run;
}

//------------------------------------------------------------------------------
std::string ObscuranceCommandLineHelp(const std::string& program)
{
  return "Usage: " + program + R"( [options] INPUT
       )" +
    program + R"( [options] --phantom cube|vessels|spheres

Computes the obscurance of a volume (Ruiz et al. 2008) and, on request, its spectral
obscurance and saliency; writes them (.vti, .vdb) and renders the volume offscreen to PNG.

Input (one of):
  INPUT, --input FILE       .vti, .mha/.mhd, .nrrd/.nhdr, .vdb, a DICOM folder, or raw data
                            with --raw-dims
  --dicom-series S          which series of a DICOM folder: its number in the list that a
                            folder of several series prints, or its SeriesInstanceUID
  --phantom NAME            a built-in phantom: cube, vessels, spheres
  --phantom-size N          phantom voxels per axis, 8..1024 (default 96)
  --array NAME              point array to use (default: the active scalars)
  --component N             component of that array (default 0)
  --use-input-obscurance    take the Obscurance (SpectralObscurance, Saliency) arrays of the
                            input (a .vti written by --output) instead of computing them
Raw input:
  --raw-dims X,Y,Z          voxels per axis (makes INPUT a raw file)
  --raw-type T              uint8 (default), int8, uint16, int16, uint32, int32, float32,
                            float64
  --raw-spacing X,Y,Z       voxel size (default 1,1,1), positive
  --raw-origin X,Y,Z        origin (default 0,0,0)
  --raw-endian E            little (default) or big
  --raw-header-bytes N      bytes to skip at the start of the file (default 0)
Transfer function (opacity and colour of the rendering; opacity of --density opacity):
  --preset NAME             ct-bone, ct-soft-tissue, angiography, mri (default: the
                            phantom's own look; ct-bone for files)
  --tf FILE                 a transfer-function file (docs/transfer-function-format.md)
  --tf-units U              how a preset meets the data: auto (default), data, relative
Obscurance (vtkImageObscurance):
  --directions N            12, 42 (default), 162, 642, 2562
  --dmax D                  maximum occluder distance in world units (default 64 x the
                            smallest spacing)
  --rho F                   all-or-nothing, linear, exponential, sqrt (default)
  --density D               intensity (default) or opacity (through the transfer function)
  --spectral                also compute the spectral obscurance (colour bleeding) with the
                            transfer function's colours
  --ambient R,G,B           colour of unoccluded directions, in [0, 1] (default 1,1,1)
Saliency (vtkImageSaliency, vtkViewpointSaliency):
  --saliency                compute the saliency (also implied by the saliency modes and
                            the view choices); --output then writes it
  --saliency-radius R       1 or 2 (default)
  --saliency-weight W       distance (default), inverse-distance, uniform
  --viewpoints K            viewpoints ranked by --best-view/--worst-view: 12, 42, 162
                            (default), 642, 2562
Outputs:
  --output FILE             .vti (or .vdb): the volume with the arrays Obscurance and, when
                            computed, SpectralObscurance and Saliency (LZ4-compressed)
  --png FILE                render to FILE; with several modes, FILE-MODE.png for each
  --mode M[,M...]           plain, obscurance (default), obscurance-only, low-high (Fig. 1),
                            spectral, saliency (opacity x saliency, Fig. 7), saliency-map
                            (coloured by saliency, Fig. 6)
  --size N | WxH            image size in pixels, 16..8192 (default 512)
  --azimuth A               degrees about the up axis, -360..360 (default 30); the view
                            starts in front (from -y, z up)
  --elevation E             degrees, -90..90 (default 20)
  --roll R                  degrees about the view direction, -360..360 (default 0; 180
                            turns a volume whose z axis points down upright)
  --view-up X,Y,Z           the world direction shown upwards (default 0,0,1: z up; a DICOM
                            series is in patient axes, head up); the view starts from -y, or
                            from +z when the up vector is along y
  --best-view, --worst-view the most or least salient of --viewpoints viewpoints (the
                            chosen viewpoint and its direction are printed)
  --zoom Z                  camera zoom, 0.01..100 (default 1)
  --background R,G,B        in [0, 1] (default 0.1,0.1,0.12)
  --low L, --high H         obscurance below L becomes 0, above H 1 (default 0 and 1;
                            the low-high mode defaults to 0.3 and 0.7)
  --ambient-only            obscurance darkens only the ambient term
  --saliency-opacity M      saliency mode: multiply or threshold-gain (default)
  --saliency-threshold T    threshold-gain: saliency below T is transparent (default 0.2)
  --saliency-gain G         threshold-gain: opacity factor of the rest, 0..1000 (default 1)
  --sample-distance D       ray step in world units (default half the smallest spacing)
  --no-jittering            start every ray exactly on the volume's surface (VTK's
                            default): wood-grain bands on flat surfaces instead of the fine
                            noise of the default, jittered ray starts (docs/banding.md)
  --no-shading              no Blinn-Phong lighting (VTK's default for a volume): the
                            transfer function's colours, unlit
  --report-json FILE        the parameters and the seconds of each step, as JSON
Other:
  --quiet, -q               no progress bar and no timing summary
  --progress, --no-progress force the progress bar on or off (default: when stderr is a
                            terminal)
  --help, -h                this text
  --version                 the version
Values can also be given as --flag=value.  Rendering needs an X display (xvfb-run -a).
Exit status: 0 on success, 1 on bad options, 2 on bad input, 3 on a failed computation or
rendering.
)";
}
