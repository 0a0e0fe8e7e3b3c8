// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The `obscurance` program's options: one struct, filled by ParseObscuranceCommandLine(),
// which never exits, never prints and never throws, so that tests (and the fuzzer) can call
// it on any argument list.
#ifndef ObscuranceCommandLineOptions_h
#define ObscuranceCommandLineOptions_h

#include "ObscuranceInputOptions.h"

#include "obscurance/Settings.h"          // the defaults
#include "obscurance/ViewpointSaliency.h" // DefaultNumberOfViewpoints

#include <string>
#include <vector>

/// How a volume is rendered to a PNG (vtkGPUVolumeRayCastMapper).
enum class RenderMode
{
  Plain,          ///< VTK's own shading, no obscurance
  Obscurance,     ///< shaded colour x obscurance (eq. 5)
  ObscuranceOnly, ///< the grey obscurance itself (Fig. 5)
  LowHigh,        ///< obscurance with the Low/High mapping (Fig. 1)
  Spectral,       ///< colour bleeding with the spectral obscurance
  Saliency,       ///< opacity modulated by the saliency (Fig. 7)
  SaliencyMap     ///< the volume coloured by saliency, blue 0 to red 1 (Fig. 6)
};

/// Which camera: the given angles, or the most or least salient viewpoint.
enum class ViewChoice
{
  Angles,
  Best,
  Worst
};

/// The input flags (--input, DICOM, raw) are those of every program: ObscuranceInputOptions.
struct ObscuranceCommandLineOptions : public ObscuranceInputOptions
{
  // Input: a file or DICOM folder (ObscuranceInputOptions), or a built-in phantom.
  std::string Phantom; ///< "cube", "vessels" or "spheres"; empty: Input
  int PhantomSize = 96;
  std::string ArrayName; ///< point array to use; empty: the active scalars
  int Component = 0;
  bool UseInputObscurance = false; ///< take Obscurance/Saliency arrays from the input

  // Transfer function.
  std::string Preset; ///< empty: the phantom's own look, else ct-bone
  std::string TransferFunctionFile;
  std::string TransferFunctionUnits = "auto"; ///< auto, data or relative (presets)

  // Obscurance (vtkImageObscurance).
  int Directions = obscurance::DefaultNumberOfDirections;
  double MaxDistance = 0.0; ///< world units; 0: automatic (64 x the smallest spacing)
  int DistanceFunction = obscurance::DefaultDistanceFunction; ///< SquareRoot
  int DensityMode = 0; ///< vtkImageObscurance::DensityModes (Intensity)
  bool SpectralObscurance = false;
  double AmbientColor[3] = { 1.0, 1.0, 1.0 };

  // Saliency (vtkImageSaliency, vtkViewpointSaliency).
  bool ComputeSaliency = false;
  int SaliencyRadius = 2;
  int SaliencyWeight = 0; ///< vtkImageSaliency::WeightFunctions (Distance)
  int Viewpoints = obscurance::DefaultNumberOfViewpoints;

  // Outputs.
  std::string Output; ///< .vti or .vdb: the input with the computed arrays
  std::string Png;    ///< the rendering; several modes give PNG-stem-MODE.png
  std::vector<RenderMode> Modes;
  int Width = 512;
  int Height = 512;
  ViewChoice View = ViewChoice::Angles;
  double Azimuth = 30.0;
  double Elevation = 20.0;
  double Roll = 0.0;                    ///< degrees about the view direction (180: upside down)
  double ViewUp[3] = { 0.0, 0.0, 1.0 }; ///< the world axis shown upwards (not normalised)
  bool ViewUpGiven = false; ///< --view-up given: it also orients the --best/--worst-view camera
  double Zoom = 1.0;
  double Background[3] = { 0.1, 0.1, 0.12 };
  double Low = 0.0;
  double High = 1.0;
  bool LowHighGiven = false; ///< --low or --high given (low-high mode defaults to 0.3, 0.7)
  bool AmbientOnly = false;
  int SaliencyOpacityMode = 2; ///< vtkObscuranceVolumeShading: 1 Multiply, 2 ThresholdGain
  double SaliencyThreshold = 0.2;
  double SaliencyGain = 1.0;
  double SampleDistance = 0.0; ///< world units; 0: half the smallest spacing
  bool Jittering = true;       ///< random ray starts: fine noise instead of wood-grain bands
  bool Shading = true;         ///< Blinn-Phong shading (off: VTK's unlit default)
  std::string ReportJson;      ///< parameters and timings as JSON

  bool Quiet = false;
  int Progress = -1; ///< -1: when stderr is a terminal; 0 never; 1 always
};

/// What the program should do after parsing.
enum class ParseOutcome
{
  Run,
  Help,
  Version,
  Error
};

/**
 * Parses the arguments (without the program name).  On Error, `error` names the flag or
 * value and what is wrong; `options` is then unspecified.  Checks ranges and combinations
 * (e.g. an input is required, --best-view needs no angles) but not files.
 */
ParseOutcome ParseObscuranceCommandLine(const std::vector<std::string>& arguments,
  ObscuranceCommandLineOptions& options, std::string& error);

/// The --help text.
std::string ObscuranceCommandLineHelp(const std::string& program);

/// The command-line name of a mode ("plain", "obscurance-only", ...).
const char* RenderModeName(RenderMode mode);

/// True when a mode needs the obscurance, the spectral obscurance or the saliency.
bool RenderModeNeedsObscurance(RenderMode mode);
bool RenderModeNeedsSaliency(RenderMode mode);

#endif
