// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The `obscurance` program's --help text; its options are parsed by group in
// ObscuranceCommandLine{Input,Compute,Render,Output}Options.cxx.
#include "ObscuranceCommandLineOptions.h"

#include "obscurance/Directions.h"
#include "obscurance/Settings.h"
#include "obscurance/ViewpointSaliency.h"

namespace
{
/// The valid direction counts with the default marked: "12, 42 (default), 162, 642, 2562".
std::string DirectionCounts(int defaultCount)
{
  std::string text;
  for (int count : obscurance::DirectionCounts)
  {
    text += (text.empty() ? "" : ", ") + std::to_string(count) +
      (count == defaultCount ? " (default)" : "");
  }
  return text;
}

/// The --rho names with the default marked: "all-or-nothing, ..., sqrt (default)".
std::string DistanceFunctionNames()
{
  std::string text;
  for (int function = 0; function < obscurance::NumberOfDistanceFunctions; ++function)
  {
    text += std::string(function ? ", " : "") + obscurance::DistanceFunctionOptionName(function) +
      (function == obscurance::DefaultDistanceFunction ? " (default)" : "");
  }
  return text;
}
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
  --directions N            )" +
    DirectionCounts(obscurance::DefaultNumberOfDirections) + R"(
  --dmax D                  maximum occluder distance in world units (default 64 x the
                            smallest spacing)
  --rho F                   )" +
    DistanceFunctionNames() + R"(
  --density D               intensity (default) or opacity (through the transfer function)
  --spectral                also compute the spectral obscurance (colour bleeding) with the
                            transfer function's colours
  --ambient R,G,B           colour of unoccluded directions, in [0, 1] (default 1,1,1)
Saliency (vtkImageSaliency, vtkViewpointSaliency):
  --saliency                compute the saliency (also implied by the saliency modes and
                            the view choices); --output then writes it
  --saliency-radius R       1 or 2 (default)
  --saliency-weight W       distance (default), inverse-distance, uniform
  --viewpoints K            viewpoints ranked by --best-view/--worst-view:
                            )" +
    DirectionCounts(obscurance::DefaultNumberOfViewpoints) + R"(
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
