// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The transfer function of a run (the opacity and colour of the rendering, the opacity of
// --density opacity): a file, a preset, or a phantom's own look.
#include "ObscuranceCommand.h"

#include "vtkColorTransferFunction.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkObscuranceTransferFunctionPresets.h"
#include "vtkObscuranceTransferFunctionReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkStringArray.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <sstream>
#include <string>

namespace
{
/// The look of a phantom, used when no preset or file is given.
void PhantomLook(const std::string& phantom, vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* color, vtkVolumeProperty* property)
{
  property->ShadeOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.2);
  if (phantom == "cube")
  {
    // The paper's colours (Fig. 4); labels need nearest interpolation, or the floor gets
    // fringes of the walls' labels.
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.5, 1.0);
    opacity->AddPoint(3.0, 1.0);
    color->AddRGBPoint(1.0, 0.2, 0.8, 0.2);
    color->AddRGBPoint(2.0, 0.2, 0.3, 0.9);
    color->AddRGBPoint(3.0, 1.0, 1.0, 1.0);
    property->SetInterpolationTypeToNearest();
  }
  else
  {
    // Spheres (64, 128, 255) and vessels (lumen 220): an 8-bit angiography-like ramp.
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(40.0, 0.0);
    opacity->AddPoint(phantom == "spheres" ? 60.0 : 120.0, phantom == "spheres" ? 0.15 : 0.6);
    opacity->AddPoint(255.0, 1.0);
    color->AddRGBPoint(40.0, 0.6, 0.1, 0.1);
    color->AddRGBPoint(140.0, 0.9, 0.6, 0.3);
    color->AddRGBPoint(255.0, 1.0, 0.95, 0.85);
    property->SetInterpolationTypeToLinear();
  }
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
}

} // namespace

void ObscuranceCommand::BuildTransferFunction()
{
  const auto& o = this->Options;
  // A phantom, or a volume this program wrote from one, keeps the phantom's look.
  std::string phantom = o.Phantom;
  auto recorded =
    vtkStringArray::SafeDownCast(this->Input->GetFieldData()->GetAbstractArray(PhantomField));
  if (phantom.empty() && recorded && recorded->GetNumberOfValues() == 1)
  {
    phantom = recorded->GetValue(0);
  }
  if (!o.TransferFunctionFile.empty())
  {
    vtkNew<vtkObscuranceTransferFunctionReader> reader;
    this->Messages.Watch(reader);
    reader->SetFileName(o.TransferFunctionFile.c_str());
    reader->SetScalarRange(this->ScalarRange);
    if (!reader->Read())
    {
      this->Messages.Take();
      std::ostringstream message;
      message << "--tf " << o.TransferFunctionFile;
      if (reader->GetErrorLine() > 0)
      {
        message << ":" << reader->GetErrorLine() << ":" << reader->GetErrorColumn();
      }
      message << ": " << reader->GetErrorMessage();
      throw Failure{ ObscuranceExitBadInput, message.str() };
    }
    this->Opacity->DeepCopy(reader->GetScalarOpacity());
    this->Color->DeepCopy(reader->GetColor());
    if (reader->GetGradientOpacity())
    {
      this->GradientOpacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
      this->GradientOpacity->DeepCopy(reader->GetGradientOpacity());
      this->Property->SetGradientOpacity(this->GradientOpacity);
    }
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetColor(this->Color);
    // The cube phantom's values are labels: interpolated, the floor gets fringes of the
    // walls' colours, whatever the file says.
    if (phantom == "cube")
    {
      this->Property->SetInterpolationTypeToNearest();
    }
    else
    {
      this->Property->SetInterpolationTypeToLinear();
    }
    this->Property->ShadeOn();
    this->Property->SetAmbient(0.2);
    this->Property->SetDiffuse(0.8);
    this->Property->SetSpecular(0.2);
    this->TransferFunctionName =
      "file " + vtksys::SystemTools::GetFilenameName(o.TransferFunctionFile);
    return;
  }
  if (o.Preset.empty() && (phantom == "cube" || phantom == "vessels" || phantom == "spheres"))
  {
    PhantomLook(phantom, this->Opacity, this->Color, this->Property);
    this->TransferFunctionName = phantom + " phantom's own";
    return;
  }
  vtkNew<vtkObscuranceTransferFunctionPresets> presets;
  this->Messages.Watch(presets);
  presets->SetPresetFromName(o.Preset.empty() ? "ct-bone" : o.Preset.c_str());
  presets->SetScalarRange(this->ScalarRange);
  if (o.TransferFunctionUnits == "data")
  {
    presets->SetRangeModeToDataUnits();
  }
  else if (o.TransferFunctionUnits == "relative")
  {
    presets->SetRangeModeToRelative();
  }
  if (!presets->Build(this->Opacity, this->Color) || !presets->Apply(this->Property))
  {
    throw Failure{ ObscuranceExitBadInput, "--preset: " + this->Messages.Take() };
  }
  // Apply() made new functions; keep ours, which the obscurance filter also uses.
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetColor(this->Color);
  this->TransferFunctionName = std::string("preset ") + presets->GetPresetAsString() + " (" +
    (presets->UsesDataUnits() ? "data units" : "mapped onto the scalar range") + ")";
}
