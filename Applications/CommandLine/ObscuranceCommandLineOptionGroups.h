// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The groups of the `obscurance` program's options, private to ParseObscuranceCommandLine():
// each group registers its flags on the parser and, after the parse, checks the
// combinations that concern it.  The checks run in the order of the groups below (input,
// computation, rendering, output), so that the first problem reported stays the same.
#ifndef ObscuranceCommandLineOptionGroups_h
#define ObscuranceCommandLineOptionGroups_h

#include "ObscuranceCommandLineOptions.h"

#include <string>

class ObscuranceArgumentParser;

/// One parse: the parser, the options it fills, and what the checks need to know besides.
struct ObscuranceCommandLineParse
{
  ObscuranceArgumentParser& Parser;
  ObscuranceCommandLineOptions& Options;
  bool AnglesGiven = false; ///< --azimuth or --elevation
  int ViewFlags = 0;        ///< how many of --best-view and --worst-view
};

///@{
/// Input: a file (ObscuranceInputOptions' flags) or a phantom, the array and its component.
void AddCommandLineInputOptions(ObscuranceCommandLineParse& parse);
bool CheckCommandLineInputOptions(ObscuranceCommandLineParse& parse, std::string& error);
///@}

///@{
/// Computation: the transfer function, the obscurance and the saliency.
void AddCommandLineComputeOptions(ObscuranceCommandLineParse& parse);
bool CheckCommandLineComputeOptions(ObscuranceCommandLineParse& parse, std::string& error);
///@}

///@{
/// Rendering: the camera and the look of the images.
void AddCommandLineRenderOptions(ObscuranceCommandLineParse& parse);
bool CheckCommandLineRenderOptions(ObscuranceCommandLineParse& parse, std::string& error);
///@}

///@{
/// Output: the files written, the modes rendered, the image size, progress and quiet.
void AddCommandLineOutputOptions(ObscuranceCommandLineParse& parse);
bool CheckCommandLineOutputOptions(ObscuranceCommandLineParse& parse, std::string& error);
///@}

/// The mode of a command-line name ("obscurance-only"); false for an unknown name.
bool RenderModeFromName(const std::string& name, RenderMode& mode);

#endif
