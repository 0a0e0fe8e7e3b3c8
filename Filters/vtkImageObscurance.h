// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageObscurance
 * @brief   Per-voxel obscurance (and spectral obscurance) of a volume.
 *
 * Computes the obscurance volume of Ruiz et al., "Obscurance-based Volume Rendering
 * Framework" (2008), section 3: for every voxel, the mean over a set of world-space
 * directions of rho(d), d being the distance to the nearest occluder along the direction
 * (the first voxel of strictly higher density on the voxel's Bresenham line), or 1 when
 * there is no occluder within MaxDistance.  The cost is proportional to voxels x directions.
 *
 * Input: the first component of the point scalars by default (choose another array with
 * SetInputArrayToProcess and SetInputComponent), any VTK scalar type.  Output: the input's
 * geometry with the point arrays "Obscurance" (float, active scalars) and, only when a
 * ColorTransferFunction is set, "SpectralObscurance" (float, 3 components).  The parameters
 * shared with vtkSparseImageObscurance are declared once, in vtkObscuranceParameterMacros.h;
 * bad values make RequestData fail with an error.  The filter streams: piecewise results
 * equal the whole-volume result.
 *
 * Details (the exact definition, algorithm, memory, streaming): docs/obscurance.md
 *
 * @sa vtkSparseImageObscurance vtkPiecewiseFunction vtkColorTransferFunction
 */
#ifndef vtkImageObscurance_h
#define vtkImageObscurance_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceFiltersModule.h"   // for export macro
#include "vtkObscuranceParameterMacros.h" // for the shared parameters

class vtkColorTransferFunction;
class vtkDoubleArray;
class vtkPiecewiseFunction;

class VTKOBSCURANCEFILTERS_EXPORT vtkImageObscurance : public vtkImageAlgorithm
{
public:
  static vtkImageObscurance* New();
  vtkTypeMacro(vtkImageObscurance, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The parameters shared with vtkSparseImageObscurance (see the class description).
  vtkObscuranceParametersMacro();

  ///@{
  /**
   * Scalar-to-colour function.  When set, the output also carries SpectralObscurance (colour
   * bleeding: occluders tint what they occlude).  Default none (no colour work at all).
   */
  virtual void SetColorTransferFunction(vtkColorTransferFunction*);
  vtkGetObjectMacro(ColorTransferFunction, vtkColorTransferFunction);
  ///@}

  ///@{
  /// Colour of unoccluded directions in spectral obscurance.  Default white (1, 1, 1).
  vtkSetVector3Macro(AmbientColor, double);
  vtkGetVector3Macro(AmbientColor, double);
  ///@}

  /**
   * The unit directions used for a given count (12, 42, 162, 642, 2562), as a 3-component
   * array in antipodal pairs (tuple 2j+1 is the opposite of tuple 2j).  Returns false and
   * leaves the array empty for any other count.
   */
  static bool GetDirections(int count, vtkDoubleArray* directions);

  ///@{
  /**
   * The settings every front end shares, as the core defines them once
   * (Core/obscurance/Settings.h and Directions.h): the programs, the Python wrapping and the
   * ParaView plugin's tests read them here rather than keeping a copy.
   * - IsValidNumberOfDirections: true for 12, 42, 162, 642 and 2562;
   *   GetNumberOfValidDirectionCounts and GetValidDirectionCount(i) list them, lowest first
   *   (0 outside the range); GetValidDirectionCountsAsString: "12, 42, 162, 642 or 2562".
   * - GetDefaultNumberOfDirections: 42.
   * - GetDistanceFunctionName(f): "AllOrNothing", "Linear", "Exponential", "SquareRoot";
   *   GetDistanceFunctionOptionName(f): the command line's "all-or-nothing", "linear",
   *   "exponential", "sqrt", and GetDistanceFunctionOptionNamesAsString the list of them;
   *   GetDistanceFunctionFromName: the function of either spelling (any case, with or
   *   without spaces or hyphens), -1 for any other text.
   * - ComputeAutomaticMaxDistance(spacing): the automatic dmax, 64 times the smallest
   *   spacing's magnitude.
   * - GetObscuranceArrayName, GetSpectralObscuranceArrayName: the output arrays' names.
   */
  static bool IsValidNumberOfDirections(int count);
  static int GetNumberOfValidDirectionCounts();
  static int GetValidDirectionCount(int index);
  static const char* GetValidDirectionCountsAsString();
  static int GetDefaultNumberOfDirections();
  static const char* GetDistanceFunctionName(int function);
  static const char* GetDistanceFunctionOptionName(int function);
  static const char* GetDistanceFunctionOptionNamesAsString();
  static int GetDistanceFunctionFromName(const char* name);
  static double ComputeAutomaticMaxDistance(const double spacing[3]);
  static const char* GetObscuranceArrayName();
  static const char* GetSpectralObscuranceArrayName();
  ///@}

  ///@{
  /**
   * On: the output also carries the input's point arrays (for the output extent), so that
   * one image holds the scalars to render and their obscurance (ParaView's Obscurance filter
   * turns it on).  "Obscurance" stays the active scalars.  Default off.
   */
  vtkSetMacro(PassInputArrays, bool);
  vtkGetMacro(PassInputArrays, bool);
  vtkBooleanMacro(PassInputArrays, bool);
  ///@}

  ///@{
  /**
   * On: only the voxels that a volume rendering through OpacityTransferFunction can see are
   * computed (exactly, as with it off); every other voxel gets obscurance 1 and AmbientColor.
   * A voxel counts as seen when the scalar range of its 3 x 3 x 3 neighbourhood meets a
   * stretch of the opacity function that is not zero everywhere, widened by 1/256 of the
   * data range: the ray caster interpolates the scalars before the opacity lookup, so this
   * covers every sample it can see.  Lines without such a voxel are not swept, which saves
   * most in the Intensity density mode (invisible tissue occludes but needs no result).
   * Needs an OpacityTransferFunction (RequestData fails without one), also in the Intensity
   * mode; the result then depends on the function, and editing it recomputes.  Default off.
   */
  vtkSetMacro(VisibleVoxelsOnly, bool);
  vtkGetMacro(VisibleVoxelsOnly, bool);
  vtkBooleanMacro(VisibleVoxelsOnly, bool);
  ///@}

  /// Number of NaN voxels seen by the last execution (they never occlude, O = 1).
  vtkGetMacro(NumberOfNaNVoxels, vtkIdType);

  /**
   * Includes the transfer functions' modification times: a function edited in place
   * (AddPoint on the function set here) makes the next Update() recompute.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkImageObscurance();
  ~vtkImageObscurance() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Checks the parameters that do not need the input; reports the first problem.
  bool ValidateParameters(const double spacing[3]);

  vtkObscuranceParameterMembersMacro();
  vtkColorTransferFunction* ColorTransferFunction = nullptr;
  double AmbientColor[3] = { 1.0, 1.0, 1.0 };
  bool PassInputArrays = false;
  bool VisibleVoxelsOnly = false;
  vtkIdType NumberOfNaNVoxels = 0;

private:
  vtkImageObscurance(const vtkImageObscurance&) = delete;
  void operator=(const vtkImageObscurance&) = delete;
};

#endif
