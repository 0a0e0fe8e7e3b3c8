// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkImageSaliency against the brute-force reference written from the definition, closed
// forms for linear fields, symmetry, streaming and bad input.
#include "ObscuranceTestUtilities.h"
#include "SaliencyReference.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageDataStreamer.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

using ObscuranceTest::MakeImage;

namespace
{
const char* WeightName(int w)
{
  static const char* names[] = { "Distance", "InverseDistance", "Uniform" };
  return names[w];
}

/// An image whose point array "Obscurance" (float) is value(x, y, z).
vtkSmartPointer<vtkImageData> MakeObscurance(const int extent[6],
  const std::function<double(int, int, int)>& value, const double spacing[3] = nullptr,
  const double origin[3] = nullptr, int type = VTK_FLOAT)
{
  auto image = MakeImage(
    extent, type, [&](int x, int y, int z, int) { return value(x, y, z); }, 1, spacing, origin);
  image->GetPointData()->GetScalars()->SetName("Obscurance");
  return image;
}

std::vector<double> Values(vtkImageData* image, const char* name = "Obscurance")
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  std::vector<double> v(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    v[i] = a->GetTuple1(i);
  }
  return v;
}

struct Settings
{
  int Radius = 2;
  int Weight = vtkImageSaliency::Distance;
  bool Normalize = true;
  bool Scale = true;
  bool Gradient = false;
};

vtkSmartPointer<vtkImageSaliency> MakeFilter(vtkImageData* image, const Settings& s)
{
  auto filter = vtkSmartPointer<vtkImageSaliency>::New();
  filter->SetInputData(image);
  filter->SetNeighborhoodRadius(s.Radius);
  filter->SetWeightFunction(s.Weight);
  filter->SetNormalizeGradient(s.Normalize);
  filter->SetScaleToUnitRange(s.Scale);
  filter->SetOutputGradient(s.Gradient);
  return filter;
}

/// Filter and reference on `image`; returns the largest difference relative to the maximum.
void CheckAgainstReference(vtkImageData* image, const Settings& s)
{
  auto filter = MakeFilter(image, s);
  filter->OutputGradientOn();
  filter->Update();
  vtkDataArray* saliency = filter->GetOutput()->GetPointData()->GetArray("Saliency");
  vtkDataArray* gradient = filter->GetOutput()->GetPointData()->GetArray("ObscuranceGradient");
  REQUIRE(saliency);
  REQUIRE(gradient);
  REQUIRE(saliency->GetNumberOfTuples() == image->GetNumberOfPoints());

  SaliencyReference::Parameters p;
  p.Radius = s.Radius;
  p.Weight = s.Weight;
  p.Normalize = s.Normalize;
  p.Scale = s.Scale;
  const double* sp = image->GetSpacing();
  const auto reference =
    SaliencyReference::Saliency(Values(image), image->GetExtent(), { { sp[0], sp[1], sp[2] } }, p);
  INFO("radius " << s.Radius << ", weight " << WeightName(s.Weight) << ", normalise " << s.Normalize
                 << ", scale " << s.Scale);
  REQUIRE(reference.Maximum > 0.0);
  CHECK(std::abs(filter->GetSaliencyMaximum() - reference.Maximum) <= 1e-5 * reference.Maximum);
  const double unit = s.Scale ? 1.0 : reference.Maximum;
  double worst = 0.0;
  double worstGradient = 0.0;
  for (vtkIdType i = 0; i < saliency->GetNumberOfTuples(); ++i)
  {
    worst = std::max(worst, std::abs(saliency->GetTuple1(i) - reference.Saliency[i]) / unit);
    for (int j = 0; j < 3; ++j)
    {
      worstGradient = std::max(worstGradient,
        std::abs(gradient->GetComponent(i, j) - reference.Gradient[i][j]) /
          (0.5 * reference.Maximum));
    }
  }
  CHECK(worst <= 1e-5);
  CHECK(worstGradient <= 1e-5);
}
}

TEST_CASE("saliency equals the definition: random fields, every radius, weight and mode")
{
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  auto image = MakeObscurance(extent,
    [](int x, int y, int z)
    { return std::fmod(std::sin(12.9898 * x + 78.233 * y + 37.719 * z) * 43758.5453, 1.0); });
  for (int radius : { 1, 2 })
    for (int weight : { 0, 1, 2 })
      for (bool normalize : { true, false })
        for (bool scale : { true, false })
        {
          Settings s;
          s.Radius = radius;
          s.Weight = weight;
          s.Normalize = normalize;
          s.Scale = scale;
          CheckAgainstReference(image, s);
        }
}

TEST_CASE("saliency equals the definition: anisotropic spacing, offset extent, thin volumes")
{
  const double spacing[3] = { 0.7, 1.3, 2.1 };
  const double origin[3] = { -4.0, 10.0, 2.5 };
  for (auto extent :
    { std::array<int, 6>{ { -3, 8, 5, 13, 2, 8 } }, std::array<int, 6>{ { 0, 11, 0, 9, 0, 0 } },
      std::array<int, 6>{ { 0, 0, 0, 2, 0, 13 } }, std::array<int, 6>{ { 0, 3, 0, 1, 0, 2 } } })
  {
    INFO("extent " << extent[0] << ".." << extent[1] << ", " << extent[2] << ".." << extent[3]
                   << ", " << extent[4] << ".." << extent[5]);
    auto image = MakeObscurance(
      extent.data(), [](int x, int y, int z) { return ((x * 7 + y * 13 + z * 5) % 11) / 10.0; },
      spacing, origin);
    for (int weight : { 0, 1, 2 })
    {
      Settings s;
      s.Weight = weight;
      CheckAgainstReference(image, s);
      s.Radius = 1;
      s.Normalize = false;
      CheckAgainstReference(image, s);
    }
  }
}

TEST_CASE("saliency equals the definition: every input scalar type")
{
  const int extent[6] = { 0, 6, 0, 5, 0, 7 };
  for (int type : { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_INT, VTK_DOUBLE })
  {
    INFO("type " << type);
    auto image = MakeObscurance(
      extent, [](int x, int y, int z) { return (x * x + 3 * y + z * y) % 17; }, nullptr, nullptr,
      type);
    CheckAgainstReference(image, Settings());
  }
}

TEST_CASE("saliency of a linear field: the exact gradient in the interior")
{
  const int extent[6] = { 2, 15, -3, 9, 0, 10 };
  const double spacing[3] = { 0.5, 1.25, 2.0 };
  const double origin[3] = { 3.0, -1.0, 7.5 };
  const double g[3] = { 0.03, -0.02, 0.05 }; // obscurance per world unit
  auto image = MakeObscurance(
    extent,
    [&](int x, int y, int z)
    {
      return 0.2 + g[0] * (origin[0] + x * spacing[0]) + g[1] * (origin[1] + y * spacing[1]) +
        g[2] * (origin[2] + z * spacing[2]);
    },
    spacing, origin);
  const double magnitude = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);

  for (int radius : { 1, 2 })
    for (int weight : { 0, 1, 2 })
    {
      INFO("radius " << radius << ", weight " << WeightName(weight));
      // M_jj for the chosen weights, summed here independently of the filter.
      double m[3] = { 0, 0, 0 };
      for (int dz = -radius; dz <= radius; ++dz)
        for (int dy = -radius; dy <= radius; ++dy)
          for (int dx = -radius; dx <= radius; ++dx)
          {
            const double r[3] = { dx * spacing[0], dy * spacing[1], dz * spacing[2] };
            const double d = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
            if (d == 0)
              continue;
            const double w = weight == 0 ? d : weight == 1 ? 1.0 / d : 1.0;
            for (int j = 0; j < 3; ++j)
              m[j] += w * r[j] * r[j];
          }
      double filterM[3];
      REQUIRE(vtkImageSaliency::ComputeNormalization(radius, weight, spacing, filterM));
      for (int j = 0; j < 3; ++j)
        CHECK(filterM[j] == Approx(m[j]).epsilon(1e-12));
      const double literal = 2.0 *
        std::sqrt(std::pow(m[0] * g[0], 2) + std::pow(m[1] * g[1], 2) + std::pow(m[2] * g[2], 2));

      for (bool normalize : { true, false })
      {
        INFO("normalise " << normalize);
        Settings s;
        s.Radius = radius;
        s.Weight = weight;
        s.Normalize = normalize;
        s.Scale = false;
        s.Gradient = true;
        auto filter = MakeFilter(image, s);
        filter->Update();
        vtkImageData* out = filter->GetOutput();
        vtkDataArray* saliency = out->GetPointData()->GetArray("Saliency");
        vtkDataArray* gradient = out->GetPointData()->GetArray("ObscuranceGradient");
        REQUIRE(saliency);
        REQUIRE(gradient);
        const double expected = normalize ? 2.0 * magnitude : literal;
        double worst = 0.0;
        double worstComponent = 0.0;
        double worstAngle = 0.0;
        int interior = 0;
        for (int z = extent[4] + radius; z <= extent[5] - radius; ++z)
          for (int y = extent[2] + radius; y <= extent[3] - radius; ++y)
            for (int x = extent[0] + radius; x <= extent[1] - radius; ++x, ++interior)
            {
              int ijk[3] = { x, y, z };
              const vtkIdType id = out->ComputePointId(ijk);
              worst = std::max(worst, std::abs(saliency->GetTuple1(id) - expected) / expected);
              double dot = 0, norm = 0;
              for (int j = 0; j < 3; ++j)
              {
                const double e = normalize ? g[j] : m[j] * g[j];
                worstComponent = std::max(
                  worstComponent, std::abs(gradient->GetComponent(id, j) - e) / (expected / 2));
                dot += gradient->GetComponent(id, j) * g[j];
                norm += std::pow(gradient->GetComponent(id, j), 2);
              }
              if (normalize)
              {
                worstAngle = std::max(
                  worstAngle, std::acos(std::min(1.0, dot / (std::sqrt(norm) * magnitude))));
              }
            }
        CHECK(interior > 100);
        CHECK(worst <= 1e-4);
        CHECK(worstComponent <= 1e-4);
        CHECK(worstAngle <= 1e-3);
      }
    }

  SECTION("scaled to [0, 1]: 1 in the interior, never more at the clamped border")
  {
    auto filter = MakeFilter(image, Settings());
    filter->Update();
    vtkImageData* out = filter->GetOutput();
    vtkDataArray* saliency = out->GetPointData()->GetScalars();
    REQUIRE(std::string(saliency->GetName()) == "Saliency");
    CHECK(filter->GetSaliencyMaximum() == Approx(2.0 * magnitude).epsilon(1e-4));
    vtkDataArray* scale = out->GetFieldData()->GetArray("SaliencyMaximum");
    REQUIRE(scale);
    CHECK(scale->GetTuple1(0) == filter->GetSaliencyMaximum());
    for (int z = extent[4]; z <= extent[5]; ++z)
      for (int y = extent[2]; y <= extent[3]; ++y)
        for (int x = extent[0]; x <= extent[1]; ++x)
        {
          int ijk[3] = { x, y, z };
          const double s = saliency->GetTuple1(out->ComputePointId(ijk));
          const bool inside = x >= extent[0] + 2 && x <= extent[1] - 2 && y >= extent[2] + 2 &&
            y <= extent[3] - 2 && z >= extent[4] + 2 && z <= extent[5] - 2;
          if (inside)
            REQUIRE(s == Approx(1.0).epsilon(1e-4));
          else
            REQUIRE(s <= 1.0);
        }
    CHECK(saliency->GetRange()[1] == 1.0);
  }
}

TEST_CASE("saliency of a constant field is 0 everywhere, never NaN")
{
  const int extent[6] = { 0, 7, 0, 6, 0, 5 };
  for (double value : { 0.0, 0.37, 1.0 })
    for (int weight : { 0, 1, 2 })
      for (bool scale : { true, false })
      {
        auto image = MakeObscurance(extent, [=](int, int, int) { return value; });
        Settings s;
        s.Weight = weight;
        s.Scale = scale;
        s.Gradient = true;
        auto filter = MakeFilter(image, s);
        ObscuranceTest::EventCounter events(filter);
        filter->Update();
        CHECK(events.Errors == 0);
        CHECK(events.Warnings == 0);
        vtkDataArray* saliency = filter->GetOutput()->GetPointData()->GetArray("Saliency");
        REQUIRE(saliency);
        for (vtkIdType i = 0; i < saliency->GetNumberOfTuples(); ++i)
          REQUIRE(saliency->GetTuple1(i) == 0.0);
        CHECK(filter->GetSaliencyMaximum() == 0.0);
      }
}

TEST_CASE("symmetric fields give symmetric saliency")
{
  SECTION("a radial field on a cube: mirror and axis-permutation symmetric")
  {
    const int n = 15;
    const int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
    const double c = 0.5 * (n - 1);
    auto image = MakeObscurance(extent,
      [&](int x, int y, int z)
      {
        const double r = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
        return r < 4.5 ? 1.0 : 0.5 + 0.5 * std::exp(-(r - 4.5));
      });
    for (int weight : { 0, 1, 2 })
    {
      Settings s;
      s.Weight = weight;
      auto filter = MakeFilter(image, s);
      filter->Update();
      vtkImageData* out = filter->GetOutput();
      vtkDataArray* saliency = out->GetPointData()->GetScalars();
      auto at = [&](int x, int y, int z)
      {
        int ijk[3] = { x, y, z };
        return saliency->GetTuple1(out->ComputePointId(ijk));
      };
      double worst = 0.0;
      for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
          for (int x = 0; x < n; ++x)
          {
            const double s0 = at(x, y, z);
            for (double other : { at(n - 1 - x, y, z), at(x, n - 1 - y, z), at(x, y, n - 1 - z),
                   at(y, x, z), at(z, y, x), at(x, z, y), at(y, z, x) })
              worst = std::max(worst, std::abs(s0 - other));
          }
      INFO("weight " << WeightName(weight));
      CHECK(worst <= 1e-5);
      CHECK(saliency->GetRange()[1] == 1.0);
    }
  }
  SECTION("a field mirror-symmetric in x, anisotropic spacing")
  {
    const int extent[6] = { 0, 12, 0, 9, 0, 7 };
    const double spacing[3] = { 0.8, 1.7, 2.5 };
    auto image = MakeObscurance(
      extent,
      [](int x, int y, int z)
      {
        const int m = std::min(x, 12 - x);
        return 0.1 * ((m * 5 + y * 3 + z * z) % 7);
      },
      spacing);
    auto filter = MakeFilter(image, Settings());
    filter->Update();
    vtkImageData* out = filter->GetOutput();
    vtkDataArray* saliency = out->GetPointData()->GetScalars();
    double worst = 0.0;
    for (int z = 0; z <= 7; ++z)
      for (int y = 0; y <= 9; ++y)
        for (int x = 0; x <= 12; ++x)
        {
          int a[3] = { x, y, z };
          int b[3] = { 12 - x, y, z };
          worst = std::max(worst,
            std::abs(saliency->GetTuple1(out->ComputePointId(a)) -
              saliency->GetTuple1(out->ComputePointId(b))));
        }
    CHECK(worst <= 1e-5);
  }
}

TEST_CASE("saliency: streamed pieces equal the whole volume")
{
  const int extent[6] = { 0, 20, 0, 17, 0, 15 };
  const double spacing[3] = { 1.0, 1.4, 0.9 };
  auto image = MakeObscurance(
    extent,
    [](int x, int y, int z)
    { return std::fmod(std::sin(1.9898 * x + 7.233 * y + 3.719 * z) * 437.5453, 1.0); },
    spacing);
  for (bool scale : { true, false })
  {
    INFO("ScaleToUnitRange " << scale);
    Settings s;
    s.Scale = scale;
    s.Gradient = true;
    auto whole = MakeFilter(image, s);
    whole->Update();
    vtkImageData* reference = whole->GetOutput();

    // vtkImageDataStreamer, 6 pieces.
    {
      auto piecewise = MakeFilter(image, s);
      vtkNew<vtkImageDataStreamer> streamer;
      streamer->SetInputConnection(piecewise->GetOutputPort());
      streamer->SetNumberOfStreamDivisions(6);
      streamer->Update();
      vtkDataArray* a = streamer->GetOutput()->GetPointData()->GetScalars();
      vtkDataArray* b = reference->GetPointData()->GetArray("Saliency");
      REQUIRE(a);
      REQUIRE(a->GetNumberOfTuples() == b->GetNumberOfTuples());
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
        REQUIRE(a->GetTuple1(i) == b->GetTuple1(i));
    }
    // Update extents: both arrays, and the input extent each piece asks for.
    {
      auto piecewise = MakeFilter(image, s);
      vtkIdType covered = 0;
      for (int zPiece = 0; zPiece < 2; ++zPiece)
        for (int xPiece = 0; xPiece < 3; ++xPiece)
        {
          const int piece[6] = { 7 * xPiece, 7 * xPiece + 6, 0, 17, 8 * zPiece, 8 * zPiece + 7 };
          piecewise->UpdateExtent(piece);
          vtkImageData* out = piecewise->GetOutput();
          REQUIRE(std::equal(piece, piece + 6, out->GetExtent()));
          int requested[6];
          piecewise->GetInputInformation()->Get(
            vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
          for (int j = 0; j < 3; ++j)
          {
            const int lo = scale ? extent[2 * j] : std::max(extent[2 * j], piece[2 * j] - 2);
            const int hi =
              scale ? extent[2 * j + 1] : std::min(extent[2 * j + 1], piece[2 * j + 1] + 2);
            CHECK(requested[2 * j] == lo);
            CHECK(requested[2 * j + 1] == hi);
          }
          for (int z = piece[4]; z <= piece[5]; ++z)
            for (int y = piece[2]; y <= piece[3]; ++y)
              for (int x = piece[0]; x <= piece[1]; ++x, ++covered)
              {
                int ijk[3] = { x, y, z };
                const vtkIdType i = out->ComputePointId(ijk);
                const vtkIdType j = reference->ComputePointId(ijk);
                for (const char* name : { "Saliency", "ObscuranceGradient" })
                {
                  vtkDataArray* a = out->GetPointData()->GetArray(name);
                  vtkDataArray* b = reference->GetPointData()->GetArray(name);
                  REQUIRE(a);
                  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
                    REQUIRE(a->GetComponent(i, c) == b->GetComponent(j, c));
                }
              }
        }
      CHECK(covered == image->GetNumberOfPoints());
    }
  }
}

TEST_CASE("saliency of SpectralObscurance: the luminance of the colour")
{
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  auto colour = MakeImage(
    extent, VTK_FLOAT,
    [](int x, int y, int z, int c)
    { return 0.1 * ((x * (c + 1) + y * (3 - c) + z * z * (c + 2)) % 9); },
    3);
  colour->GetPointData()->GetScalars()->SetName("SpectralObscurance");
  auto luminance = MakeObscurance(extent,
    [&](int x, int y, int z)
    {
      int ijk[3] = { x, y, z };
      const double* rgb =
        colour->GetPointData()->GetScalars()->GetTuple3(colour->ComputePointId(ijk));
      return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    });
  vtkNew<vtkImageSaliency> spectral;
  spectral->SetInputData(colour);
  spectral->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SpectralObscurance");
  spectral->Update();
  vtkNew<vtkImageSaliency> grey;
  grey->SetInputData(luminance);
  grey->Update();
  vtkDataArray* a = spectral->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = grey->GetOutput()->GetPointData()->GetScalars();
  REQUIRE(a);
  REQUIRE(b);
  CHECK(b->GetRange()[1] == 1.0);
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    REQUIRE(a->GetTuple1(i) == Approx(b->GetTuple1(i)).margin(1e-5));
}

TEST_CASE("saliency of an obscurance volume: the pipeline on a phantom")
{
  // Three walls (the paper's cube): saliency peaks where the obscurance changes.
  const int n = 24;
  const int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR,
    [](int x, int y, int z, int) { return (x < 3 || y < 3 || z < 3) ? 255.0 : 0.0; });
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(image);
  obscurance->SetNumberOfDirections(42);
  obscurance->SetMaxDistance(12);
  vtkNew<vtkImageSaliency> saliency;
  saliency->SetInputConnection(obscurance->GetOutputPort());
  saliency->Update();
  vtkImageData* out = saliency->GetOutput();
  vtkDataArray* s = out->GetPointData()->GetScalars();
  CHECK(s->GetRange()[0] >= 0.0);
  CHECK(s->GetRange()[1] == 1.0);
  auto at = [&](int x, int y, int z)
  {
    int ijk[3] = { x, y, z };
    return s->GetTuple1(out->ComputePointId(ijk));
  };
  // Deep inside a wall the obscurance is constant (1): no saliency; at the wall's surface
  // it jumps.
  CHECK(at(12, 12, 0) == 0.0);
  CHECK(at(3, 12, 12) > 10 * at(18, 18, 18));
}

TEST_CASE("saliency: single threaded equals multithreaded")
{
  const int extent[6] = { 0, 40, 0, 33, 0, 29 };
  auto image = MakeObscurance(extent,
    [](int x, int y, int z)
    { return std::fmod(std::sin(2.9898 * x + 8.233 * y + 1.719 * z) * 4375.5453, 1.0); });
  auto run = [&](int threads)
  {
    vtkSMPTools::Initialize(threads);
    auto filter = MakeFilter(image, Settings());
    filter->Update();
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(filter->GetOutput());
    return copy;
  };
  auto one = run(1);
  auto many = run(0);
  vtkSMPTools::Initialize(0);
  vtkDataArray* a = one->GetPointData()->GetScalars();
  vtkDataArray* b = many->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    REQUIRE(a->GetTuple1(i) == b->GetTuple1(i));
}

TEST_CASE("saliency: non-finite obscurance gives 0 and one warning")
{
  const int extent[6] = { 0, 11, 0, 11, 0, 11 };
  auto image = MakeObscurance(extent,
    [](int x, int y, int z)
    {
      if (x == 6 && y == 6 && z == 6)
        return std::numeric_limits<double>::quiet_NaN();
      // A NaN with its sign bit set (as inf - inf makes), alone in its rows, and an infinity.
      if (x == 2 && y == 9 && z == 2)
        return -std::numeric_limits<double>::quiet_NaN();
      if (x == 9 && y == 2 && z == 10)
        return std::numeric_limits<double>::infinity();
      return 0.05 * x + 0.01 * y * z;
    });
  vtkNew<vtkImageSaliency> filter;
  ObscuranceTest::EventCounter events(filter);
  filter->SetInputData(image);
  filter->Update();
  CHECK(events.Errors == 0);
  CHECK(events.Warnings == 1);
  CHECK(events.LastWarning.find("non-finite") != std::string::npos);
  CHECK(filter->GetNumberOfNonFiniteVoxels() > 0);
  vtkDataArray* s = filter->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    REQUIRE(std::isfinite(s->GetTuple1(i)));
  int ijk[3] = { 7, 6, 6 };
  CHECK(s->GetTuple1(filter->GetOutput()->ComputePointId(ijk)) == 0.0);
  CHECK(s->GetRange()[1] == 1.0);
}

TEST_CASE("saliency: bad input gives a clear error, no crash")
{
  const int extent[6] = { 0, 5, 0, 5, 0, 5 };
  SECTION("no obscurance array")
  {
    auto image = MakeImage(extent, VTK_FLOAT, [](int x, int, int, int) { return x; });
    vtkNew<vtkImageSaliency> filter;
    ObscuranceTest::EventCounter events(filter);
    filter->SetInputData(image);
    filter->Update();
    CHECK(events.Errors >= 1);
    CHECK(events.LastError.find("Obscurance") != std::string::npos);
    CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  }
  SECTION("wrong number of components")
  {
    for (int components : { 2, 4 })
    {
      auto image = MakeImage(
        extent, VTK_FLOAT, [](int x, int, int, int c) { return x + c; }, components);
      image->GetPointData()->GetScalars()->SetName("Obscurance");
      vtkNew<vtkImageSaliency> filter;
      ObscuranceTest::EventCounter events(filter);
      filter->SetInputData(image);
      filter->Update();
      CHECK(events.Errors >= 1);
      CHECK(events.LastError.find("components") != std::string::npos);
      CHECK(filter->GetOutput()->GetPointData()->GetArray("Saliency") == nullptr);
    }
  }
  SECTION("radius out of range")
  {
    auto image = MakeObscurance(extent, [](int x, int, int) { return 0.1 * x; });
    for (int radius : { -1, 0, 3, 100 })
    {
      vtkNew<vtkImageSaliency> filter;
      ObscuranceTest::EventCounter events(filter);
      filter->SetInputData(image);
      filter->SetNeighborhoodRadius(radius);
      filter->SetScaleToUnitRange(false);
      filter->Update();
      CHECK(events.Errors >= 1);
      CHECK(events.LastError.find("NeighborhoodRadius") != std::string::npos);
      CHECK(filter->GetOutput()->GetPointData()->GetArray("Saliency") == nullptr);
    }
    double m[3];
    const double spacing[3] = { 1, 1, 1 };
    CHECK_FALSE(vtkImageSaliency::ComputeNormalization(3, 0, spacing, m));
  }
}
