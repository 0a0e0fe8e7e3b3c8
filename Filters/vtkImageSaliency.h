// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageSaliency
 * @brief   Voxel saliency: the magnitude of the obscurance gradient (Ruiz et al. 2008, sec. 4).
 *
 * For every voxel p, S(p) = 2 |g|, g being the obscurance gradient estimated by the linear
 * regression of Neumann et al. (2000) over the (2R + 1)^3 voxels centred on p
 * (R = NeighborhoodRadius, 1 or 2).  By default (ScaleToUnitRange) S is divided by its
 * maximum over the whole volume, so that it ranges over [0, 1].
 *
 * Input: the point array "Obscurance" by default (SetInputArrayToProcess chooses another),
 * one component, or three (SpectralObscurance, reduced to its luminance).  Output: the
 * input's geometry with the point array "Saliency" (float, active scalars), with
 * OutputGradient on also "ObscuranceGradient", and, when scaled, the field array
 * "SaliencyMaximum" (the scale factor).  Another number of components, a missing array or
 * another radius make RequestData fail with an error.  Streaming: the default scale needs
 * the whole volume, so every piece costs the whole computation; with ScaleToUnitRange off,
 * or a fixed ScaleMaximum, a piece needs only its extent grown by R (docs/large-volumes.md).
 *
 * Details (definition, weights, borders, memory): docs/user-guide.md, "vtkImageSaliency"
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

  /// The output array's name, "Saliency" (the core's, as the shading and programs read it).
  static const char* GetSaliencyArrayName();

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
