// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageObscurancePreview
 * @brief   APPROXIMATE obscurance for interaction: the exact obscurance of a coarser density.
 *
 * A preview of vtkImageObscurance's result while a transfer-function slider moves, in a
 * fraction of its time.  It is an approximation, labelled as one: the input's voxel
 * densities (scalars, or opacities applied per voxel) are averaged over blocks of
 * ShrinkFactor^3, and the output is vtkImageObscurance's obscurance of that coarse density,
 * with the same directions, rho and MaxDistance in world units: exact for the coarse
 * volume, bit for bit.  Its error against the exact obscurance is measured in
 * docs/benchmarks/clinical.md.
 *
 * Output: on the coarse grid (one point per block, spacing ShrinkFactor times the input's);
 * upsample it, or give it to vtkObscuranceVolumeShading, which samples it through its
 * texture coordinates.  The input array is chosen as in vtkImageObscurance.
 * SetAbortExecute(1) from a progress observer leaves an empty output and no error.
 *
 * Details (the exact definition of the coarse density and grid): docs/obscurance.md
 *
 * @sa vtkImageObscurance vtkObscuranceVolumeShading
 */
#ifndef vtkImageObscurancePreview_h
#define vtkImageObscurancePreview_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"            // for the coarse density

class vtkImageData;
class vtkPiecewiseFunction;

class VTKOBSCURANCEFILTERS_EXPORT vtkImageObscurancePreview : public vtkImageAlgorithm
{
public:
  static vtkImageObscurancePreview* New();
  vtkTypeMacro(vtkImageObscurancePreview, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Block size f of the coarse density, 2 to 8.  Default 2 (8 times fewer voxels).
  vtkSetClampMacro(ShrinkFactor, int, 2, 8);
  vtkGetMacro(ShrinkFactor, int);
  ///@}

  ///@{
  /// Directions of the coarse obscurance (12, 42, 162, 642, 2562).  Default 12.
  vtkSetMacro(NumberOfDirections, int);
  vtkGetMacro(NumberOfDirections, int);
  ///@}

  ///@{
  /**
   * dmax in world units, the same as the exact filter's so that the preview shows the same
   * scale of shading.  Setting it turns AutomaticMaxDistance off.  Must be positive and finite.
   */
  virtual void SetMaxDistance(double dmax);
  vtkGetMacro(MaxDistance, double);
  ///@}

  ///@{
  /// On (default): 64 times the INPUT's smallest spacing, as vtkImageObscurance resolves it.
  vtkSetMacro(AutomaticMaxDistance, bool);
  vtkGetMacro(AutomaticMaxDistance, bool);
  vtkBooleanMacro(AutomaticMaxDistance, bool);
  ///@}

  ///@{
  /// vtkImageObscurance::DistanceFunctions.  Default SquareRoot.
  vtkSetClampMacro(DistanceFunction, int, 0, 3);
  vtkGetMacro(DistanceFunction, int);
  ///@}

  ///@{
  /// vtkImageObscurance::DensityModes: Intensity (default) or Opacity (needs the function).
  vtkSetClampMacro(DensityMode, int, 0, 1);
  vtkGetMacro(DensityMode, int);
  void SetDensityModeToIntensity() { this->SetDensityMode(0); }
  void SetDensityModeToOpacity() { this->SetDensityMode(1); }
  ///@}

  ///@{
  /// Scalar-to-opacity function of the Opacity density mode.  Default none.
  virtual void SetOpacityTransferFunction(vtkPiecewiseFunction*);
  vtkGetObjectMacro(OpacityTransferFunction, vtkPiecewiseFunction);
  ///@}

  ///@{
  /// Component of the input array used as the scalar.  Default 0; must exist.
  vtkSetMacro(InputComponent, int);
  vtkGetMacro(InputComponent, int);
  ///@}

  /**
   * The coarse density of the last execution (float point scalars "CoarseDensity" on the
   * output's grid): what the preview is the exact obscurance of.  Null before the first run.
   */
  vtkImageData* GetCoarseDensity();

  /// Includes the opacity function's modification time (edits in place recompute).
  vtkMTimeType GetMTime() override;

protected:
  vtkImageObscurancePreview();
  ~vtkImageObscurancePreview() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The defaults are the core's (obscurance/Preview.h, Settings.h), set by the constructor.
  int ShrinkFactor;
  int NumberOfDirections;
  double MaxDistance;
  bool AutomaticMaxDistance = true;
  int DistanceFunction;
  int DensityMode = 0;
  vtkPiecewiseFunction* OpacityTransferFunction = nullptr;
  int InputComponent = 0;

private:
  vtkImageObscurancePreview(const vtkImageObscurancePreview&) = delete;
  void operator=(const vtkImageObscurancePreview&) = delete;

  vtkSmartPointer<vtkImageData> CoarseDensity;
};

#endif
