// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The phantom sources: closed-form label counts and values, streaming (pieces equal the
// whole), parameter validation, and the vessel tree's determinism, sparsity and aneurysm.
#include "ObscuranceTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageConcentricSpheresSource.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace
{
using Extent = std::array<int, 6>;

/// The uint8 "scalars" of an image (fails the test if they are missing or mistyped).
const unsigned char* Voxels(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  REQUIRE(scalars);
  REQUIRE(scalars->GetName() != nullptr);
  REQUIRE(std::string(scalars->GetName()) == "scalars");
  REQUIRE(scalars->GetDataType() == VTK_UNSIGNED_CHAR);
  REQUIRE(scalars->GetNumberOfComponents() == 1);
  REQUIRE(scalars->GetNumberOfTuples() == image->GetNumberOfPoints());
  return static_cast<vtkUnsignedCharArray*>(scalars)->GetPointer(0);
}

/// Value at global index (x, y, z).
int At(vtkImageData* image, int x, int y, int z)
{
  return static_cast<int>(image->GetScalarComponentAsDouble(x, y, z, 0));
}

/// Updates the whole volume and returns a copy of it.
vtkSmartPointer<vtkImageData> Whole(vtkAlgorithm* source)
{
  source->Modified();
  source->Update();
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(vtkImageData::SafeDownCast(source->GetOutputDataObject(0)));
  return copy;
}

/// Histogram of the values of an image.
std::map<int, vtkIdType> Count(vtkImageData* image)
{
  const unsigned char* v = Voxels(image);
  std::map<int, vtkIdType> counts;
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    ++counts[v[i]];
  }
  return counts;
}

/// Checks the pipeline information every phantom declares: N^3 at the origin, unit spacing.
void CheckInformation(vtkAlgorithm* source, int size)
{
  source->UpdateInformation();
  vtkInformation* info = source->GetOutputInformation(0);
  int whole[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  for (int j = 0; j < 3; ++j)
  {
    CHECK(whole[2 * j] == 0);
    CHECK(whole[2 * j + 1] == size - 1);
  }
  double spacing[3];
  double origin[3];
  info->Get(vtkDataObject::SPACING(), spacing);
  info->Get(vtkDataObject::ORIGIN(), origin);
  for (int j = 0; j < 3; ++j)
  {
    CHECK(spacing[j] == 1.0);
    CHECK(origin[j] == 0.0);
  }
}

/**
 * Asks the source for each extent in turn: the output must have exactly that extent (only
 * the piece was generated) and equal the whole volume on it.
 */
void CheckPiecesMatchWhole(vtkAlgorithm* source, const std::vector<Extent>& pieces)
{
  const auto whole = Whole(source);
  for (const Extent& e : pieces)
  {
    INFO(
      "piece " << e[0] << " " << e[1] << " " << e[2] << " " << e[3] << " " << e[4] << " " << e[5]);
    source->Modified(); // otherwise the executive serves the piece from the whole volume
    source->UpdateExtent(e.data());
    vtkImageData* piece = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
    REQUIRE(piece);
    const int* got = piece->GetExtent();
    REQUIRE(Extent{ got[0], got[1], got[2], got[3], got[4], got[5] } == e);
    const unsigned char* v = Voxels(piece);
    vtkIdType i = 0;
    vtkIdType mismatches = 0;
    for (int z = e[4]; z <= e[5]; ++z)
      for (int y = e[2]; y <= e[3]; ++y)
        for (int x = e[0]; x <= e[1]; ++x, ++i)
          mismatches += (v[i] != At(whole, x, y, z)) ? 1 : 0;
    CHECK(mismatches == 0);
  }
}

/// Fraction of voxels brighter than `threshold`.
double BrightFraction(vtkImageData* image, int threshold)
{
  const unsigned char* v = Voxels(image);
  const vtkIdType n = image->GetNumberOfPoints();
  vtkIdType bright = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    bright += v[i] > threshold ? 1 : 0;
  }
  return static_cast<double>(bright) / static_cast<double>(n);
}
} // namespace

//==============================================================================
TEST_CASE("Cube phantom: label counts follow the closed form", "[phantoms][cube]")
{
  // (size, requested thickness, thickness expected): 0 is automatic, max(1, N / 16).
  const int cases[][3] = { { 16, 0, 1 }, { 20, 3, 3 }, { 32, 0, 2 }, { 40, 0, 2 }, { 5, 7, 5 },
    { 2, 1, 1 } };
  for (const auto& c : cases)
  {
    const vtkIdType n = c[0];
    const vtkIdType t = c[2];
    INFO("N " << n << ", WallThickness " << c[1]);
    vtkNew<vtkImageCubePhantomSource> cube;
    cube->SetSize(c[0]);
    cube->SetWallThickness(c[1]);
    CHECK(cube->GetEffectiveWallThickness() == t);
    cube->Update();
    const auto counts = Count(cube->GetOutput());
    auto count = [&](int label)
    {
      const auto found = counts.find(label);
      return found == counts.end() ? vtkIdType(0) : found->second;
    };
    CHECK(count(vtkImageCubePhantomSource::FloorLabel) == t * n * n);
    CHECK(count(vtkImageCubePhantomSource::LeftWallLabel) == (n - t) * t * n);
    CHECK(count(vtkImageCubePhantomSource::RightWallLabel) == (n - t) * (n - t) * t);
    CHECK(count(vtkImageCubePhantomSource::EmptyLabel) == (n - t) * (n - t) * (n - t));
    CHECK(counts.size() <= 4);
  }
}

TEST_CASE("Cube phantom: labels, defaults and information", "[phantoms][cube]")
{
  CHECK(vtkImageCubePhantomSource::EmptyLabel == 0);
  CHECK(vtkImageCubePhantomSource::LeftWallLabel == 1);
  CHECK(vtkImageCubePhantomSource::RightWallLabel == 2);
  CHECK(vtkImageCubePhantomSource::FloorLabel == 3);

  vtkNew<vtkImageCubePhantomSource> cube;
  CHECK(cube->GetSize() == 128);
  CHECK(cube->GetWallThickness() == 0);
  CHECK(cube->GetEffectiveWallThickness() == 8);
  CHECK(cube->GetNumberOfInputPorts() == 0);
  cube->SetSize(1);
  CHECK(cube->GetSize() == 2);
  cube->SetSize(100000);
  CHECK(cube->GetSize() == 4096);

  cube->SetSize(32);
  cube->SetWallThickness(4);
  CheckInformation(cube, 32);
  cube->Update();
  vtkImageData* out = cube->GetOutput();
  const int floor = vtkImageCubePhantomSource::FloorLabel;
  const int left = vtkImageCubePhantomSource::LeftWallLabel;
  const int right = vtkImageCubePhantomSource::RightWallLabel;
  CHECK(At(out, 0, 0, 0) == floor);   // the corner: floor wins
  CHECK(At(out, 31, 31, 3) == floor); // far floor corner, top layer
  CHECK(At(out, 0, 0, 4) == left);    // above the floor, on the x-y edge: left wins
  CHECK(At(out, 3, 31, 31) == left);
  CHECK(At(out, 4, 0, 4) == right);
  CHECK(At(out, 31, 3, 31) == right);
  CHECK(At(out, 4, 4, 4) == 0);
  CHECK(At(out, 31, 31, 31) == 0);
  CHECK(At(out, 16, 16, 16) == 0);
}

TEST_CASE("Cube phantom: pieces equal the whole volume", "[phantoms][cube][streaming]")
{
  vtkNew<vtkImageCubePhantomSource> cube;
  cube->SetSize(24);
  cube->SetWallThickness(5);
  CheckPiecesMatchWhole(cube,
    { { 0, 23, 0, 23, 0, 11 }, { 0, 23, 0, 23, 12, 23 }, { 3, 7, 2, 9, 4, 6 },
      { 5, 5, 0, 23, 0, 23 }, { 0, 4, 0, 4, 0, 4 }, { 10, 23, 4, 4, 23, 23 } });
}

//==============================================================================
TEST_CASE("Concentric spheres: densities by radius", "[phantoms][spheres]")
{
  vtkNew<vtkImageConcentricSpheresSource> spheres;
  CHECK(spheres->GetSize() == 64);
  CHECK(spheres->GetNumberOfInputPorts() == 0);
  const double* radii = spheres->GetRadii();
  CHECK(radii[0] == 0.9);
  CHECK(radii[1] == 0.6);
  CHECK(radii[2] == 0.3);
  const int* densities = spheres->GetDensities();
  CHECK(densities[0] == 64);
  CHECK(densities[1] == 128);
  CHECK(densities[2] == 255);
  CHECK(spheres->HasValidParameters());

  SECTION("even size: the centre lies between voxels")
  {
    CheckInformation(spheres, 64);
    spheres->Update();
    vtkImageData* out = spheres->GetOutput();
    CHECK(At(out, 31, 31, 31) == 255);
    CHECK(At(out, 32, 32, 32) == 255);
    CHECK(At(out, 0, 0, 0) == 0);
    CHECK(At(out, 63, 63, 63) == 0);
  }

  SECTION("odd size: exact radii")
  {
    // Centre 32, half-size 32: the spheres have radii 28.8, 19.2 and 9.6 voxels.
    spheres->SetSize(65);
    spheres->Update();
    vtkImageData* out = spheres->GetOutput();
    CHECK(At(out, 32, 32, 32) == 255);
    CHECK(At(out, 41, 32, 32) == 255); // r = 9
    CHECK(At(out, 42, 32, 32) == 128); // r = 10
    CHECK(At(out, 32, 32 - 15, 32) == 128);
    CHECK(At(out, 32, 32, 32 + 19) == 128); // r = 19
    CHECK(At(out, 32, 32, 32 + 20) == 64);  // r = 20
    CHECK(At(out, 32 + 25, 32, 32) == 64);
    CHECK(At(out, 32, 32, 32 - 28) == 64);           // r = 28
    CHECK(At(out, 32, 32, 32 - 29) == 0);            // r = 29
    CHECK(At(out, 32 + 12, 32 + 12, 32 + 12) == 64); // r = 20.8 on the diagonal
    CHECK(At(out, 32 + 17, 32 + 17, 32 + 17) == 0);  // r = 29.4
    CHECK(At(out, 0, 32, 32) == 0);

    // Shell volumes match the spheres' (4/3) pi r^3 differences within 2%.
    const auto counts = Count(out);
    const double pi = 3.14159265358979323846;
    auto ball = [pi](double r) { return 4.0 / 3.0 * pi * r * r * r; };
    CHECK(counts.at(255) == Approx(ball(9.6)).epsilon(0.02));
    CHECK(counts.at(128) == Approx(ball(19.2) - ball(9.6)).epsilon(0.02));
    CHECK(counts.at(64) == Approx(ball(28.8) - ball(19.2)).epsilon(0.02));
  }

  SECTION("custom parameters")
  {
    spheres->SetSize(41); // centre 20, half-size 20
    spheres->SetRadii(1.0, 0.5, 0.1);
    spheres->SetDensities(10, 20, 30);
    spheres->Update();
    vtkImageData* out = spheres->GetOutput();
    CHECK(At(out, 20, 20, 20) == 30);
    CHECK(At(out, 20, 20, 22) == 30); // r = 2 = 0.1 h
    CHECK(At(out, 20, 20, 23) == 20);
    CHECK(At(out, 30, 20, 20) == 20); // r = 10 = 0.5 h
    CHECK(At(out, 31, 20, 20) == 10);
    CHECK(At(out, 40, 20, 20) == 10); // r = 20 = h: the outer sphere touches the faces
    CHECK(At(out, 40, 40, 20) == 0);
  }
}

TEST_CASE("Concentric spheres: density never increases outwards", "[phantoms][spheres]")
{
  vtkNew<vtkImageConcentricSpheresSource> spheres;
  spheres->SetSize(33);
  spheres->Update();
  vtkImageData* out = spheres->GetOutput();
  const unsigned char* v = Voxels(out);
  const double c = 16.0;
  std::vector<std::pair<double, int>> samples;
  vtkIdType i = 0;
  for (int z = 0; z < 33; ++z)
    for (int y = 0; y < 33; ++y)
      for (int x = 0; x < 33; ++x, ++i)
        samples.emplace_back((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c), v[i]);
  std::sort(samples.begin(), samples.end(),
    [](const std::pair<double, int>& a, const std::pair<double, int>& b)
    { return a.first < b.first; });
  int increases = 0;
  for (std::size_t k = 1; k < samples.size(); ++k)
  {
    increases += samples[k].second > samples[k - 1].second ? 1 : 0;
  }
  CHECK(increases == 0);
  CHECK(samples.front().second == 255);
  CHECK(samples.back().second == 0);
}

TEST_CASE("Concentric spheres: pieces equal the whole volume", "[phantoms][spheres][streaming]")
{
  vtkNew<vtkImageConcentricSpheresSource> spheres;
  spheres->SetSize(30);
  CheckPiecesMatchWhole(spheres,
    { { 0, 29, 0, 29, 0, 14 }, { 0, 29, 0, 29, 15, 29 }, { 7, 21, 3, 16, 10, 12 },
      { 15, 15, 15, 15, 0, 29 } });
}

TEST_CASE("Concentric spheres: bad parameters give an error, not a crash", "[phantoms][spheres]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Bad
  {
    double Radii[3];
    int Densities[3];
    const char* Words;
  };
  const Bad cases[] = {
    { { 0.3, 0.6, 0.9 }, { 64, 128, 255 }, "Radii" },  // increasing radii
    { { 0.9, 0.9, 0.3 }, { 64, 128, 255 }, "Radii" },  // equal radii
    { { 1.2, 0.6, 0.3 }, { 64, 128, 255 }, "Radii" },  // beyond the half-size
    { { 0.9, 0.6, 0.0 }, { 64, 128, 255 }, "Radii" },  // empty inner sphere
    { { 0.9, 0.6, -0.1 }, { 64, 128, 255 }, "Radii" }, // negative radius
    { { nan, 0.6, 0.3 }, { 64, 128, 255 }, "Radii" },
    { { 0.9, 0.6, 0.3 }, { 255, 128, 64 }, "Densities" }, // decreasing densities
    { { 0.9, 0.6, 0.3 }, { 64, 64, 255 }, "Densities" },  // equal densities
    { { 0.9, 0.6, 0.3 }, { 64, 128, 300 }, "Densities" }, // beyond uint8
    { { 0.9, 0.6, 0.3 }, { -1, 128, 255 }, "Densities" },
  };
  for (const Bad& bad : cases)
  {
    INFO("radii " << bad.Radii[0] << " " << bad.Radii[1] << " " << bad.Radii[2] << ", densities "
                  << bad.Densities[0] << " " << bad.Densities[1] << " " << bad.Densities[2]);
    vtkNew<vtkImageConcentricSpheresSource> spheres;
    ObscuranceTest::EventCounter events(spheres);
    ObscuranceTest::EventCounter executive(spheres->GetExecutive()); // "request failed"
    spheres->SetSize(16);
    spheres->SetRadii(bad.Radii[0], bad.Radii[1], bad.Radii[2]);
    spheres->SetDensities(bad.Densities[0], bad.Densities[1], bad.Densities[2]);
    CHECK_FALSE(spheres->HasValidParameters());
    spheres->Update();
    CHECK(events.Errors >= 1);
    CHECK(events.LastError.find(bad.Words) != std::string::npos);
    CHECK(spheres->GetOutput()->GetNumberOfPoints() == 0);
    CHECK(spheres->GetOutput()->GetPointData()->GetScalars() == nullptr);

    // Fixing the parameters recovers.
    spheres->SetRadii(0.9, 0.6, 0.3);
    spheres->SetDensities(64, 128, 255);
    const int errors = events.Errors;
    spheres->Update();
    CHECK(events.Errors == errors);
    REQUIRE(spheres->GetOutput()->GetNumberOfPoints() == 16 * 16 * 16);
    CHECK(At(spheres->GetOutput(), 8, 8, 8) == 255);
  }
}

//==============================================================================
TEST_CASE("Vessel tree: defaults and information", "[phantoms][vessels]")
{
  vtkNew<vtkImageVesselTreeSource> vessels;
  CHECK(vessels->GetSize() == 256);
  CHECK(vessels->GetSeed() == 1);
  CHECK(vessels->GetNumberOfGenerations() == 5);
  CHECK(vessels->GetVesselIntensity() == 220);
  CHECK(vessels->GetBackgroundNoise() == 0);
  CHECK(vessels->GetAneurysm());
  CHECK(vessels->GetNumberOfInputPorts() == 0);
  CHECK(vessels->GetNumberOfVessels() == 63);
  vessels->SetSize(4);
  CHECK(vessels->GetSize() == 16);
  vessels->SetSize(100000);
  CHECK(vessels->GetSize() == 2048);
  vessels->SetNumberOfGenerations(2);
  CHECK(vessels->GetNumberOfVessels() == 7);
  vessels->SetSize(48);
  CheckInformation(vessels, 48);
}

TEST_CASE("Vessel tree: deterministic, and seeded", "[phantoms][vessels]")
{
  auto make = [](int seed)
  {
    vtkNew<vtkImageVesselTreeSource> vessels;
    vessels->SetSize(64);
    vessels->SetSeed(seed);
    return Whole(vessels);
  };
  const auto a = make(1);
  const auto b = make(1);
  const auto c = make(2);
  const vtkIdType n = a->GetNumberOfPoints();
  REQUIRE(n == 64 * 64 * 64);
  CHECK(std::memcmp(Voxels(a), Voxels(b), n) == 0);
  const unsigned char* va = Voxels(a);
  const unsigned char* vc = Voxels(c);
  vtkIdType differ = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    differ += va[i] != vc[i] ? 1 : 0;
  }
  CHECK(differ > n / 200);

  vtkNew<vtkImageVesselTreeSource> one;
  vtkNew<vtkImageVesselTreeSource> two;
  two->SetSeed(2);
  double c1[3];
  double c2[3];
  one->GetAneurysmCenter(c1);
  two->GetAneurysmCenter(c2);
  CHECK((c1[0] != c2[0] || c1[1] != c2[1] || c1[2] != c2[2]));
}

TEST_CASE("Vessel tree: pieces equal the whole volume", "[phantoms][vessels][streaming]")
{
  vtkNew<vtkImageVesselTreeSource> vessels;
  vessels->SetSize(48);
  vessels->SetSeed(3);
  const std::vector<Extent> pieces = { { 0, 47, 0, 47, 0, 23 }, { 0, 47, 0, 47, 24, 47 },
    { 5, 30, 11, 40, 7, 33 }, { 0, 47, 20, 20, 0, 47 }, { 47, 47, 0, 47, 0, 47 } };
  SECTION("plain background")
  {
    CheckPiecesMatchWhole(vessels, pieces);
  }
  SECTION("noisy background")
  {
    vessels->SetBackgroundNoise(8);
    CheckPiecesMatchWhole(vessels, pieces);
  }
}

TEST_CASE("Vessel tree: sparse, bright vessels on a dark background", "[phantoms][vessels]")
{
  vtkNew<vtkImageVesselTreeSource> vessels; // the default 256^3: generating it is fast
  const auto image = Whole(vessels);
  const double bright = BrightFraction(image, 20);
  INFO("bright fraction " << bright);
  CHECK(bright < 0.03);
  CHECK(bright > 0.002); // there is a tree at all
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  CHECK(range[0] == 0);
  CHECK(range[1] == 220);
  const auto counts = Count(image);
  // Most voxels are exactly background, and the wall ramp gives intermediate values.
  CHECK(counts.at(0) > image->GetNumberOfPoints() * 9 / 10);
  vtkIdType ramp = 0;
  for (const auto& entry : counts)
  {
    ramp += (entry.first > 20 && entry.first < 200) ? entry.second : 0;
  }
  CHECK(ramp > 0);

  SECTION("noise stays in [0, BackgroundNoise] off the vessels")
  {
    vessels->SetBackgroundNoise(10);
    vessels->SetVesselIntensity(200);
    const auto noisy = Whole(vessels);
    noisy->GetPointData()->GetScalars()->GetRange(range);
    CHECK(range[0] == 0);
    CHECK(range[1] == 200);
    const unsigned char* plain = Voxels(image);
    const unsigned char* v = Voxels(noisy);
    vtkIdType nonZero = 0;
    vtkIdType tooBright = 0;
    for (vtkIdType i = 0; i < noisy->GetNumberOfPoints(); ++i)
    {
      if (plain[i] == 0)
      {
        nonZero += v[i] > 0 ? 1 : 0;
        tooBright += v[i] > 10 ? 1 : 0;
      }
    }
    CHECK(tooBright == 0);
    CHECK(nonZero > noisy->GetNumberOfPoints() / 2);
  }
}

TEST_CASE("Vessel tree: the aneurysm bulges out of its vessel", "[phantoms][vessels]")
{
  for (int seed : { 1, 2, 5 })
  {
    INFO("seed " << seed);
    vtkNew<vtkImageVesselTreeSource> vessels;
    vessels->SetSize(128);
    vessels->SetSeed(seed);
    double centre[3];
    vessels->GetAneurysmCenter(centre);
    const double radius = vessels->GetAneurysmRadius();
    const double vessel = vessels->GetAneurysmVesselRadius();
    CHECK(radius > 2.0 * vessel);
    CHECK(vessel > 0.5);
    for (int j = 0; j < 3; ++j)
    {
      CHECK(centre[j] - radius >= 0.0);
      CHECK(centre[j] + radius <= 127.0);
    }

    // Voxels well inside the sphere: all lumen with the aneurysm; without it only the
    // vessel it sits on crosses the sphere, so many are dark but not all.
    auto inside = [&](vtkImageData* image, int threshold)
    {
      vtkIdType total = 0;
      vtkIdType above = 0;
      const double r = radius - 1.0;
      for (int z = static_cast<int>(std::ceil(centre[2] - r)); z <= centre[2] + r; ++z)
        for (int y = static_cast<int>(std::ceil(centre[1] - r)); y <= centre[1] + r; ++y)
          for (int x = static_cast<int>(std::ceil(centre[0] - r)); x <= centre[0] + r; ++x)
          {
            const double dx = x - centre[0];
            const double dy = y - centre[1];
            const double dz = z - centre[2];
            if (dx * dx + dy * dy + dz * dz <= r * r)
            {
              ++total;
              above += At(image, x, y, z) > threshold ? 1 : 0;
            }
          }
      REQUIRE(total > 0);
      return static_cast<double>(above) / static_cast<double>(total);
    };
    const auto with = Whole(vessels);
    CHECK(inside(with, 200) == 1.0);
    vessels->AneurysmOff();
    const auto without = Whole(vessels);
    const double vesselShare = inside(without, 20);
    INFO("share of the sphere lit by the vessel alone " << vesselShare);
    CHECK(vesselShare > 0.02); // it sits on a vessel
    CHECK(vesselShare < 0.7);  // and is much wider than it
  }
}
