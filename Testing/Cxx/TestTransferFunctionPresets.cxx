// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkObscuranceTransferFunctionPresets: names, the properties each preset promises (air
// transparent, bone opaque...), the nominal-to-scalar-range mapping written out here, the
// Automatic rule, and bad input.
#include "ObscuranceTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObscuranceTransferFunctionPresets.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

using Presets = vtkObscuranceTransferFunctionPresets;

TEST_CASE("Presets: names round-trip; unknown names are refused", "[presets]")
{
  REQUIRE(Presets::GetNumberOfPresets() == 4);
  for (int preset = 0; preset < Presets::GetNumberOfPresets(); ++preset)
  {
    const char* name = Presets::GetPresetName(preset);
    REQUIRE(name != nullptr);
    CHECK(Presets::GetPresetFromName(name) == preset);
  }
  CHECK(std::string(Presets::GetPresetName(Presets::CTBone)) == "ct-bone");
  CHECK(Presets::GetPresetName(-1) == nullptr);
  CHECK(Presets::GetPresetName(4) == nullptr);
  CHECK(Presets::GetPresetFromName("bone") == -1);
  CHECK(Presets::GetPresetFromName("") == -1);
  CHECK(Presets::GetPresetFromName(nullptr) == -1);
  vtkNew<Presets> presets;
  presets->SetPreset(Presets::MRI);
  CHECK_FALSE(presets->SetPresetFromName("CT-BONE"));
  CHECK(presets->GetPreset() == Presets::MRI);
  CHECK(presets->SetPresetFromName("angiography"));
  CHECK(presets->GetPreset() == Presets::Angiography);
  presets->SetPreset(99);
  CHECK(presets->GetPreset() == Presets::MRI); // clamped
}

TEST_CASE(
  "Presets: every preset is a valid, monotone, transparent-background function", "[presets]")
{
  for (int preset = 0; preset < Presets::GetNumberOfPresets(); ++preset)
  {
    INFO("preset " << Presets::GetPresetName(preset));
    vtkNew<Presets> presets;
    presets->SetPreset(preset);
    presets->SetRangeModeToDataUnits();
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkNew<vtkColorTransferFunction> color;
    opacity->AddPoint(-5000, 1.0); // stale points must go
    REQUIRE(presets->Build(opacity, color));
    double nominal[2];
    REQUIRE(Presets::GetNominalRange(preset, nominal));
    CHECK(opacity->GetValue(nominal[0]) == 0.0);
    CHECK(opacity->GetValue(-5000) == 0.0);
    double previous = 0.0;
    for (int i = 0; i <= 200; ++i)
    {
      const double x = nominal[0] + (nominal[1] - nominal[0]) * i / 200.0;
      const double a = opacity->GetValue(x);
      CHECK(a >= previous - 1e-12); // equal points interpolate to within rounding
      CHECK(a <= 1.0);
      previous = a;
      double rgb[3];
      color->GetColor(x, rgb);
      for (double c : rgb)
      {
        CHECK(c >= 0.0);
        CHECK(c <= 1.0);
      }
    }
    CHECK(opacity->GetValue(nominal[1]) > 0.5); // the densest tissue shows
  }
  CHECK_FALSE(Presets::GetNominalRange(7, nullptr));
}

TEST_CASE("Presets: CT presets in Hounsfield units", "[presets]")
{
  vtkNew<Presets> presets;
  vtkNew<vtkPiecewiseFunction> bone, soft;
  presets->SetRangeModeToDataUnits();
  REQUIRE(presets->Build(bone, nullptr));
  presets->SetPreset(Presets::CTSoftTissue);
  REQUIRE(presets->Build(soft, nullptr));
  // Air and water are invisible in the bone preset; cortical bone is nearly opaque.
  CHECK(bone->GetValue(-1000) == 0.0);
  CHECK(bone->GetValue(0) == 0.0);
  CHECK(bone->GetValue(40) == 0.0);
  CHECK(bone->GetValue(1200) > 0.8);
  // The soft-tissue preset shows muscle, translucent, and keeps air invisible.
  CHECK(soft->GetValue(-1000) == 0.0);
  CHECK(soft->GetValue(40) > 0.0);
  CHECK(soft->GetValue(40) < 0.5);
  CHECK(soft->GetValue(1000) > soft->GetValue(40));
}

TEST_CASE("Presets: the Relative mode maps the nominal range linearly", "[presets]")
{
  const double ranges[][2] = { { 0, 4095 }, { 0, 255 }, { -3.5, 12.25 }, { 1e6, 1e6 + 1 } };
  for (int preset = 0; preset < Presets::GetNumberOfPresets(); ++preset)
  {
    for (const auto& range : ranges)
    {
      INFO("preset " << Presets::GetPresetName(preset) << " range " << range[0] << " " << range[1]);
      vtkNew<Presets> presets;
      presets->SetPreset(preset);
      vtkNew<vtkPiecewiseFunction> dataOpacity, mappedOpacity;
      vtkNew<vtkColorTransferFunction> dataColor, mappedColor;
      presets->SetRangeModeToDataUnits();
      REQUIRE(presets->Build(dataOpacity, dataColor));
      presets->SetRangeModeToRelative();
      presets->SetScalarRange(range[0], range[1]);
      REQUIRE(presets->Build(mappedOpacity, mappedColor));
      CHECK_FALSE(presets->UsesDataUnits());
      double nominal[2];
      Presets::GetNominalRange(preset, nominal);
      for (int i = 0; i <= 50; ++i)
      {
        const double x = nominal[0] + (nominal[1] - nominal[0]) * i / 50.0;
        const double y =
          range[0] + (x - nominal[0]) * (range[1] - range[0]) / (nominal[1] - nominal[0]);
        CHECK(mappedOpacity->GetValue(y) == Approx(dataOpacity->GetValue(x)).margin(1e-9));
        double a[3], b[3];
        dataColor->GetColor(x, a);
        mappedColor->GetColor(y, b);
        for (int c = 0; c < 3; ++c)
        {
          CHECK(b[c] == Approx(a[c]).margin(1e-6));
        }
      }
    }
  }
}

TEST_CASE("Presets: the Automatic mode", "[presets]")
{
  vtkNew<Presets> presets;
  CHECK(presets->GetRangeMode() == Presets::Automatic);
  CHECK(presets->UsesDataUnits()); // no range: data units
  presets->SetScalarRange(-1024, 3071);
  CHECK(presets->UsesDataUnits()); // HU: air present
  presets->SetScalarRange(0, 4095);
  CHECK_FALSE(presets->UsesDataUnits()); // stored without the rescale: relative
  presets->SetPreset(Presets::MRI);
  presets->SetScalarRange(-1024, 3071);
  CHECK_FALSE(presets->UsesDataUnits()); // no absolute units
  presets->SetScalarRange(std::numeric_limits<double>::quiet_NaN(), 1.0);
  CHECK(presets->UsesDataUnits());
}

TEST_CASE("Presets: bad input gives an error, never garbage", "[presets]")
{
  vtkNew<Presets> presets;
  ObscuranceTest::EventCounter events(presets);
  presets->SetRangeModeToRelative();
  vtkNew<vtkPiecewiseFunction> opacity;
  const double bad[][2] = { { 0, 0 }, { 5, 1 }, { 0, std::numeric_limits<double>::infinity() },
    { std::numeric_limits<double>::quiet_NaN(), 1 } };
  for (const auto& range : bad)
  {
    presets->SetScalarRange(range[0], range[1]);
    CHECK_FALSE(presets->Build(opacity, nullptr));
  }
  CHECK(events.Errors == 4);
  CHECK(events.LastError.find("scalar range") != std::string::npos);
  CHECK_FALSE(presets->Apply(nullptr));
  presets->SetScalarRange(0, 255);
  vtkNew<vtkVolumeProperty> property;
  REQUIRE(presets->Apply(property));
  CHECK(property->GetShade() == 1);
  CHECK(property->GetScalarOpacity()->GetSize() > 2);
  CHECK(property->GetRGBTransferFunction()->GetSize() > 2);
  CHECK(property->GetScalarOpacity()->GetValue(255) > 0.5);
}
