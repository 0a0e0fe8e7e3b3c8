// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The output options of the `obscurance` program: the files it writes, the modes it
// renders, the image size, and what it prints (progress, quiet).
#include "ObscuranceArgumentParser.h"
#include "ObscuranceCommandLineOptionGroups.h"

#include <algorithm>
#include <cctype>

namespace
{
/// Case-insensitive: "HEAD.VTI" ends with ".vti".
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

void AddFileOptions(ObscuranceArgumentParser& p, ObscuranceCommandLineOptions& o)
{
  p.AddOption("--output",
    [&](const std::string& f, const std::string& v)
    {
      if (!EndsWith(v, ".vti") && !EndsWith(v, ".vdb"))
      {
        return p.Fail(f + ": the output must end in .vti or .vdb, got '" + v + "'");
      }
      o.Output = v;
      return true;
    });
  p.AddOption("--png",
    [&](const std::string& f, const std::string& v)
    {
      if (!EndsWith(v, ".png") || v.size() <= 4)
      {
        return p.Fail(f + ": the image file must end in .png, got '" + v + "'");
      }
      o.Png = v;
      return true;
    });
  p.AddOption("--report-json",
    [&](const std::string& f, const std::string& v)
    {
      if (v.empty())
      {
        return p.Fail(f + ": empty file name");
      }
      o.ReportJson = v;
      return true;
    });
}

void AddImageOptions(ObscuranceArgumentParser& p, ObscuranceCommandLineOptions& o)
{
  // Repeatable: the modes of every --mode are rendered, each once.
  p.AddOption(
    "--mode",
    [&](const std::string& f, const std::string& v)
    {
      for (const auto& name : ObscuranceArgumentParser::Split(v, ','))
      {
        RenderMode mode = RenderMode::Obscurance;
        if (!RenderModeFromName(name, mode))
        {
          return p.Fail(f + ": unknown mode '" + name +
            "' (expected plain, obscurance, obscurance-only, low-high, spectral, saliency or "
            "saliency-map, comma-separated)");
        }
        if (std::find(o.Modes.begin(), o.Modes.end(), mode) != o.Modes.end())
        {
          return p.Fail(f + ": mode '" + name + "' given twice");
        }
        o.Modes.push_back(mode);
      }
      return true;
    },
    true);
  p.AddOption("--size",
    [&](const std::string& f, const std::string& v)
    {
      auto parts = ObscuranceArgumentParser::Split(v, 'x');
      if (parts.size() == 1)
      {
        parts.push_back(parts[0]);
      }
      long long w = 0, h = 0;
      if (parts.size() != 2 || !ObscuranceArgumentParser::ParseInteger(parts[0], 16, 8192, w) ||
        !ObscuranceArgumentParser::ParseInteger(parts[1], 16, 8192, h))
      {
        return p.Fail(f + ": expected N or WxH with sizes in 16..8192, got '" + v + "'");
      }
      o.Width = static_cast<int>(w);
      o.Height = static_cast<int>(h);
      return true;
    });
}

void AddMessageOptions(ObscuranceArgumentParser& p, ObscuranceCommandLineOptions& o)
{
  p.AddSwitch("-q,--quiet", [&] { o.Quiet = true; });
  p.AddSwitch("--progress", [&] { o.Progress = 1; });
  p.AddSwitch("--no-progress", [&] { o.Progress = 0; });
}
} // namespace

void AddCommandLineOutputOptions(ObscuranceCommandLineParse& parse)
{
  AddFileOptions(parse.Parser, parse.Options);
  AddImageOptions(parse.Parser, parse.Options);
  AddMessageOptions(parse.Parser, parse.Options);
}

bool CheckCommandLineOutputOptions(ObscuranceCommandLineParse& parse, std::string& error)
{
  ObscuranceCommandLineOptions& o = parse.Options;
  if (!o.Modes.empty() && o.Png.empty())
  {
    error = "--mode: needs --png FILE";
    return false;
  }
  if (o.Png.empty() && o.Output.empty())
  {
    error = "nothing to do: give --png FILE (a rendering) and/or --output FILE (.vti, .vdb)";
    return false;
  }
  if (!o.Png.empty() && o.Modes.empty())
  {
    o.Modes.push_back(RenderMode::Obscurance);
  }
  return true;
}
