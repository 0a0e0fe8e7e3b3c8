// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Saliency.h
 * @brief  Voxel saliency (Ruiz et al. 2008, sec. 4) and the saliency-driven opacity
 *         (sec. 5.2), on plain arrays.
 *
 * vtkImageSaliency and vtkImageSaliencyOpacity (VTK, ParaView) and the pip package's numpy
 * functions call these.  The saliency of a voxel is 2 |g|, g the obscurance gradient of a
 * weighted linear regression over the (2R + 1)^3 voxels around it, borders replicated,
 * scaled to [0, 1] on request; vtkImageSaliency.h and vtkImageSaliencyOpacity.h define each
 * option.  The results do not depend on the thread count.
 */
#ifndef obscurance_Saliency_h
#define obscurance_Saliency_h

#include "obscurance/Obscurance.h" // ImageView, FloatBuffer, Index
#include "obscurance/PiecewiseFunction.h"

#include <functional>
#include <string>

namespace obscurance
{
/// The regression weight w of a neighbour at world distance d.
enum SaliencyWeightFunction
{
  DistanceWeight = 0,        ///< w = d: the paper's choice
  InverseDistanceWeight = 1, ///< w = 1 / d: Neumann et al.'s choice
  UniformWeight = 2          ///< w = 1: ordinary least squares
};

/// The neighbourhood radii R the kernel has: 1 (3^3 voxels) and 2 (5^3, the default).
constexpr int MaxSaliencyRadius = 2;
constexpr int DefaultSaliencyRadius = 2;

/// The output arrays' names.
constexpr const char* SaliencyArrayName = "Saliency";
constexpr const char* ObscuranceGradientArrayName = "ObscuranceGradient";
constexpr const char* SaliencyMaximumArrayName = "SaliencyMaximum";
constexpr const char* ModulatedOpacityArrayName = "ModulatedOpacity";

/// "Distance", "InverseDistance" or "Uniform".
const char* SaliencyWeightFunctionName(int function);

/// What to compute (vtkImageSaliency's parameters, with the same defaults).
struct SaliencyOptions
{
  /// R: 1 or 2.
  int NeighborhoodRadius = DefaultSaliencyRadius;
  int WeightFunction = DistanceWeight;
  /// Divide the gradient by the regression's M_jj (exact for linear fields); off: the
  /// paper's literal sums.
  bool NormalizeGradient = true;
  /// Divide by ScaleMaximum, or by the maximum over the whole extent when ScaleMaximum is 0
  /// (then the whole extent is computed, whatever the output extent).
  bool ScaleToUnitRange = true;
  /// 0 or positive (finite or not); values above it are clamped to 1.
  double ScaleMaximum = 0.0;
  /// Also output the gradient (never scaled).
  bool OutputGradient = false;
  /// The view's component and the next two are RGB (SpectralObscurance): their Rec. 709
  /// luminance is used.  Needs a stride of at least 3.
  bool Luminance = false;
  /// The volume's whole extent, where the neighbourhoods are clamped; null: the view's.
  const int* WholeExtent = nullptr;
  /// Told the fraction done after each input slice, from the calling thread; returning
  /// false stops the computation (SaliencyResult::Aborted).
  std::function<bool(double)> Progress;
};

struct SaliencyResult
{
  /// Saliency per output voxel, x fastest: in [0, 1] with ScaleToUnitRange, else 2 |g|.
  FloatBuffer Saliency;
  /// The gradient g, 3 per output voxel; null unless OutputGradient.
  FloatBuffer Gradient;
  /// The largest unscaled saliency computed (over the whole extent when it was computed).
  double SaliencyMaximum = 0.0;
  /// The divisor used with ScaleToUnitRange (SaliencyMaximum, or the fixed ScaleMaximum);
  /// 0 without it.
  double ScaleMaximum = 0.0;
  /// Voxels whose gradient was not finite (non-finite neighbours): saliency and gradient 0.
  Index NumberOfNonFiniteVoxels = 0;
  /// Progress returned false: no result, no error.
  bool Aborted = false;
  /// Why nothing was computed; empty otherwise.
  std::string Error;
};

/**
 * M_jj = sum_k w_k r_kj^2 over the cube of radius `radius` (the gradient's normalisation).
 * False for a radius other than 1 or 2 or a spacing that is not positive and finite.
 */
bool ComputeSaliencyNormalization(
  int radius, int weightFunction, const double spacing[3], double normalization[3]);

/**
 * Why the request cannot be computed (radius, empty axes, an input extent that misses the
 * output extent or its halo, the spacing, the options), in vtkImageSaliency's words; empty
 * when it can.  ComputeSaliency makes the same checks; this one needs no scalars.
 */
std::string CheckSaliencyRequest(const int inExtent[6], const double spacing[3],
  const int outExtent[6], const SaliencyOptions& options);

/**
 * The saliency of the voxels of `outExtent` from the obscurance `input`, whose extent must
 * hold `outExtent` grown by R (clamped to the whole extent), or the whole extent when the
 * scale is its maximum (ScaleToUnitRange with ScaleMaximum 0).
 */
SaliencyResult ComputeSaliency(
  const ImageView& input, const int outExtent[6], const SaliencyOptions& options);

/// How the saliency changes the opacity.
enum SaliencyOpacityMode
{
  MultiplyOpacity = 0,     ///< alpha S
  ThresholdGainOpacity = 1 ///< S < Threshold: 0; otherwise min(1, alpha Gain)
};

/// vtkImageSaliencyOpacity's parameters, with its defaults.
struct SaliencyOpacityOptions
{
  int Mode = MultiplyOpacity;
  /// ThresholdGain: saliencies below it become transparent (the paper's 0.2).
  double Threshold = 0.2;
  /// ThresholdGain: the opacity factor of the salient voxels.
  double Gain = 1.0;
  /// alpha of a scalar (required).  Not owned; must outlive the call.
  const PiecewiseFunction* Opacity = nullptr;
  /// Told 0.5 once the opacities are evaluated; returning false stops the computation.
  std::function<bool(double)> Progress;
};

struct SaliencyOpacityResult
{
  /// The modulated opacity in [0, 1] per output voxel, x fastest.
  FloatBuffer ModulatedOpacity;
  bool Aborted = false;
  std::string Error;
};

/**
 * The modulated opacity of one sample: alpha = `opacity` clamped to [0, 1], then alpha S
 * (Multiply) or 0 below `threshold` and alpha `gain` above (ThresholdGain), clamped to
 * [0, 1]; 0 for a NaN opacity or saliency.
 */
double ModulateOpacity(double opacity, double saliency, int mode, double threshold, double gain);

/// Why the request cannot be computed (vtkImageSaliencyOpacity's words), or empty.
std::string CheckSaliencyOpacityRequest(const int volumeExtent[6], const int saliencyExtent[6],
  const int outExtent[6], const SaliencyOpacityOptions& options);

/**
 * ModulateOpacity(Opacity(scalar), saliency) for the voxels of `outExtent`, both views
 * covering it: Opacity is evaluated in double as vtkPiecewiseFunction::GetValue (through a
 * table of every value for 8 and 16-bit scalars), rounded to float, and modulated.
 */
SaliencyOpacityResult ComputeSaliencyOpacity(const ImageView& volume, const ImageView& saliency,
  const int outExtent[6], const SaliencyOpacityOptions& options);
} // namespace obscurance

#endif
