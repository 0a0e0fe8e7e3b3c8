// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkObscuranceTransferFunctionPresets
 * @brief   Ready-made transfer functions: CT bone, CT soft tissue, angiography, MRI.
 *
 * Fills a vtkPiecewiseFunction (scalar opacity) and a vtkColorTransferFunction with one of
 * four presets, or applies them (with shading coefficients suited to the preset) to a
 * vtkVolumeProperty:
 * @code
 * vtkNew<vtkObscuranceTransferFunctionPresets> presets;
 * presets->SetPreset(vtkObscuranceTransferFunctionPresets::CTBone);
 * presets->SetScalarRange(image->GetScalarRange());
 * presets->Apply(volume->GetProperty());
 * @endcode
 *
 * Each preset is written in data units over a nominal range (HU for the CT presets, [0, 255]
 * for angiography and MRI); RangeMode places the points as written (DataUnits), maps the
 * nominal range onto ScalarRange (Relative), or chooses between the two (Automatic).
 *
 * Details (the presets, the units, Automatic's rule): docs/transfer-function-format.md
 *
 * @sa vtkObscuranceTransferFunctionReader vtkVolumeProperty vtkImageObscurance
 */

#ifndef vtkObscuranceTransferFunctionPresets_h
#define vtkObscuranceTransferFunctionPresets_h

#include "vtkObject.h"
#include "vtkObscuranceRenderingModule.h" // for export macro

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class VTKOBSCURANCERENDERING_EXPORT vtkObscuranceTransferFunctionPresets : public vtkObject
{
public:
  static vtkObscuranceTransferFunctionPresets* New();
  vtkTypeMacro(vtkObscuranceTransferFunctionPresets, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The presets; GetPresetName gives their command-line names.
  enum Presets
  {
    CTBone = 0,       ///< "ct-bone": bone opaque and ivory, soft tissue transparent
    CTSoftTissue = 1, ///< "ct-soft-tissue": skin and muscle translucent, bone opaque
    Angiography = 2,  ///< "angiography": contrast-filled vessels red to white
    MRI = 3           ///< "mri": a T1 brain/head look, low intensities transparent
  };

  /// How the preset's points are placed on the volume's scalars (see the description).
  enum RangeModes
  {
    Automatic = 0,
    DataUnits = 1,
    Relative = 2 ///< the nominal range mapped onto ScalarRange
  };

  ///@{
  /// The preset.  Default CTBone; clamped to the enum's range.
  vtkSetClampMacro(Preset, int, CTBone, MRI);
  vtkGetMacro(Preset, int);
  const char* GetPresetAsString() { return GetPresetName(this->Preset); }
  /// Sets the preset by its name ("ct-bone", ...); false (preset unchanged) when unknown.
  bool SetPresetFromName(const char* name);
  ///@}

  ///@{
  /// How points are placed.  Default Automatic; clamped to the enum's range.
  vtkSetClampMacro(RangeMode, int, Automatic, Relative);
  vtkGetMacro(RangeMode, int);
  void SetRangeModeToAutomatic() { this->SetRangeMode(Automatic); }
  void SetRangeModeToDataUnits() { this->SetRangeMode(DataUnits); }
  void SetRangeModeToRelative() { this->SetRangeMode(Relative); }
  const char* GetRangeModeAsString();
  ///@}

  ///@{
  /**
   * The volume's scalar range, used by the Relative and Automatic modes.  Default (0, 0):
   * unset.  The Relative mode fails (Build returns false) without a finite range of
   * positive width.
   */
  vtkSetVector2Macro(ScalarRange, double);
  vtkGetVector2Macro(ScalarRange, double);
  ///@}

  /// Number of presets (4).
  static int GetNumberOfPresets() { return MRI + 1; }
  /// Command-line name of a preset ("ct-bone", "ct-soft-tissue", "angiography", "mri"), or
  /// nullptr out of range.
  static const char* GetPresetName(int preset);
  /// The preset of a name, or -1 when the name is unknown.
  static int GetPresetFromName(const char* name);
  /// The nominal range a preset is written over (see the description); false out of range.
  static bool GetNominalRange(int preset, double range[2]);

  /// True when Build places the points in data units (RangeMode resolved).
  bool UsesDataUnits();

  /**
   * Replaces the points of `opacity` and `color` with the preset's.  Either may be null (it
   * is then skipped).  Returns false, with an error, when ScalarRange is needed but invalid.
   */
  bool Build(vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color);

  /**
   * Builds new functions into `property` (component 0) and sets its shading: Shade on,
   * linear interpolation, ambient/diffuse/specular suited to the preset.  Returns false on
   * a null property or when Build fails.
   */
  bool Apply(vtkVolumeProperty* property);

protected:
  vtkObscuranceTransferFunctionPresets() = default;
  ~vtkObscuranceTransferFunctionPresets() override = default;

  int Preset = CTBone;
  int RangeMode = Automatic;
  double ScalarRange[2] = { 0.0, 0.0 };

private:
  vtkObscuranceTransferFunctionPresets(const vtkObscuranceTransferFunctionPresets&) = delete;
  void operator=(const vtkObscuranceTransferFunctionPresets&) = delete;
};

#endif
