// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceTransferFunctionPresets.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkObscuranceTransferFunctionPresets);

namespace
{
struct OpacityPoint
{
  double X, Alpha;
};
struct ColorPoint
{
  double X, R, G, B;
};

/// A preset as written: points in the units of its nominal range, and its shading.
struct PresetTable
{
  const char* Name;
  double Nominal[2];
  bool Calibrated; // data units are absolute (HU) and Automatic may use them as such
  const OpacityPoint* Opacity;
  int NumberOfOpacityPoints;
  const ColorPoint* Color;
  int NumberOfColorPoints;
  double Ambient, Diffuse, Specular, SpecularPower;
};

// CT bone (HU): everything below dense bone is transparent; cortical bone ivory.
const OpacityPoint CTBoneOpacity[] = { { -1024, 0.0 }, { 150, 0.0 }, { 300, 0.35 }, { 600, 0.8 },
  { 1500, 0.95 }, { 3071, 0.95 } };
const ColorPoint CTBoneColor[] = { { -1024, 0.3, 0.1, 0.05 }, { 150, 0.55, 0.25, 0.15 },
  { 300, 0.88, 0.7, 0.5 }, { 700, 1.0, 0.96, 0.88 }, { 3071, 1.0, 1.0, 1.0 } };

// CT soft tissue (HU): skin and fat faint, muscle translucent red, bone opaque.
const OpacityPoint CTSoftTissueOpacity[] = { { -1024, 0.0 }, { -500, 0.0 }, { -200, 0.05 },
  { 20, 0.15 }, { 80, 0.3 }, { 300, 0.7 }, { 3071, 0.85 } };
const ColorPoint CTSoftTissueColor[] = { { -1024, 0.0, 0.0, 0.0 }, { -500, 0.55, 0.25, 0.15 },
  { -100, 0.93, 0.77, 0.62 }, { 40, 0.78, 0.3, 0.25 }, { 300, 1.0, 0.94, 0.85 },
  { 3071, 1.0, 1.0, 1.0 } };

// Angiography (8-bit): background transparent, contrast-filled vessels red to white.
const OpacityPoint AngiographyOpacity[] = { { 0, 0.0 }, { 60, 0.0 }, { 110, 0.35 }, { 180, 0.85 },
  { 255, 0.95 } };
const ColorPoint AngiographyColor[] = { { 0, 0.2, 0.0, 0.0 }, { 60, 0.55, 0.05, 0.05 },
  { 140, 0.85, 0.2, 0.15 }, { 220, 1.0, 0.85, 0.75 }, { 255, 1.0, 1.0, 1.0 } };

// MRI (8-bit T1 head): noise transparent, soft tissue skin-toned, bright tissue opaque.
const OpacityPoint MRIOpacity[] = { { 0, 0.0 }, { 35, 0.0 }, { 80, 0.2 }, { 150, 0.6 },
  { 255, 0.85 } };
const ColorPoint MRIColor[] = { { 0, 0.0, 0.0, 0.0 }, { 35, 0.35, 0.2, 0.15 },
  { 100, 0.85, 0.62, 0.5 }, { 180, 0.97, 0.9, 0.82 }, { 255, 1.0, 1.0, 1.0 } };

#define OBSCURANCE_COUNT(a) static_cast<int>(sizeof(a) / sizeof((a)[0]))
const PresetTable Tables[] = {
  { "ct-bone", { -1024, 3071 }, true, CTBoneOpacity, OBSCURANCE_COUNT(CTBoneOpacity), CTBoneColor,
    OBSCURANCE_COUNT(CTBoneColor), 0.2, 0.8, 0.3, 20.0 },
  { "ct-soft-tissue", { -1024, 3071 }, true, CTSoftTissueOpacity,
    OBSCURANCE_COUNT(CTSoftTissueOpacity), CTSoftTissueColor, OBSCURANCE_COUNT(CTSoftTissueColor),
    0.25, 0.75, 0.15, 10.0 },
  { "angiography", { 0, 255 }, false, AngiographyOpacity, OBSCURANCE_COUNT(AngiographyOpacity),
    AngiographyColor, OBSCURANCE_COUNT(AngiographyColor), 0.2, 0.8, 0.4, 30.0 },
  { "mri", { 0, 255 }, false, MRIOpacity, OBSCURANCE_COUNT(MRIOpacity), MRIColor,
    OBSCURANCE_COUNT(MRIColor), 0.25, 0.75, 0.15, 10.0 },
};
#undef OBSCURANCE_COUNT

bool ValidRange(const double range[2])
{
  return std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1];
}
} // namespace

//------------------------------------------------------------------------------
const char* vtkObscuranceTransferFunctionPresets::GetPresetName(int preset)
{
  return preset >= 0 && preset < GetNumberOfPresets() ? Tables[preset].Name : nullptr;
}

//------------------------------------------------------------------------------
int vtkObscuranceTransferFunctionPresets::GetPresetFromName(const char* name)
{
  for (int preset = 0; name && preset < GetNumberOfPresets(); ++preset)
  {
    if (std::strcmp(name, Tables[preset].Name) == 0)
    {
      return preset;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool vtkObscuranceTransferFunctionPresets::SetPresetFromName(const char* name)
{
  const int preset = GetPresetFromName(name);
  if (preset < 0)
  {
    return false;
  }
  this->SetPreset(preset);
  return true;
}

//------------------------------------------------------------------------------
bool vtkObscuranceTransferFunctionPresets::GetNominalRange(int preset, double range[2])
{
  if (preset < 0 || preset >= GetNumberOfPresets())
  {
    return false;
  }
  range[0] = Tables[preset].Nominal[0];
  range[1] = Tables[preset].Nominal[1];
  return true;
}

//------------------------------------------------------------------------------
const char* vtkObscuranceTransferFunctionPresets::GetRangeModeAsString()
{
  switch (this->RangeMode)
  {
    case DataUnits:
      return "DataUnits";
    case Relative:
      return "Relative";
    default:
      return "Automatic";
  }
}

//------------------------------------------------------------------------------
bool vtkObscuranceTransferFunctionPresets::UsesDataUnits()
{
  switch (this->RangeMode)
  {
    case DataUnits:
      return true;
    case Relative:
      return false;
    default:
      if (!ValidRange(this->ScalarRange))
      {
        return true;
      }
      return Tables[this->Preset].Calibrated && this->ScalarRange[0] <= -500.0;
  }
}

//------------------------------------------------------------------------------
bool vtkObscuranceTransferFunctionPresets::Build(
  vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color)
{
  const PresetTable& table = Tables[this->Preset];
  const bool dataUnits = this->UsesDataUnits();
  if (!dataUnits && !ValidRange(this->ScalarRange))
  {
    vtkErrorMacro("Preset " << table.Name << ": the Relative mode needs a finite scalar range "
                            << "of positive width, not [" << this->ScalarRange[0] << ", "
                            << this->ScalarRange[1] << "]");
    return false;
  }
  // x -> lo + (x - n0) * scale maps the nominal range onto the scalar range.
  const double scale = dataUnits
    ? 1.0
    : (this->ScalarRange[1] - this->ScalarRange[0]) / (table.Nominal[1] - table.Nominal[0]);
  const double from = dataUnits ? 0.0 : table.Nominal[0];
  const double to = dataUnits ? 0.0 : this->ScalarRange[0];
  auto place = [&](double x) { return to + (x - from) * scale; };
  if (opacity)
  {
    opacity->RemoveAllPoints();
    for (int i = 0; i < table.NumberOfOpacityPoints; ++i)
    {
      opacity->AddPoint(place(table.Opacity[i].X), table.Opacity[i].Alpha);
    }
  }
  if (color)
  {
    color->RemoveAllPoints();
    for (int i = 0; i < table.NumberOfColorPoints; ++i)
    {
      const ColorPoint& p = table.Color[i];
      color->AddRGBPoint(place(p.X), p.R, p.G, p.B);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkObscuranceTransferFunctionPresets::Apply(vtkVolumeProperty* property)
{
  if (!property)
  {
    vtkErrorMacro("Apply: no volume property");
    return false;
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> color;
  if (!this->Build(opacity, color))
  {
    return false;
  }
  const PresetTable& table = Tables[this->Preset];
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(table.Ambient);
  property->SetDiffuse(table.Diffuse);
  property->SetSpecular(table.Specular);
  property->SetSpecularPower(table.SpecularPower);
  return true;
}

//------------------------------------------------------------------------------
void vtkObscuranceTransferFunctionPresets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << this->GetPresetAsString() << "\n";
  os << indent << "RangeMode: " << this->GetRangeModeAsString() << "\n";
  os << indent << "ScalarRange: " << this->ScalarRange[0] << ", " << this->ScalarRange[1] << "\n";
}
