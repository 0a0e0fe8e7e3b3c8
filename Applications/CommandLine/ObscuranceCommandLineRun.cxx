// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The driver of a run: the early checks, then the steps in order (ObscuranceCommand.h).
#include "ObscuranceCommandLineRun.h"

#include "ObscuranceCommand.h"

#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <unistd.h>

ObscuranceCommand::ObscuranceCommand(const ObscuranceCommandLineOptions& options)
  : Options(options)
  , Progress(
      options.Progress == 1 || (options.Progress == -1 && !options.Quiet && isatty(fileno(stderr))))
{
}

void ObscuranceCommand::Timed(const std::string& step, const std::function<void()>& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  this->Steps.emplace_back(step, seconds.count());
}

bool ObscuranceCommand::HasExtension(const std::string& path, const char* extension)
{
  std::string last = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(
    last.begin(), last.end(), last.begin(), [](unsigned char c) { return std::tolower(c); });
  return last == extension;
}

void ObscuranceCommand::Check()
{
  const auto& o = this->Options;
#ifndef OBSCURANCE_CLI_HAS_VDB
  // (A .vdb input is refused by the reader, with the same words.)
  if (!o.Output.empty() && HasExtension(o.Output, ".vdb"))
  {
    throw Failure{ ObscuranceExitBadInput,
      o.Output +
        ": .vdb files need OpenVDB support, and this build of obscurance has none (the "
        "Obscurance::IO module); use .vti" };
  }
#endif
  if (!o.Png.empty())
  {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      throw Failure{ ObscuranceExitFailure,
        "--png: rendering needs an X display (DISPLAY is unset); run under xvfb-run -a" };
    }
  }
  for (const std::string& path : { o.Output, o.Png, o.ReportJson })
  {
    if (path.empty())
    {
      continue;
    }
    const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
    if (!folder.empty() && !vtksys::SystemTools::FileIsDirectory(folder))
    {
      throw Failure{ ObscuranceExitBadInput, path + ": the folder " + folder + " does not exist" };
    }
  }
  this->NeedSpectral = o.SpectralObscurance ||
    std::find(o.Modes.begin(), o.Modes.end(), RenderMode::Spectral) != o.Modes.end();
  this->NeedSaliency = o.ComputeSaliency || o.View != ViewChoice::Angles ||
    std::any_of(o.Modes.begin(), o.Modes.end(), RenderModeNeedsSaliency);
  this->NeedObscurance = this->NeedSpectral || this->NeedSaliency || !o.Output.empty() ||
    std::any_of(o.Modes.begin(), o.Modes.end(), RenderModeNeedsObscurance);
}

int ObscuranceCommand::Run()
{
  try
  {
    this->Check();
    this->Read();
    this->SelectArray();
    this->BuildTransferFunction();
    if (this->NeedObscurance)
    {
      this->ComputeObscurance();
    }
    if (this->NeedSaliency)
    {
      this->ComputeSaliency();
    }
    if (this->Options.View != ViewChoice::Angles)
    {
      this->ComputeViews();
    }
    if (!this->Options.Output.empty())
    {
      this->WriteOutput();
    }
    if (!this->Options.Png.empty())
    {
      this->Render();
    }
    this->Report();
  }
  catch (const Failure& failure)
  {
    this->Progress.Finish(); // the error starts a line of its own
    std::cerr << "obscurance: error: " << failure.Message << "\n";
    return failure.Status;
  }
  return ObscuranceExitSuccess;
}

//------------------------------------------------------------------------------
int RunObscuranceCommand(const ObscuranceCommandLineOptions& options)
{
  ObscuranceCommand command(options);
  return command.Run();
}
