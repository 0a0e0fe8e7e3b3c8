// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkImageSaliencyOpacity: the paper's two modulations (sec. 5.2, Figs. 6 and 7) against
// the formulas written out here, streaming, pass-through arrays and bad input.
#include "ObscuranceTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageSaliencyOpacity.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using ObscuranceTest::MakeImage;

namespace
{
vtkSmartPointer<vtkPiecewiseFunction> Ramp()
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, 0.0);
  f->AddPoint(100.0, 0.4);
  f->AddPoint(200.0, 0.9);
  return f;
}

/// A volume of scalars in [0, 200] with a "Saliency" array in [0, 1] on its points.
vtkSmartPointer<vtkImageData> MakeVolume(int type)
{
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  auto volume = MakeImage(extent, type,
    [](int x, int y, int z, int) { return static_cast<double>((x * 37 + y * 11 + z * 53) % 201); });
  auto saliency = MakeImage(extent, VTK_FLOAT,
    [](int x, int y, int z, int) { return ((x * 7 + y * 3 + z * 5) % 21) / 20.0; });
  saliency->GetPointData()->GetScalars()->SetName("Saliency");
  volume->GetPointData()->AddArray(saliency->GetPointData()->GetScalars());
  return volume;
}

/// The paper's rules, written out independently of the filter.
double Expected(double alpha, double s, int mode, double threshold, double gain)
{
  if (mode == vtkImageSaliencyOpacity::Multiply)
    return alpha * s;
  if (s < threshold)
    return 0.0;
  return std::min(1.0, alpha * gain);
}
}

TEST_CASE("saliency-driven opacity: defaults")
{
  vtkNew<vtkImageSaliencyOpacity> filter;
  CHECK(filter->GetMode() == vtkImageSaliencyOpacity::Multiply);
  CHECK(filter->GetThreshold() == 0.2);
  CHECK(filter->GetGain() == 1.0);
  CHECK(filter->GetOpacityTransferFunction() == nullptr);
  filter->SetThreshold(3.0);
  CHECK(filter->GetThreshold() == 1.0);
  filter->SetGain(-1.0);
  CHECK(filter->GetGain() == 0.0);
  filter->SetMode(7);
  CHECK(filter->GetMode() == vtkImageSaliencyOpacity::ThresholdGain);
}

TEST_CASE("saliency-driven opacity: multiply, and threshold with gain 1 and 2", "[valgrind]")
{
  auto ramp = Ramp();
  for (int type : { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_FLOAT, VTK_DOUBLE })
  {
    auto volume = MakeVolume(type);
    struct Setting
    {
      int Mode;
      double Threshold, Gain;
    };
    for (const Setting& c : { Setting{ 0, 0.2, 1.0 }, Setting{ 1, 0.2, 1.0 },
           Setting{ 1, 0.2, 2.0 }, Setting{ 1, 0.5, 3.0 }, Setting{ 1, 0.0, 0.5 } })
    {
      INFO("type " << type << ", mode " << c.Mode << ", threshold " << c.Threshold << ", gain "
                   << c.Gain);
      vtkNew<vtkImageSaliencyOpacity> filter;
      filter->SetInputData(volume);
      filter->SetOpacityTransferFunction(ramp);
      filter->SetMode(c.Mode);
      filter->SetThreshold(c.Threshold);
      filter->SetGain(c.Gain);
      filter->Update();
      vtkImageData* out = filter->GetOutput();
      vtkDataArray* modulated = out->GetPointData()->GetScalars();
      REQUIRE(modulated);
      REQUIRE(std::string(modulated->GetName()) == "ModulatedOpacity");
      REQUIRE(modulated->GetDataType() == VTK_FLOAT);
      // The volume's arrays come along.
      REQUIRE(out->GetPointData()->GetArray("scalars"));
      REQUIRE(out->GetPointData()->GetArray("Saliency"));
      vtkDataArray* scalars = volume->GetPointData()->GetScalars();
      vtkDataArray* saliency = volume->GetPointData()->GetArray("Saliency");
      int transparent = 0, kept = 0;
      for (vtkIdType i = 0; i < volume->GetNumberOfPoints(); ++i)
      {
        const double alpha = ramp->GetValue(scalars->GetTuple1(i));
        const double s = saliency->GetTuple1(i);
        const double e = Expected(alpha, s, c.Mode, c.Threshold, c.Gain);
        REQUIRE(modulated->GetTuple1(i) == Approx(e).margin(1e-6));
        transparent += (c.Mode == 1 && s < c.Threshold) ? 1 : 0;
        kept += (c.Mode == 1 && s >= c.Threshold && alpha > 0) ? 1 : 0;
      }
      if (c.Mode == 1 && c.Threshold > 0)
      {
        CHECK(transparent > 0);
        CHECK(kept > 0);
      }
    }
  }
}

TEST_CASE("saliency-driven opacity: ModulateOpacity clamps and handles NaN")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(0.6, 0.5, 0, 0.2, 1) == Approx(0.3));
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(0.6, 0.19, 1, 0.2, 1) == 0.0);
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(0.6, 0.2, 1, 0.2, 1) == Approx(0.6));
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(0.3, 0.9, 1, 0.2, 2) == Approx(0.6));
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(0.6, 0.9, 1, 0.2, 2) == 1.0);
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(1.7, 0.5, 0, 0.2, 1) == Approx(0.5));
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(-0.5, 0.5, 1, 0.2, 2) == 0.0);
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(nan, 0.5, 0, 0.2, 1) == 0.0);
  CHECK(vtkImageSaliencyOpacity::ModulateOpacity(0.5, nan, 1, 0.2, 1) == 0.0);
}

TEST_CASE("saliency-driven opacity: a separate saliency input, and streamed pieces")
{
  auto ramp = Ramp();
  auto volume = MakeVolume(VTK_UNSIGNED_CHAR);
  auto saliencyImage = vtkSmartPointer<vtkImageData>::New();
  saliencyImage->DeepCopy(volume);
  saliencyImage->GetPointData()->SetScalars(saliencyImage->GetPointData()->GetArray("Saliency"));
  auto bare = vtkSmartPointer<vtkImageData>::New();
  bare->DeepCopy(volume);
  bare->GetPointData()->RemoveArray("Saliency");

  vtkNew<vtkImageSaliencyOpacity> whole;
  whole->SetInputData(volume);
  whole->SetOpacityTransferFunction(ramp);
  whole->SetModeToThresholdGain();
  whole->SetGain(2.0);
  whole->Update();
  vtkImageData* reference = whole->GetOutput();

  vtkNew<vtkImageSaliencyOpacity> pieces;
  pieces->SetInputData(bare);
  pieces->SetSaliencyInputData(saliencyImage);
  pieces->SetOpacityTransferFunction(ramp);
  pieces->SetModeToThresholdGain();
  pieces->SetGain(2.0);
  vtkIdType covered = 0;
  for (int zPiece = 0; zPiece < 2; ++zPiece)
  {
    const int piece[6] = { 2, 9, 0, 8, 4 * zPiece, 4 * zPiece + 3 };
    pieces->UpdateExtent(piece);
    vtkImageData* out = pieces->GetOutput();
    REQUIRE(std::equal(piece, piece + 6, out->GetExtent()));
    REQUIRE(out->GetPointData()->GetArray("scalars"));
    REQUIRE(
      out->GetPointData()->GetArray("scalars")->GetNumberOfTuples() == out->GetNumberOfPoints());
    for (int z = piece[4]; z <= piece[5]; ++z)
      for (int y = piece[2]; y <= piece[3]; ++y)
        for (int x = piece[0]; x <= piece[1]; ++x, ++covered)
        {
          int ijk[3] = { x, y, z };
          const vtkIdType a = out->ComputePointId(ijk);
          const vtkIdType b = reference->ComputePointId(ijk);
          REQUIRE(out->GetPointData()->GetScalars()->GetTuple1(a) ==
            reference->GetPointData()->GetScalars()->GetTuple1(b));
          REQUIRE(out->GetPointData()->GetArray("scalars")->GetTuple1(a) ==
            volume->GetPointData()->GetScalars()->GetTuple1(b));
        }
  }
  CHECK(covered == 8 * 9 * 8);
}

TEST_CASE("saliency-driven opacity: bad input gives a clear error, no crash", "[valgrind]")
{
  auto ramp = Ramp();
  auto volume = MakeVolume(VTK_UNSIGNED_CHAR);
  auto run = [](vtkImageSaliencyOpacity* filter, const char* expected)
  {
    ObscuranceTest::EventCounter events(filter);
    filter->Update();
    CHECK(events.Errors >= 1);
    INFO("last error: " << events.LastError);
    CHECK(events.LastError.find(expected) != std::string::npos);
    CHECK(filter->GetOutput()->GetPointData()->GetArray("ModulatedOpacity") == nullptr);
  };
  SECTION("no opacity transfer function")
  {
    vtkNew<vtkImageSaliencyOpacity> filter;
    filter->SetInputData(volume);
    run(filter, "OpacityTransferFunction");
  }
  SECTION("no saliency array")
  {
    const int extent[6] = { 0, 3, 0, 3, 0, 3 };
    vtkNew<vtkImageSaliencyOpacity> filter;
    filter->SetInputData(
      MakeImage(extent, VTK_UNSIGNED_CHAR, [](int, int, int, int) { return 1; }));
    filter->SetOpacityTransferFunction(ramp);
    run(filter, "Saliency");
  }
  SECTION("a saliency array with three components")
  {
    const int extent[6] = { 0, 9, 0, 8, 0, 7 };
    auto three = MakeImage(
      extent, VTK_FLOAT, [](int, int, int, int c) { return c; }, 3);
    three->GetPointData()->GetScalars()->SetName("Saliency");
    vtkNew<vtkImageSaliencyOpacity> filter;
    filter->SetInputData(volume);
    filter->SetSaliencyInputData(three);
    filter->SetOpacityTransferFunction(ramp);
    run(filter, "component");
  }
  SECTION("an input component that does not exist")
  {
    vtkNew<vtkImageSaliencyOpacity> filter;
    filter->SetInputData(volume);
    filter->SetOpacityTransferFunction(ramp);
    filter->SetInputComponent(1);
    run(filter, "InputComponent");
  }
}

TEST_CASE("saliency-driven opacity: editing the opacity function re-executes")
{
  auto ramp = Ramp();
  auto volume = MakeVolume(VTK_UNSIGNED_CHAR);
  vtkNew<vtkImageSaliencyOpacity> filter;
  filter->SetInputData(volume);
  filter->SetOpacityTransferFunction(ramp);
  filter->Update();
  const double before = filter->GetOutput()->GetPointData()->GetScalars()->GetRange()[1];
  ramp->AddPoint(200.0, 0.1);
  filter->Update();
  const double after = filter->GetOutput()->GetPointData()->GetScalars()->GetRange()[1];
  CHECK(after < before);
}
