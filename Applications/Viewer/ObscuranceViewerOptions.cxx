// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The viewer's --help and its parse (the project's one parser, ObscuranceArgumentParser).
#include "ObscuranceViewerOptions.h"

#include "ObscuranceArgumentParser.h"

#include "vtkImageObscurance.h"
#include "vtkObscuranceTransferFunctionPresets.h"

#include <iostream>
#include <string>

namespace
{
void Usage(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options]\n\n"
     << "Interactive obscurance-based volume rendering (Ruiz et al. 2008).  Sliders: low, high\n"
     << "(shader uniforms, immediate), opacity threshold and window (recompute the obscurance:\n"
     << "coarse while the slider moves, refined when it stops, in a background thread).\n"
     << "Keys (press h in the window for this list):\n"
     << "  m  shading mode: modulate, spectral (colour bleeding), obscurance only\n"
     << "  r  rho function: " << vtkImageObscurance::GetDistanceFunctionOptionNamesAsString()
     << "\n"
     << "  d  refined number of directions: 42, 162, 642\n"
     << "  + / -  dmax x2 / /2\n"
     << "  o  obscurance on / off        a  ambient-only on / off\n"
     << "  h  help overlay               q  quit\n"
     << "Mouse: rotate (left), pan (middle), zoom (right / wheel).\n\n"
     << "  INPUT (or --input)  a volume instead of a phantom; the input flags:\n"
     << ObscuranceInputOptions::Help()
     << "  --view-up X,Y,Z     the world direction shown upwards, seen from -y (default: z\n"
     << "                      for DICOM series and phantoms, -z for other CT and MRI files)\n"
     << "  --print-geometry    print the volume's dimensions, origin, spacing, direction\n"
     << "                      and range as JSON and exit (no window)\n"
     << "  --phantom NAME      vessels (default), cube, spheres\n"
     << "  --preset NAME       colours and initial opacity: ct-bone, ct-soft-tissue,\n"
     << "                      angiography, mri (default: the phantom's own; ct-bone for files)\n"
     << "  --volume N          phantom size N^3 (default 128)\n"
     << "  --width W           the picture's width and height (default 800; the control\n"
     << "                      panel and the status bar come beside and below it)\n"
     << "  --coarse N          directions while editing (default 12)\n"
     << "  --fine N            directions of the refinement (default 162)\n"
     << "  --no-preview        the coarse stage at full resolution (default: a preview, the\n"
     << "                      APPROXIMATE obscurance of the 2x-downsampled density)\n"
     << "  --preview-budget S  seconds a preview may take (default 0.25): when one takes\n"
     << "                      longer, the next averages 3x3x3 or 4x4x4 blocks; 0: always 2\n"
     << "  --test              scripted interaction: drive the sliders, check, exit (0: passed)\n"
     << "  --screenshot FILE   with --test: PNG of the final frame\n"
     << "  --timings FILE      with --test: the time of every preview and refinement, as JSON\n"
     << "  --timeout S         with --test: fail after S seconds (default 300)\n"
     << "  --help              this text\n";
}

} // namespace

bool ParseObscuranceViewerOptions(int argc, char* argv[], ObscuranceViewerOptions& o, int& status)
{
  // The project's one parser (and the obscurance program's input flags): --flag value or
  // --flag=value, strict numbers, the first problem reported.
  ObscuranceArgumentParser p;
  o.Source.AddTo(p);
  p.AddText("--phantom", o.Phantom);
  p.AddText("--preset", o.Preset);
  p.AddText("--screenshot", o.Screenshot);
  p.AddOption("--volume",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 16, 1024, o.Volume); });
  p.AddOption("--width",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 200, 4096, o.Width); });
  p.AddOption("--coarse",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1 << 20, o.Coarse); });
  p.AddOption("--fine",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1 << 20, o.Fine); });
  p.AddOption("--timeout",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e9, o.Timeout, true); });
  p.AddOption("--view-up",
    [&](const std::string& f, const std::string& v)
    {
      const double* u = o.ViewUp;
      if (!p.Triple(f, v, -1e30, 1e30, o.ViewUp))
      {
        return false;
      }
      return u[0] * u[0] + u[1] * u[1] + u[2] * u[2] > 0.0 ||
        p.Fail(f + ": the up vector must not be zero, got '" + v + "'");
    });
  p.AddSwitch("--test", [&] { o.Test = true; });
  p.AddText("--timings", o.Timings);
  p.AddSwitch("--no-preview", [&] { o.Preview = false; });
  p.AddOption("--preview-budget",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e9, o.PreviewBudget); });
  p.AddSwitch("--print-geometry", [&] { o.PrintGeometry = true; });
  p.AddHelp("-h,--help");
  if (!p.ParseProgramArguments(
        argc, argv, [&](std::ostream& os) { Usage(os, argv[0]); }, status))
  {
    return false;
  }
  if (o.Phantom != "vessels" && o.Phantom != "cube" && o.Phantom != "spheres")
  {
    status =
      ObscuranceArgumentParser::UsageError(argv[0], std::string("Unknown phantom: ") + o.Phantom);
    return false;
  }
  if (!o.Preset.empty() &&
    vtkObscuranceTransferFunctionPresets::GetPresetFromName(o.Preset.c_str()) < 0)
  {
    status =
      ObscuranceArgumentParser::UsageError(argv[0], std::string("Unknown preset: ") + o.Preset);
    return false;
  }
  if (!vtkImageObscurance::IsValidNumberOfDirections(o.Coarse) ||
    !vtkImageObscurance::IsValidNumberOfDirections(o.Fine))
  {
    status = ObscuranceArgumentParser::UsageError(argv[0],
      std::string("--coarse and --fine must be ") +
        vtkImageObscurance::GetValidDirectionCountsAsString());
    return false;
  }
  if (o.Volume < 16 || o.Volume > 1024 || o.Width < 200 || o.Width > 4096 || !(o.Timeout > 0))
  {
    status = ObscuranceArgumentParser::UsageError(
      argv[0], "--volume must be in [16, 1024], --width in [200, 4096], --timeout > 0");
    return false;
  }
  return true;
}
