// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Numerical stability of vtkImageObscurance on stiff and extreme cases (docs/robustness.md):
// extreme MaxDistance and spacings, scalar values at the limits of every type, non-finite
// values, constant volumes, the stack's worst case, degenerate shapes, 2562 directions.
// Every case checks that the output is finite, lies in [0, 1] (spectral: in the documented
// range) and equals the brute-force reference (Testing/Reference) where that is defined.
#include "ObscuranceReference.h"
#include "ObscuranceTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTypeTraits.h"

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

using ObscuranceTest::MakeImage;
using ObscuranceTest::MaxAbsDifference;

namespace
{
struct Case
{
  int Directions = 42;
  double MaxDistance = 4.0;
  int Function = vtkImageObscurance::SquareRoot;
  vtkPiecewiseFunction* Opacity = nullptr;
  vtkColorTransferFunction* Colour = nullptr;
};

/// Largest |component| the spectral obscurance can reach: ambient 1 and the colours' range.
double SpectralBound(vtkColorTransferFunction* colour)
{
  double bound = 1.0;
  for (int i = 0; colour && i < colour->GetSize(); ++i)
  {
    double node[6];
    colour->GetNodeValue(i, node);
    for (int c = 1; c <= 3; ++c)
    {
      bound = std::max(bound, std::abs(node[c]));
    }
  }
  return bound;
}

/**
 * Runs the filter, checks every output value is finite and in range, and compares with the
 * reference.  Returns the filter's output (a copy).
 */
vtkSmartPointer<vtkImageData> Check(vtkImageData* image, const Case& c, double tolerance = 1e-5)
{
  vtkNew<vtkImageObscurance> filter;
  ObscuranceTest::EventCounter events(filter);
  filter->SetInputData(image);
  filter->SetNumberOfDirections(c.Directions);
  filter->SetMaxDistance(c.MaxDistance);
  filter->SetDistanceFunction(c.Function);
  if (c.Opacity)
  {
    filter->SetDensityModeToOpacity();
    filter->SetOpacityTransferFunction(c.Opacity);
  }
  filter->SetColorTransferFunction(c.Colour);
  filter->Update();
  INFO("directions " << c.Directions << ", dmax " << c.MaxDistance << ", rho " << c.Function
                     << ", opacity " << (c.Opacity != nullptr) << ", colour "
                     << (c.Colour != nullptr) << ", last error '" << events.LastError << "'");
  REQUIRE(events.Errors == 0);
  vtkDataArray* o = filter->GetOutput()->GetPointData()->GetArray("Obscurance");
  REQUIRE(o);
  REQUIRE(o->GetNumberOfTuples() == image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
  {
    const double v = o->GetTuple1(i);
    REQUIRE(std::isfinite(v));
    REQUIRE(v >= 0.0);
    REQUIRE(v <= 1.0);
  }
  ObscuranceReference::Parameters p;
  p.NumberOfDirections = c.Directions;
  p.MaxDistance = c.MaxDistance;
  p.DistanceFunction = c.Function;
  p.OpacityMode = c.Opacity != nullptr;
  p.Opacity = c.Opacity;
  p.Colour = c.Colour;
  const auto reference = ObscuranceReference::Compute(image, p);
  CHECK(MaxAbsDifference(o, reference.Obscurance) <= tolerance);
  if (c.Colour)
  {
    vtkDataArray* w = filter->GetOutput()->GetPointData()->GetArray("SpectralObscurance");
    REQUIRE(w);
    const double bound = SpectralBound(c.Colour);
    for (vtkIdType i = 0; i < w->GetNumberOfTuples(); ++i)
      for (int k = 0; k < 3; ++k)
      {
        const double v = w->GetComponent(i, k);
        REQUIRE(std::isfinite(v));
        REQUIRE(std::abs(v) <= bound * (1 + 1e-6));
      }
    CHECK(MaxAbsDifference(w, reference.SpectralObscurance, 3) <= tolerance * bound);
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(filter->GetOutput());
  return copy;
}

vtkSmartPointer<vtkPiecewiseFunction> Ramp(double lo, double hi)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(lo, 0.0);
  f->AddPoint(0.5 * lo + 0.5 * hi, 0.4); // halves first: lo + hi may overflow
  f->AddPoint(hi, 1.0);
  return f;
}

vtkSmartPointer<vtkColorTransferFunction> Colours(double lo, double hi)
{
  auto f = vtkSmartPointer<vtkColorTransferFunction>::New();
  f->AddRGBPoint(lo, 0.1, 0.9, 0.2);
  f->AddRGBPoint(0.5 * lo + 0.5 * hi, 0.2, 0.3, 1.0);
  f->AddRGBPoint(hi, 1.0, 1.0, 0.9);
  return f;
}

/// An image of type T whose voxels are drawn (seeded) from `values`, set exactly (no double
/// round trip, which would lose the low bits of 64-bit limits).
template <typename T>
vtkSmartPointer<vtkImageData> ImageOf(const int extent[6], const std::vector<T>& values,
  unsigned seed, const double spacing[3] = nullptr)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  if (spacing)
  {
    image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  }
  image->AllocateScalars(vtkTypeTraits<T>::VTKTypeID(), 1);
  T* data = static_cast<T*>(image->GetScalarPointer());
  std::mt19937 engine(seed);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    data[i] = values[pick(engine)];
  }
  return image;
}

/// The limits of T and their neighbours, plus zero.
template <typename T>
std::vector<T> Limits()
{
  using L = std::numeric_limits<T>;
  std::vector<T> v = { L::lowest(), static_cast<T>(L::lowest() + 1), T(0), T(1),
    static_cast<T>(L::max() - 1), L::max() };
  if (!L::is_integer)
  {
    v.push_back(L::denorm_min());
    v.push_back(-L::denorm_min());
    v.push_back(L::min()); // smallest normal
  }
  return v;
}

template <typename T>
void CheckTypeLimits()
{
  const int extent[6] = { 0, 6, 0, 5, 0, 4 };
  const auto values = Limits<T>();
  auto image = ImageOf<T>(extent, values, 11);
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  auto opacity = Ramp(lo, hi);
  auto colour = Colours(lo, hi);
  INFO("type " << vtkImageScalarTypeNameMacro(vtkTypeTraits<T>::VTKTypeID()));
  for (int f : { vtkImageObscurance::AllOrNothing, vtkImageObscurance::SquareRoot })
  {
    Case c;
    c.Function = f;
    Check(image, c); // intensity: compared in T itself
    c.Colour = colour;
    Check(image, c);
    c.Opacity = opacity; // the opacity path: the limits through the transfer function
    Check(image, c);
  }
}
}

TEST_CASE("MaxDistance from 1e-6 x spacing to 1e6 x the diagonal", "[stability]")
{
  const int extent[6] = { 0, 7, 0, 6, 0, 5 };
  const double spacing[3] = { 0.5, 1.0, 2.0 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(3, 4), 1, spacing);
  const double diagonal = std::sqrt(3.5 * 3.5 + 6.0 * 6.0 + 10.0 * 10.0);
  for (double dmax : { 1e-6 * 0.5, 0.5, 0.99 * 0.5, 2.0, diagonal, 1e6 * diagonal, 1e300,
         std::numeric_limits<double>::max() })
    for (int f = vtkImageObscurance::AllOrNothing; f <= vtkImageObscurance::SquareRoot; ++f)
    {
      Case c;
      c.MaxDistance = dmax;
      c.Function = f;
      auto out = Check(image, c);
      if (dmax < 0.5)
      {
        // Nothing lies closer than one voxel: every direction is open.
        vtkDataArray* o = out->GetPointData()->GetScalars();
        for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
          REQUIRE(o->GetTuple1(i) == 1.0);
      }
    }
}

TEST_CASE("spacing ratios up to 1000:1, tiny and huge spacings", "[stability]")
{
  const int extent[6] = { 0, 6, 0, 5, 0, 4 };
  struct Spacing
  {
    double S[3];
  };
  for (const Spacing& s :
    { Spacing{ { 1, 1, 1000 } }, Spacing{ { 1000, 1, 1 } }, Spacing{ { 1, 1e-3, 1 } },
      Spacing{ { 1e-3, 1, 1e3 } }, Spacing{ { 1e-9, 1e-9, 1e-9 } }, Spacing{ { 1e9, 1e9, 1e9 } },
      Spacing{ { 1e-9, 2e-9, 5e-9 } }, Spacing{ { 1e9, 3e9, 1e9 } }, Spacing{ { 1e-9, 1, 1e9 } },
      Spacing{ { 1e-150, 1e-150, 1e-150 } }, Spacing{ { 1e150, 1e150, 1e150 } } })
  {
    auto image = MakeImage(extent, VTK_FLOAT, ObscuranceTest::RandomLevels(5, 3), 1, s.S);
    const double largest = std::max({ s.S[0], s.S[1], s.S[2] });
    const double smallest = std::min({ s.S[0], s.S[1], s.S[2] });
    INFO("spacing " << s.S[0] << " " << s.S[1] << " " << s.S[2]);
    for (double dmax : { 3 * smallest, 3 * largest })
      for (int f : { vtkImageObscurance::Linear, vtkImageObscurance::Exponential })
      {
        Case c;
        c.MaxDistance = dmax;
        c.Function = f;
        Check(image, c);
      }
    // The automatic MaxDistance (64 x the smallest spacing) resolves with any scale.
    vtkNew<vtkImageObscurance> automatic;
    automatic->SetInputData(image);
    automatic->Update();
    CHECK(automatic->GetMaxDistance() == 64 * smallest);
    ObscuranceReference::Parameters p;
    p.MaxDistance = 64 * smallest;
    CHECK(MaxAbsDifference(automatic->GetOutput()->GetPointData()->GetScalars(),
            ObscuranceReference::Compute(image, p).Obscurance) <= 1e-5);
  }
}

TEST_CASE("8 to 64-bit integer limits, intensity, opacity and colour", "[stability]")
{
  CheckTypeLimits<signed char>();
  CheckTypeLimits<unsigned char>();
  CheckTypeLimits<short>();
  CheckTypeLimits<unsigned short>();
  CheckTypeLimits<int>();
  CheckTypeLimits<unsigned int>();
  CheckTypeLimits<long long>();
  CheckTypeLimits<unsigned long long>();
}

TEST_CASE("float and double limits, denormals", "[stability]")
{
  CheckTypeLimits<float>();
  CheckTypeLimits<double>();
}

TEST_CASE("NaN and +-Inf voxels", "[stability][valgrind]")
{
  // NaN never occludes and gets O = 1; +-Inf are ordinary, ordered values (+Inf occludes
  // every finite voxel, -Inf is occluded by every other value, equal infinities do not
  // occlude each other).  In Opacity mode they take the transfer function's end values.
  const int extent[6] = { 0, 7, 0, 6, 0, 5 };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values = { nan, inf, -inf, 0.0, 1.0, -1.0, DBL_MAX, -DBL_MAX,
    std::numeric_limits<double>::denorm_min() };
  auto asDouble = ImageOf<double>(extent, values, 21);
  const float finf = std::numeric_limits<float>::infinity();
  const std::vector<float> floats = { std::numeric_limits<float>::quiet_NaN(), finf, -finf, 0.0f,
    1.0f, -1.0f, FLT_MAX, -FLT_MAX, std::numeric_limits<float>::denorm_min() };
  auto asFloat = ImageOf<float>(extent, floats, 21);
  auto opacity = Ramp(-2, 2);
  auto colour = Colours(-2, 2);
  for (vtkImageData* image : { asDouble.Get(), asFloat.Get() })
    for (int f : { vtkImageObscurance::AllOrNothing, vtkImageObscurance::Linear })
    {
      Case c;
      c.Function = f;
      Check(image, c);
      c.Colour = colour;
      auto out = Check(image, c);
      c.Opacity = opacity;
      Check(image, c);
      vtkDataArray* in = image->GetPointData()->GetScalars();
      vtkDataArray* o = out->GetPointData()->GetScalars();
      for (vtkIdType i = 0; i < in->GetNumberOfTuples(); ++i)
      {
        if (std::isnan(in->GetTuple1(i)) || in->GetTuple1(i) == inf)
        {
          REQUIRE(o->GetTuple1(i) == 1.0); // nothing is denser than +Inf; NaN never occluded
        }
      }
    }
}

TEST_CASE("constant volumes give exactly 1", "[stability][valgrind]")
{
  const int extent[6] = { -3, 9, 2, 12, 0, 10 };
  const double inf = std::numeric_limits<double>::infinity();
  auto colour = Colours(0, 100);
  for (int type : { VTK_CHAR, VTK_UNSIGNED_SHORT, VTK_INT, VTK_FLOAT, VTK_DOUBLE })
    for (double value : { 0.0, 1.0, -1.0, 100.0 })
    {
      auto image = MakeImage(extent, type, [=](int, int, int, int) { return value; });
      Case c;
      c.MaxDistance = 100;
      c.Colour = colour;
      auto out = Check(image, c);
      vtkDataArray* o = out->GetPointData()->GetScalars();
      vtkDataArray* w = out->GetPointData()->GetArray("SpectralObscurance");
      for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
      {
        REQUIRE(o->GetTuple1(i) == 1.0);
        for (int k = 0; k < 3; ++k)
          REQUIRE(w->GetComponent(i, k) == 1.0); // the ambient colour
      }
    }
  for (double value : { inf, -inf, std::numeric_limits<double>::quiet_NaN(), DBL_MAX })
  {
    auto image = MakeImage(extent, VTK_DOUBLE, [=](int, int, int, int) { return value; });
    Case c;
    c.MaxDistance = 100;
    auto out = Check(image, c);
    vtkDataArray* o = out->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
      REQUIRE(o->GetTuple1(i) == 1.0);
  }
}

TEST_CASE("strictly decreasing runs along lines (the stack's worst case)", "[stability][valgrind]")
{
  // Along the line, every voxel waits for an occluder that comes only at the end: the stack
  // holds the whole line in one sweep direction and empties in one step.
  const int line[6] = { 0, 0, 0, 0, 0, 2047 };
  for (int type : { VTK_SHORT, VTK_DOUBLE })
  {
    auto decreasing =
      MakeImage(line, type, [](int, int, int z, int) { return z == 2047 ? 4000.0 : 2047.0 - z; });
    Case c;
    c.MaxDistance = 4096;
    c.Function = vtkImageObscurance::Linear;
    Check(decreasing, c);
  }
  // Decreasing along every axis and diagonal of a small cube.
  const int cube[6] = { 0, 11, 0, 10, 0, 9 };
  auto image = MakeImage(cube, VTK_INT,
    [](int x, int y, int z, int) { return static_cast<double>(1000 - (x + 12 * y + 144 * z)); });
  Case c;
  c.MaxDistance = 30;
  c.Directions = 162;
  Check(image, c);
}

TEST_CASE("1x1xN, Nx1x1, 1xNx1 and 1x1x1 volumes", "[stability]")
{
  for (auto extent : { std::array<int, 6>{ 0, 0, 0, 0, 0, 63 },
         std::array<int, 6>{ 0, 63, 0, 0, 0, 0 }, std::array<int, 6>{ 5, 5, -40, 23, 7, 7 },
         std::array<int, 6>{ 0, 0, 0, 0, 0, 0 }, std::array<int, 6>{ 0, 1, 0, 0, 0, 0 } })
  {
    auto image = MakeImage(extent.data(), VTK_FLOAT, ObscuranceTest::RandomLevels(9, 5));
    auto colour = Colours(0, 4);
    for (int directions : { 12, 42, 2562 })
    {
      Case c;
      c.Directions = directions;
      c.MaxDistance = 20;
      c.Colour = colour;
      Check(image, c);
    }
  }
}

TEST_CASE("exponential rho at d much smaller and much larger than dmax", "[stability]")
{
  const int extent[6] = { 0, 7, 0, 7, 0, 7 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(12, 3));
  // d << dmax: rho = 1 - exp(-d / dmax) ~ d / dmax, down to 1e-12; must not round to a
  // negative value or lose the ordering against AllOrNothing.
  for (double dmax : { 1e3, 1e6, 1e12 })
  {
    Case c;
    c.MaxDistance = dmax;
    c.Function = vtkImageObscurance::Exponential;
    auto exponential = Check(image, c);
    c.Function = vtkImageObscurance::AllOrNothing;
    auto allOrNothing = Check(image, c);
    vtkDataArray* e = exponential->GetPointData()->GetScalars();
    vtkDataArray* a = allOrNothing->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < e->GetNumberOfTuples(); ++i)
    {
      REQUIRE(e->GetTuple1(i) >= a->GetTuple1(i));
      REQUIRE(e->GetTuple1(i) - a->GetTuple1(i) <= 20.0 / dmax); // rho <= d / dmax
    }
  }
  // d >> dmax: occluders beyond dmax do not count, and rho(dmax) = 1 - 1/e at the edge.
  for (double dmax : { 0.999, 1.0, 1.5, 1e-3 })
  {
    Case c;
    c.MaxDistance = dmax;
    c.Function = vtkImageObscurance::Exponential;
    Check(image, c);
  }
}

TEST_CASE(
  "accumulation error with 2562 directions against double precision", "[stability][precision]")
{
  // The fixed-point accumulators (32-bit, exact and order independent) against the
  // double-precision definition, on random, ramp and phantom-like volumes, every rho,
  // obscurance and spectral obscurance.
  const int extent[6] = { 0, 8, 0, 7, 0, 6 };
  std::vector<vtkSmartPointer<vtkImageData>> images;
  images.push_back(MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(31, 4)));
  images.push_back(MakeImage(extent, VTK_FLOAT,
    [](int x, int y, int z, int) { return std::sin(0.7 * x) + std::cos(0.4 * y * z); }));
  images.push_back(MakeImage(extent, VTK_SHORT,
    [](int x, int y, int z, int)
    { return (x - 4) * (x - 4) + (y - 3) * (y - 3) + (z - 3) * (z - 3) < 9 ? 100.0 : 0.0; }));
  auto colour = Colours(0, 3);
  double worst = 0.0, worstSpectral = 0.0, squares = 0.0;
  std::size_t count = 0;
  for (const auto& image : images)
    for (int f = vtkImageObscurance::AllOrNothing; f <= vtkImageObscurance::SquareRoot; ++f)
    {
      vtkNew<vtkImageObscurance> filter;
      filter->SetInputData(image);
      filter->SetNumberOfDirections(2562);
      filter->SetMaxDistance(6);
      filter->SetDistanceFunction(f);
      filter->SetColorTransferFunction(colour);
      filter->Update();
      ObscuranceReference::Parameters p;
      p.NumberOfDirections = 2562;
      p.MaxDistance = 6;
      p.DistanceFunction = f;
      p.Colour = colour;
      const auto reference = ObscuranceReference::Compute(image, p);
      vtkDataArray* o = filter->GetOutput()->GetPointData()->GetScalars();
      vtkDataArray* w = filter->GetOutput()->GetPointData()->GetArray("SpectralObscurance");
      for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
      {
        const double e = o->GetTuple1(i) - reference.Obscurance[i];
        worst = std::max(worst, std::abs(e));
        squares += e * e;
        ++count;
        for (int k = 0; k < 3; ++k)
          worstSpectral = std::max(worstSpectral,
            std::abs(w->GetComponent(i, k) - reference.SpectralObscurance[3 * i + k]));
      }
    }
  const double rmse = std::sqrt(squares / count);
  std::cout << "2562 directions, " << count << " voxel results: obscurance max error " << worst
            << ", RMSE " << rmse << "; spectral max error " << worstSpectral << "\n";
  CHECK(worst <= 1e-6);
  CHECK(worstSpectral <= 1e-6);
  CHECK(rmse <= 1e-6);
}
