// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageSaliencyOpacity
 * @brief   Saliency-driven opacity (Ruiz et al. 2008, sec. 5.2, Figs. 6 and 7), on the CPU.
 *
 * For every voxel, alpha = OpacityTransferFunction(scalar) and S is its saliency in [0, 1]
 * (vtkImageSaliency with ScaleToUnitRange on).  The modulated opacity is
 * - Multiply: alpha S (Fig. 6 c, e, g: "multiplying the opacity by the saliency");
 * - ThresholdGain: 0 where S < Threshold, min(1, alpha Gain) elsewhere (Fig. 7).
 *
 * Inputs: port 0 is the volume (array 0, default: the active point scalars); port 1
 * (optional, SetSaliencyInputConnection) is the saliency image ("Saliency" by default),
 * else the saliency array is looked up on the volume.  Both must cover the output extent
 * (the filter streams).  Output: the volume plus "ModulatedOpacity" (float, the active
 * scalars).  Errors make RequestData fail with a message.
 *
 * Details (clamping, NaN, inputs, errors): docs/user-guide.md, "vtkImageSaliencyOpacity"
 *
 * @sa vtkImageSaliency vtkViewpointSaliency
 */
#ifndef vtkImageSaliencyOpacity_h
#define vtkImageSaliencyOpacity_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceFiltersModule.h" // for export macro
#include "vtkSaliencyInputMacros.h"     // for the shared inputs

class VTKOBSCURANCEFILTERS_EXPORT vtkImageSaliencyOpacity : public vtkImageAlgorithm
{
public:
  static vtkImageSaliencyOpacity* New();
  vtkTypeMacro(vtkImageSaliencyOpacity, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How saliency changes the opacity.
  enum Modes
  {
    Multiply = 0,     ///< alpha S
    ThresholdGain = 1 ///< S < Threshold: 0; otherwise min(1, alpha Gain)
  };

  ///@{
  /// The modulation.  Default Multiply; values are clamped to the enum's range.
  vtkSetClampMacro(Mode, int, Multiply, ThresholdGain);
  vtkGetMacro(Mode, int);
  void SetModeToMultiply() { this->SetMode(Multiply); }
  void SetModeToThresholdGain() { this->SetMode(ThresholdGain); }
  const char* GetModeAsString();
  ///@}

  ///@{
  /// ThresholdGain: voxels of saliency below this become transparent.  Default 0.2 (the
  /// paper's); clamped to [0, 1].
  vtkSetClampMacro(Threshold, double, 0.0, 1.0);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// ThresholdGain: opacity factor of the voxels at or above the threshold.  Default 1
  /// (keep); 2 doubles (the paper's Fig. 7 c).  Clamped to [0, 1e6].
  vtkSetClampMacro(Gain, double, 0.0, 1.0e6);
  vtkGetMacro(Gain, double);
  ///@}

  /**
   * Shared with vtkViewpointSaliency (vtkSaliencyInputMacros.h describes each):
   * OpacityTransferFunction (required; editing it re-executes the filter), InputComponent
   * (default 0, must exist), SetSaliencyInputConnection and SetSaliencyInputData (the
   * saliency image of port 1).
   */
  vtkSaliencyInputsMacro();

  /**
   * The modulated opacity of one sample: `opacity` (clamped to [0, 1]) and `saliency`
   * under `mode`, `threshold` and `gain` as described above; 0 for NaN inputs.
   */
  static double ModulateOpacity(
    double opacity, double saliency, int mode, double threshold, double gain);

protected:
  vtkImageSaliencyOpacity();
  ~vtkImageSaliencyOpacity() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = Multiply;
  double Threshold = 0.2;
  double Gain = 1.0;
  vtkSaliencyInputMembersMacro();

private:
  vtkImageSaliencyOpacity(const vtkImageSaliencyOpacity&) = delete;
  void operator=(const vtkImageSaliencyOpacity&) = delete;
};

#endif
