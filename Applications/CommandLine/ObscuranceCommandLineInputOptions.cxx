// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The input options of the `obscurance` program: a file (the flags every program shares,
// ObscuranceInputOptions) or a phantom, the array and its component.
#include "ObscuranceArgumentParser.h"
#include "ObscuranceCommandLineOptionGroups.h"

void AddCommandLineInputOptions(ObscuranceCommandLineParse& parse)
{
  ObscuranceArgumentParser& p = parse.Parser;
  ObscuranceCommandLineOptions& o = parse.Options;
  o.AddTo(p); // --input (and a plain argument), --dicom-series, --raw-*
  p.AddOption("--phantom",
    [&](const std::string& f, const std::string& v)
    {
      int index = 0;
      if (!p.Choice(f, v, { "cube", "vessels", "spheres" }, index))
      {
        return false;
      }
      o.Phantom = v;
      return true;
    });
  p.AddOption("--phantom-size",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 8, 1024, o.PhantomSize); });
  p.AddOption("--array",
    [&](const std::string& f, const std::string& v)
    {
      if (v.empty())
      {
        return p.Fail(f + ": empty array name");
      }
      o.ArrayName = v;
      return true;
    });
  p.AddOption("--component",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 0, 255, o.Component); });
  p.AddSwitch("--use-input-obscurance", [&] { o.UseInputObscurance = true; });
}

bool CheckCommandLineInputOptions(ObscuranceCommandLineParse& parse, std::string& error)
{
  const ObscuranceCommandLineOptions& o = parse.Options;
  if (o.Input.empty() == o.Phantom.empty())
  {
    error = o.Input.empty() ? "no input: give a volume file, a DICOM folder or --phantom NAME"
                            : "give either an input file or --phantom, not both";
    return false;
  }
  if (!o.RawDetailFlag.empty() && !o.Raw)
  {
    error = o.RawDetailFlag + ": raw input options need --raw-dims X,Y,Z";
    return false;
  }
  if (o.Raw && o.Input.empty())
  {
    error = "--raw-dims: needs an input file";
    return false;
  }
  if (!o.DICOMSeries.empty() && (o.Input.empty() || o.Raw))
  {
    error = "--dicom-series: needs a DICOM folder as the input";
    return false;
  }
  if (o.UseInputObscurance && o.Input.empty())
  {
    error = "--use-input-obscurance: needs an input file (a .vti written with --output)";
    return false;
  }
  return true;
}
