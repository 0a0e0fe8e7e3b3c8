// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkImageObscurance::VisibleVoxelsOnly: what a rendering through the opacity function can
// see is computed exactly as without it, the rest is 1 (and the ambient colour).
//
// "Can see" is checked from the renderer's side, independently of the filter's own test:
// random points of the volume, the scalar interpolated trilinearly there as the ray caster
// does, and where vtkPiecewiseFunction gives it an opacity above zero, the eight voxels of
// its cell must hold exactly the full computation's values.  And every voxel whose own
// opacity is above zero must too.
#include "ObscuranceTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using ObscuranceTest::MakeImage;

namespace
{
struct Run
{
  vtkSmartPointer<vtkImageData> Output;
  vtkDataArray* Obscurance() const { return this->Output->GetPointData()->GetArray("Obscurance"); }
  vtkDataArray* Spectral() const
  {
    return this->Output->GetPointData()->GetArray("SpectralObscurance");
  }
};

Run Compute(vtkImageData* image, vtkPiecewiseFunction* opacity, bool opacityDensity,
  vtkColorTransferFunction* colour, bool visibleOnly, int directions = 42, double dmax = 9)
{
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputData(image);
  filter->SetNumberOfDirections(directions);
  filter->SetMaxDistance(dmax);
  filter->SetOpacityTransferFunction(opacity);
  filter->SetDensityMode(
    opacityDensity ? vtkImageObscurance::Opacity : vtkImageObscurance::Intensity);
  filter->SetColorTransferFunction(colour);
  filter->SetAmbientColor(0.9, 0.8, 1.0);
  filter->SetVisibleVoxelsOnly(visibleOnly);
  filter->Update();
  Run run;
  run.Output = filter->GetOutput();
  return run;
}

/// Checks a visible-only run against the full one; returns the number of voxels it checked
/// as seen (so that a test can insist that something was seen).
int CheckSeenVoxels(vtkImageData* image, vtkPiecewiseFunction* opacity, const Run& full,
  const Run& visible, unsigned seed)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  auto id = [&](int x, int y, int z)
  { return x + dims[0] * (y + dims[1] * static_cast<vtkIdType>(z)); };
  auto same = [&](vtkIdType i)
  {
    bool equal = full.Obscurance()->GetTuple1(i) == visible.Obscurance()->GetTuple1(i);
    if (full.Spectral())
    {
      for (int c = 0; c < 3; ++c)
      {
        equal =
          equal && full.Spectral()->GetComponent(i, c) == visible.Spectral()->GetComponent(i, c);
      }
    }
    return equal;
  };
  int seen = 0, wrong = 0;
  // Voxels that are visible themselves.
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    if (opacity->GetValue(scalars->GetTuple1(i)) > 0.0)
    {
      ++seen;
      wrong += same(i) ? 0 : 1;
    }
  }
  // Ray samples between voxels: their cell's corners.
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int sample = 0; sample < 20000; ++sample)
  {
    const double p[3] = { unit(engine) * (dims[0] - 1), unit(engine) * (dims[1] - 1),
      unit(engine) * (dims[2] - 1) };
    int c0[3];
    double f[3];
    for (int j = 0; j < 3; ++j)
    {
      c0[j] = std::min(static_cast<int>(p[j]), dims[j] - 2);
      f[j] = p[j] - c0[j];
    }
    double value = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
      const double weight =
        (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
      value += weight * scalars->GetTuple1(id(c0[0] + dx, c0[1] + dy, c0[2] + dz));
    }
    if (opacity->GetValue(value) > 0.0)
    {
      ++seen;
      for (int corner = 0; corner < 8; ++corner)
      {
        const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
        wrong += same(id(c0[0] + dx, c0[1] + dy, c0[2] + dz)) ? 0 : 1;
      }
    }
  }
  CHECK(wrong == 0);
  return seen;
}

/// Voxels not computed are exactly 1 and the ambient colour; returns how many there are.
vtkIdType CountUncomputed(const Run& visible, const Run& full)
{
  vtkIdType uncomputed = 0;
  for (vtkIdType i = 0; i < visible.Obscurance()->GetNumberOfTuples(); ++i)
  {
    if (visible.Obscurance()->GetTuple1(i) != full.Obscurance()->GetTuple1(i))
    {
      ++uncomputed;
      REQUIRE(visible.Obscurance()->GetTuple1(i) == 1.0);
      if (visible.Spectral())
      {
        CHECK(visible.Spectral()->GetComponent(i, 0) == Approx(0.9).margin(1e-6));
        CHECK(visible.Spectral()->GetComponent(i, 1) == Approx(0.8).margin(1e-6));
        CHECK(visible.Spectral()->GetComponent(i, 2) == Approx(1.0).margin(1e-6));
      }
    }
  }
  return uncomputed;
}
} // namespace

TEST_CASE("visible voxels only: what a rendering sees equals the full computation")
{
  const int extent[6] = { 0, 31, 0, 27, 0, 23 };
  for (int type : { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_FLOAT })
  {
    for (unsigned seed : { 3u, 11u })
    {
      // Smooth blobs with noise: bright cores in a dim background, as in a CT.
      std::mt19937 noise(seed);
      std::uniform_real_distribution<double> jitter(-6.0, 6.0);
      auto value = [&](int x, int y, int z, int)
      {
        const double a = std::sin(0.31 * x + seed) + std::cos(0.27 * y) + std::sin(0.23 * z * seed);
        return std::round(std::max(0.0, std::min(255.0, 60.0 + 45.0 * a + jitter(noise))));
      };
      auto image = MakeImage(extent, type, value);
      // A narrow band (a sample between two voxel values can fall into it) and a ramp.
      vtkNew<vtkPiecewiseFunction> opacity;
      opacity->AddPoint(0, 0);
      opacity->AddPoint(99.6, 0);
      opacity->AddPoint(100.2, 0.7);
      opacity->AddPoint(100.8, 0);
      opacity->AddPoint(170, 0);
      opacity->AddPoint(200, 0.9);
      opacity->AddPoint(255, 1);
      vtkNew<vtkColorTransferFunction> colour;
      colour->AddRGBPoint(0, 0.2, 0.4, 1.0);
      colour->AddRGBPoint(255, 1.0, 0.9, 0.3);
      for (bool opacityDensity : { false, true })
      {
        for (vtkColorTransferFunction* c : { static_cast<vtkColorTransferFunction*>(nullptr),
               static_cast<vtkColorTransferFunction*>(colour) })
        {
          INFO("type " << type << ", seed " << seed
                       << (opacityDensity ? ", opacity" : ", intensity")
                       << (c ? ", spectral" : ""));
          const Run full = Compute(image, opacity, opacityDensity, c, false);
          const Run visible = Compute(image, opacity, opacityDensity, c, true);
          CHECK(CheckSeenVoxels(image, opacity, full, visible, seed) > 1000);
          // Something was left out (else the option would do nothing here).
          CHECK(CountUncomputed(visible, full) > 0);
        }
      }
    }
  }
}

TEST_CASE("visible voxels only: an opacity that is zero everywhere leaves everything at 1")
{
  const int extent[6] = { 0, 15, 0, 15, 0, 15 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(5, 50));
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(255, 0);
  const Run visible = Compute(image, opacity, false, nullptr, true);
  double range[2];
  visible.Obscurance()->GetRange(range);
  CHECK(range[0] == 1.0);
  CHECK(range[1] == 1.0);
}

TEST_CASE("visible voxels only: an opacity that is positive everywhere changes nothing")
{
  const int extent[6] = { 0, 19, 0, 17, 0, 13 };
  auto image = MakeImage(extent, VTK_UNSIGNED_SHORT, ObscuranceTest::RandomLevels(9, 300));
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.1);
  opacity->AddPoint(299, 0.5);
  const Run full = Compute(image, opacity, false, nullptr, false, 162);
  const Run visible = Compute(image, opacity, false, nullptr, true, 162);
  CHECK(CountUncomputed(visible, full) == 0);
}

TEST_CASE("visible voxels only: without an opacity function it is an error")
{
  const int extent[6] = { 0, 7, 0, 7, 0, 7 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 9));
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputData(image);
  filter->VisibleVoxelsOnlyOn();
  ObscuranceTest::EventCounter events(filter);
  filter->Update();
  CHECK(events.Errors >= 1);
  CHECK(events.LastError.find("VisibleVoxelsOnly needs an OpacityTransferFunction") !=
    std::string::npos);
  CHECK(filter->GetOutput()->GetPointData()->GetArray("Obscurance") == nullptr);
}
