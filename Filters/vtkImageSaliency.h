// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageSaliency
 * @brief   Voxel saliency: the magnitude of the obscurance gradient (Ruiz et al. 2008, sec. 4).
 *
 * For every voxel p, S(p) = 2 sqrt(A^2 + B^2 + C^2), where [A, B, C] is the obscurance
 * gradient estimated by the 4D linear regression of Neumann et al. (2000) over the cube of
 * (2R + 1)^3 voxels centred on p (R = NeighborhoodRadius):
 *
 *   A = sum_k w_k O(k) x_k,  B = sum_k w_k O(k) y_k,  C = sum_k w_k O(k) z_k,
 *
 * r_k = (x_k, y_k, z_k) being the world-space vector from p to neighbour k (index offsets
 * times the spacing) and w_k = w(|r_k|) a weight that depends on the distance only.
 *
 * Normalisation (NormalizeGradient, on by default).  Because the cube is symmetric, the
 * regression's normal equations are diagonal and its solution is A / M_xx, B / M_yy,
 * C / M_zz with M_jj = sum_k w_k r_kj^2.  For a linear field O = g . r + c the normalised
 * gradient is exactly g, for any weights and any (anisotropic) spacing.  The paper writes
 * the unnormalised sums; switching NormalizeGradient off reproduces them literally (then a
 * linear field gives [M_xx g_x, M_yy g_y, M_zz g_z]).  With isotropic spacing M is a
 * multiple of the identity, so after the [0, 1] scaling both forms give the same saliency;
 * with anisotropic spacing only the normalised form is a gradient (the unnormalised one
 * over-weights the axes with the larger spacing).
 *
 * Weights (WeightFunction): the paper says w(k) is the distance between p and k, the
 * default here (Distance); Neumann et al. use inverse distances (InverseDistance); Uniform
 * is ordinary least squares.  The centre voxel has r = 0 and contributes nothing in every
 * case.  Distances are world distances, so the weights follow the spacing.
 *
 * Borders: a neighbour outside the whole extent is replaced by the nearest voxel of the
 * volume (indices are clamped per axis, i.e. the border voxel is replicated).  The cube
 * stays symmetric, so a constant field still gives 0, but the gradient is no longer exact
 * within R voxels of the border: the component normal to the border is underestimated
 * (for a linear field, never overestimated); the tangential components stay exact.
 *
 * Scaling (ScaleToUnitRange, on by default): as in the paper, the saliency is divided by
 * its maximum over the whole volume, so that it ranges over [0, 1].  That maximum needs the
 * whole volume, so in this mode the filter asks its input for the whole extent, computes
 * the saliency of every voxel, and outputs the requested piece: streamed pieces equal the
 * whole-volume result, at the price of the whole computation per piece.  With
 * ScaleToUnitRange off the output is the unscaled 2 |gradient| (obscurance per world unit,
 * or the literal paper sums) and the filter asks only for the output extent grown by R
 * (clamped to the whole extent): pieces stream at their own cost and equal the whole, and
 * whoever needs [0, 1] divides by the global maximum.  A volume of zero saliency (a constant
 * field) gives 0 everywhere, never NaN.
 *
 * Streaming with the [0, 1] scale (ScaleMaximum): when ScaleMaximum > 0 the saliency is
 * divided by that fixed value instead of the whole volume's maximum and clamped to 1, so the
 * filter needs only the output extent grown by R, as with ScaleToUnitRange off, and every
 * piece equals the same voxels of the whole-volume result.  With ScaleMaximum set to the
 * whole volume's unscaled maximum the result is the default [0, 1] scaling; that maximum
 * comes from a first streamed pass with ScaleToUnitRange off (the largest
 * GetSaliencyMaximum() over the pieces), from an earlier run on the same kind of data, or
 * from a lower-resolution preview.  See docs/large-volumes.md.
 *
 * Pieces by number (UpdatePiece(p, n, ghosts), as MPI ranks and pvbatch ask): the output is
 * the block VTK's executive would give a source, grown by the ghost levels, and the input is
 * asked for it (plus R, or the whole extent) as a plain extent.
 *
 * Input: the point array "Obscurance" by default; choose another one with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name).  One
 * component is used as is; three components (SpectralObscurance) are reduced to their
 * luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec. 709).  Any other number of components,
 * a missing array or a radius other than 1 or 2 make RequestData fail with an error.  Any
 * VTK scalar type; values are converted to float.
 *
 * Output: the input's geometry with the point array "Saliency" (float, active scalars) and,
 * when OutputGradient is on, "ObscuranceGradient" (float, 3 components, never scaled).  With
 * ScaleToUnitRange on, the field array "SaliencyMaximum" holds the scale factor (the unscaled
 * maximum, or ScaleMaximum when set), so that the unscaled value is Saliency x SaliencyMaximum
 * (except where a fixed ScaleMaximum clamped it to 1).
 *
 * Non-finite inputs: a voxel whose gradient is not finite (a NaN or infinite obscurance
 * among the neighbours it uses; the centre voxel itself never enters the sums) gets
 * saliency 0 and gradient 0, is left out of the maximum, and is counted in one warning.
 *
 * The gradient is computed slice by slice: for every input slice, 2D sums along x and y
 * (exploiting the kernel's symmetries) are kept in a ring of 2R + 1 slices, and each output
 * slice combines them along z.  The cost is about 150 floating-point operations per voxel
 * for R = 2; rows run in parallel (the core's loop, on vtkSMPTools' thread count).
 *
 * @warning Memory: besides input and output, (2R + 1) (3R + 2) + 1 float slices and, when
 * ScaleToUnitRange is on with ScaleMaximum 0 and only a piece is requested, one float per
 * voxel of the volume.
 *
 * @sa vtkImageObscurance vtkViewpointSaliency vtkImageSaliencyOpacity
 */
#ifndef vtkImageSaliency_h
#define vtkImageSaliency_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceFiltersModule.h" // for export macro

class VTKOBSCURANCEFILTERS_EXPORT vtkImageSaliency : public vtkImageAlgorithm
{
public:
  static vtkImageSaliency* New();
  vtkTypeMacro(vtkImageSaliency, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Regression weight w as a function of the world distance d between p and k.
  enum WeightFunctions
  {
    Distance = 0,        ///< w = d: the paper's choice
    InverseDistance = 1, ///< w = 1 / d: Neumann et al.'s choice
    Uniform = 2          ///< w = 1: ordinary least squares
  };

  ///@{
  /**
   * Neighbourhood radius R: 2 (a 5^3 cube, the paper's choice and the default) or 1 (3^3,
   * as in Neumann et al.).  Not clamped: any other value makes RequestData fail with an
   * error, because silently changing the kernel would change every value.
   */
  vtkSetMacro(NeighborhoodRadius, int);
  vtkGetMacro(NeighborhoodRadius, int);
  ///@}

  ///@{
  /// Regression weights.  Default Distance; values are clamped to the enum's range.
  vtkSetClampMacro(WeightFunction, int, Distance, Uniform);
  vtkGetMacro(WeightFunction, int);
  void SetWeightFunctionToDistance() { this->SetWeightFunction(Distance); }
  void SetWeightFunctionToInverseDistance() { this->SetWeightFunction(InverseDistance); }
  void SetWeightFunctionToUniform() { this->SetWeightFunction(Uniform); }
  const char* GetWeightFunctionAsString();
  ///@}

  ///@{
  /**
   * Divide each gradient component by M_jj = sum_k w_k r_kj^2 (the regression's solution,
   * exact for linear fields).  Default on; off gives the paper's literal sums.
   */
  vtkSetMacro(NormalizeGradient, bool);
  vtkGetMacro(NormalizeGradient, bool);
  vtkBooleanMacro(NormalizeGradient, bool);
  ///@}

  ///@{
  /**
   * Scale the saliency to [0, 1] by its maximum over the whole volume (requests the whole
   * input extent).  Default on; off outputs the unscaled value and streams with a halo of R.
   */
  vtkSetMacro(ScaleToUnitRange, bool);
  vtkGetMacro(ScaleToUnitRange, bool);
  vtkBooleanMacro(ScaleToUnitRange, bool);
  ///@}

  ///@{
  /**
   * The unscaled saliency that maps to 1 when ScaleToUnitRange is on; larger values are
   * clamped to 1.  Default 0: the maximum over the whole volume, which makes every piece ask
   * for the whole input.  Any value > 0 makes the filter stream with a halo of R (see the
   * class description).  Clamped to [0, VTK_DOUBLE_MAX]; ignored when ScaleToUnitRange is off.
   */
  vtkSetClampMacro(ScaleMaximum, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ScaleMaximum, double);
  ///@}

  ///@{
  /// Also output the gradient as "ObscuranceGradient".  Default off.
  vtkSetMacro(OutputGradient, bool);
  vtkGetMacro(OutputGradient, bool);
  vtkBooleanMacro(OutputGradient, bool);
  ///@}

  ///@{
  /**
   * On: the output also carries the input's point arrays (for the output extent), e.g. the
   * scalars and the obscurance, so that the obscurance representation finds its saliency
   * beside them.  "Saliency" stays the active scalars.  Default off.
   */
  vtkSetMacro(PassInputArrays, bool);
  vtkGetMacro(PassInputArrays, bool);
  vtkBooleanMacro(PassInputArrays, bool);
  ///@}

  /**
   * The largest unscaled saliency seen by the last execution: over the whole volume when
   * ScaleToUnitRange is on and ScaleMaximum is 0, over the output extent otherwise.  0 before
   * any execution.
   */
  vtkGetMacro(SaliencyMaximum, double);

  /// Number of voxels of the last execution whose neighbourhood held a non-finite value.
  vtkGetMacro(NumberOfNonFiniteVoxels, vtkIdType);

  /**
   * M_jj = sum_k w_k r_kj^2 for the given radius, weight function and spacing (the
   * normalisation of the gradient, see the class description).  Returns false for a radius
   * other than 1 or 2 or a non-positive spacing.
   */
  static bool ComputeNormalization(
    int radius, int weightFunction, const double spacing[3], double normalization[3]);

protected:
  vtkImageSaliency();
  ~vtkImageSaliency() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NeighborhoodRadius = 2;
  int WeightFunction = Distance;
  bool NormalizeGradient = true;
  bool ScaleToUnitRange = true;
  double ScaleMaximum = 0.0;
  bool OutputGradient = false;
  bool PassInputArrays = false;
  double SaliencyMaximum = 0.0;
  vtkIdType NumberOfNonFiniteVoxels = 0;

private:
  /// True when the scale is the whole volume's maximum (every piece needs the whole input).
  bool NeedsWholeVolume() const { return this->ScaleToUnitRange && !(this->ScaleMaximum > 0.0); }

  vtkImageSaliency(const vtkImageSaliency&) = delete;
  void operator=(const vtkImageSaliency&) = delete;
};

#endif
