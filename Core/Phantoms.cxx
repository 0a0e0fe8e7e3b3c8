// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/Phantoms.h"

#include "obscurance/Parallel.h"
#include "obscurance/Vector3.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

// Moved from the phantom sources (Filters/vtkImage*Source.cxx), which now call these.

namespace obscurance
{
//------------------------------------------------------------------------------
int CubeWallThickness(int size, int wallThickness)
{
  const int automatic = std::max(1, size / 16);
  return std::min(size, wallThickness > 0 ? wallThickness : automatic);
}

//------------------------------------------------------------------------------
void FillCubePhantom(int size, int wallThickness, const int extent[6], std::uint8_t* out)
{
  const int t = CubeWallThickness(size, wallThickness);
  const int* e = extent;
  const Index rowStride = e[1] - e[0] + 1;
  const Index sliceStride = rowStride * (e[3] - e[2] + 1);
  const int width = e[1] - e[0] + 1;
  // Labels depend on the global index only, so every piece matches the whole volume.
  ParallelFor(e[4], e[5] + 1,
    [&](Index zBegin, Index zEnd)
    {
      for (int z = static_cast<int>(zBegin); z < zEnd; ++z)
      {
        for (int y = e[2]; y <= e[3]; ++y)
        {
          std::uint8_t* row = out + (z - e[4]) * sliceStride + (y - e[2]) * rowStride;
          if (z < t)
          {
            std::memset(row, FloorLabel, width);
            continue;
          }
          // x < t is the left wall whatever y is; beyond it the row is right wall or empty.
          const std::uint8_t rest = y < t ? RightWallLabel : EmptyLabel;
          const int split = std::min(std::max(t, e[0]), e[1] + 1); // first x that is not wall
          std::memset(row, LeftWallLabel, split - e[0]);
          std::memset(row + (split - e[0]), rest, e[1] + 1 - split);
        }
      }
    });
}

//------------------------------------------------------------------------------
std::string ConcentricSpheresProblem(const double radii[3], const int densities[3])
{
  std::ostringstream problem;
  // Written as negations so that NaN radii fail too.
  if (!(radii[0] <= 1.0 && radii[0] > radii[1] && radii[1] > radii[2] && radii[2] > 0.0))
  {
    problem << "Radii must be strictly decreasing and in (0, 1], got (" << radii[0] << ", "
            << radii[1] << ", " << radii[2] << ")";
  }
  else if (!(densities[0] >= 0 && densities[0] < densities[1] && densities[1] < densities[2] &&
             densities[2] <= 255))
  {
    problem << "Densities must be strictly increasing and in [0, 255], got (" << densities[0]
            << ", " << densities[1] << ", " << densities[2] << ")";
  }
  return problem.str();
}

//------------------------------------------------------------------------------
void FillConcentricSpheres(
  int size, const double radii[3], const int densities[3], const int extent[6], std::uint8_t* out)
{
  // Squared distances in doubles are exact for these grids, so the shells do not depend on
  // the piece nor on the thread.
  const double centre = 0.5 * (size - 1);
  double limit[3];
  std::uint8_t value[3];
  for (int s = 0; s < 3; ++s)
  {
    limit[s] = radii[s] * centre * radii[s] * centre;
    value[s] = static_cast<std::uint8_t>(densities[s]);
  }
  const int* e = extent;
  const Index rowStride = e[1] - e[0] + 1;
  const Index sliceStride = rowStride * (e[3] - e[2] + 1);
  ParallelFor(e[4], e[5] + 1,
    [&](Index zBegin, Index zEnd)
    {
      for (int z = static_cast<int>(zBegin); z < zEnd; ++z)
      {
        const double dz = z - centre;
        for (int y = e[2]; y <= e[3]; ++y)
        {
          const double dy = y - centre;
          std::uint8_t* row = out + (z - e[4]) * sliceStride + (y - e[2]) * rowStride;
          for (int x = e[0]; x <= e[1]; ++x)
          {
            const double dx = x - centre;
            const double r2 = dx * dx + dy * dy + dz * dz;
            std::uint8_t v = 0;
            if (r2 <= limit[2])
            {
              v = value[2];
            }
            else if (r2 <= limit[1])
            {
              v = value[1];
            }
            else if (r2 <= limit[0])
            {
              v = value[0];
            }
            row[x - e[0]] = v;
          }
        }
      }
    });
}

namespace
{
using dvec3 = Vector3;

constexpr double Pi = 3.14159265358979323846;
constexpr double Degree = Pi / 180.0;
/// Width of the wall's intensity ramp, in voxels (centred on the wall).
constexpr double WallRamp = 1.5;
/// Straight pieces per Bezier vessel: enough for a 25 degree bend to look round.
constexpr int TubesPerVessel = 8;

/// SplitMix64: tiny, good enough for geometry, and identical on every platform.
class Random
{
public:
  explicit Random(std::uint64_t seed)
    : State(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull)
  {
  }
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi)
  {
    return lo + (hi - lo) * static_cast<double>(this->Next() >> 11) * 0x1.0p-53;
  }

private:
  std::uint64_t State;
};

/// Background noise of one voxel: a hash of its global index, in [0, amplitude].
unsigned char Noise(int x, int y, int z, int seed, int amplitude)
{
  std::uint64_t h = static_cast<std::uint32_t>(x);
  h = h * 0x100000001B3ull ^ static_cast<std::uint32_t>(y);
  h = h * 0x100000001B3ull ^ static_cast<std::uint32_t>(z);
  h = h * 0x100000001B3ull ^ static_cast<std::uint32_t>(seed);
  h = (h ^ (h >> 33)) * 0xFF51AFD7ED558CCDull;
  h = (h ^ (h >> 33)) * 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return static_cast<unsigned char>(h % static_cast<std::uint64_t>(amplitude + 1));
}

/// Rodrigues rotation of v about the unit axis k.
dvec3 Rotate(const dvec3& v, const dvec3& k, double angle)
{
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return v * c + Cross(k, v) * s + k * (Dot(k, v) * (1.0 - c));
}

/// A unit vector perpendicular to the unit vector d, at angle phi around it.
dvec3 Perpendicular(const dvec3& d, double phi)
{
  const dvec3 helper = std::abs(d.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  const dvec3 u = Normalize(Cross(d, helper));
  const dvec3 v = Cross(d, u);
  return u * std::cos(phi) + v * std::sin(phi);
}

/// A straight, linearly tapered tube with round ends ("round cone").
struct Tube
{
  dvec3 A, B;
  double RadiusA, RadiusB;
  dvec3 AB;
  double InverseLength2;
  double Reach2; // squared distance to the axis beyond which the ramp is surely 0
  int Box[6];    // voxel bounding box of everything the piece can brighten

  Tube(const dvec3& a, const dvec3& b, double ra, double rb)
    : A(a)
    , B(b)
    , RadiusA(ra)
    , RadiusB(rb)
    , AB(b - a)
  {
    const double length2 = Dot(this->AB, this->AB);
    this->InverseLength2 = length2 > 0.0 ? 1.0 / length2 : 0.0;
    const double reach = std::max(ra, rb) + 0.5 * WallRamp;
    this->Reach2 = reach * reach;
    for (int j = 0; j < 3; ++j)
    {
      this->Box[2 * j] = static_cast<int>(std::floor(std::min(a[j], b[j]) - reach));
      this->Box[2 * j + 1] = static_cast<int>(std::ceil(std::max(a[j], b[j]) + reach));
    }
  }

  /// Signed distance to the wall (negative inside), or a large value when surely outside.
  double Distance(const dvec3& p) const
  {
    const dvec3 ap = p - this->A;
    const double t = std::min(1.0, std::max(0.0, Dot(ap, this->AB) * this->InverseLength2));
    const dvec3 offset = ap - this->AB * t;
    const double d2 = Dot(offset, offset);
    if (d2 >= this->Reach2)
    {
      return WallRamp;
    }
    return std::sqrt(d2) - (this->RadiusA + t * (this->RadiusB - this->RadiusA));
  }
};

/// Intensity factor for a signed wall distance: 1 in the lumen, 0 outside, smooth between.
double WallProfile(double distance)
{
  const double s = std::min(1.0, std::max(0.0, 0.5 - distance / WallRamp));
  return s * s * (3.0 - 2.0 * s);
}

/// A vessel as the tree grower leaves it, before it is cut into pieces.
struct Vessel
{
  dvec3 Control[4]; // cubic Bezier
  double RadiusStart, RadiusEnd;
  int Generation;

  dvec3 At(double t) const
  {
    const double u = 1.0 - t;
    return this->Control[0] * (u * u * u) + this->Control[1] * (3.0 * u * u * t) +
      this->Control[2] * (3.0 * u * t * t) + this->Control[3] * (t * t * t);
  }
  dvec3 TangentAt(double t) const
  {
    const double u = 1.0 - t;
    const dvec3 d = (this->Control[1] - this->Control[0]) * (3.0 * u * u) +
      (this->Control[2] - this->Control[1]) * (6.0 * u * t) +
      (this->Control[3] - this->Control[2]) * (3.0 * t * t);
    return Normalize(d);
  }
};

/// Grows the tree depth-first, so the random draws happen in a fixed order.
class TreeGrower
{
public:
  TreeGrower(int size, int seed, int generations)
    : Size(size)
    , Generations(generations)
    , Rng(static_cast<std::uint64_t>(static_cast<std::uint32_t>(seed)))
  {
  }

  std::vector<Vessel> Grow()
  {
    const double n = this->Size;
    // One draw per statement: the order of evaluation of function arguments is unspecified.
    const double x = n * this->Rng.Uniform(0.45, 0.55);
    const double y = n * this->Rng.Uniform(0.4, 0.5);
    const dvec3 start(x, y, -0.02 * n);
    const double tilt = this->Rng.Uniform(0.0, 12.0) * Degree;
    const dvec3 direction =
      Rotate(dvec3(0, 0, 1), Perpendicular(dvec3(0, 0, 1), this->Rng.Uniform(0, 2 * Pi)), tilt);
    this->GrowVessel(start, direction, 0.3 * n, 0.03 * n, 0, this->Rng.Uniform(0, 2 * Pi));
    return this->Vessels;
  }

  Random& GetRandom() { return this->Rng; }

private:
  /// Whether p lies in the central part of the volume the tree should stay in.
  bool Inside(const dvec3& p) const
  {
    const double margin = 0.06 * this->Size;
    for (int j = 0; j < 3; ++j)
    {
      if (p[j] < margin || p[j] > this->Size - 1 - margin)
      {
        return false;
      }
    }
    return true;
  }

  void GrowVessel(const dvec3& start, const dvec3& direction, double length, double radius,
    int generation, double plane)
  {
    // A gentle bend about a random axis; if the vessel would leave the volume, its end
    // direction is pulled towards the centre until it stays in.
    const double bend = this->Rng.Uniform(10.0, 25.0) * Degree;
    const dvec3 bendAxis = Perpendicular(direction, this->Rng.Uniform(0, 2 * Pi));
    dvec3 endDirection = Rotate(direction, bendAxis, bend);
    const dvec3 centre(0.5 * (this->Size - 1));
    dvec3 end = start + Normalize(direction + endDirection) * length;
    for (int attempt = 0; attempt < 8 && generation > 0 && !this->Inside(end); ++attempt)
    {
      endDirection = Normalize(endDirection + 0.5 * Normalize(centre - start));
      end = start + Normalize(direction + endDirection) * length;
    }

    Vessel vessel;
    vessel.Control[0] = start;
    vessel.Control[1] = start + direction * (length / 3.0);
    vessel.Control[2] = end - endDirection * (length / 3.0);
    vessel.Control[3] = end;
    vessel.RadiusStart = radius;
    vessel.RadiusEnd = 0.92 * radius;
    vessel.Generation = generation;
    this->Vessels.push_back(vessel);
    if (generation >= this->Generations)
    {
      return;
    }

    // Murray's law with an asymmetric split; the larger child keeps closer to the parent's
    // course.  Successive bifurcation planes turn by about 90 degrees, as in real trees.
    const double parent = vessel.RadiusEnd;
    const double share = this->Rng.Uniform(0.78, 0.88);
    const double large = parent * share;
    const double small = parent * std::cbrt(1.0 - share * share * share);
    const double angleLarge = this->Rng.Uniform(15.0, 30.0) * Degree;
    const double angleSmall = this->Rng.Uniform(35.0, 55.0) * Degree;
    const double lengthLarge = length * this->Rng.Uniform(0.7, 0.85);
    const double lengthSmall = length * this->Rng.Uniform(0.6, 0.8);
    const double nextPlane = plane + (90.0 + this->Rng.Uniform(-30.0, 30.0)) * Degree;
    const dvec3 tangent = vessel.TangentAt(1.0);
    const dvec3 axis = Perpendicular(tangent, plane);
    // A floor on the radius keeps the finest vessels visible at small sizes.
    const double minimumRadius = 0.5;
    this->GrowVessel(end, Normalize(Rotate(tangent, axis, angleLarge)), lengthLarge,
      std::max(minimumRadius, large), generation + 1, nextPlane);
    this->GrowVessel(end, Normalize(Rotate(tangent, axis, -angleSmall)), lengthSmall,
      std::max(minimumRadius, small), generation + 1, nextPlane + 0.5 * Pi);
  }

  int Size;
  int Generations;
  Random Rng;
  std::vector<Vessel> Vessels;
};
} // namespace

/// The tree cut into pieces, and the aneurysm, for one (Size, Seed, NumberOfGenerations).
class VesselTree::Geometry
{
public:
  bool Built = false;
  int Size = 0;
  int Seed = 0;
  int Generations = -1;
  int NumberOfVessels = 0;
  std::vector<Tube> Tubes;
  dvec3 AneurysmCenter{ 0.0, 0.0, 0.0 };
  double AneurysmRadius = 0.0;
  double AneurysmVesselRadius = 0.0;
  int AneurysmBox[6] = { 0, -1, 0, -1, 0, -1 };

  void Build(int size, int seed, int generations)
  {
    TreeGrower grower(size, seed, generations);
    const std::vector<Vessel> vessels = grower.Grow();
    this->NumberOfVessels = static_cast<int>(vessels.size());
    this->Tubes.clear();
    for (const Vessel& vessel : vessels)
    {
      for (int k = 0; k < TubesPerVessel; ++k)
      {
        const double t0 = static_cast<double>(k) / TubesPerVessel;
        const double t1 = static_cast<double>(k + 1) / TubesPerVessel;
        const double dr = vessel.RadiusEnd - vessel.RadiusStart;
        this->Tubes.emplace_back(
          vessel.At(t0), vessel.At(t1), vessel.RadiusStart + t0 * dr, vessel.RadiusStart + t1 * dr);
      }
    }
    this->PlaceAneurysm(vessels, grower.GetRandom(), size, generations);
    this->Size = size;
    this->Seed = seed;
    this->Generations = generations;
    this->Built = true;
  }

private:
  /// Puts the aneurysm halfway along a mid-generation vessel, preferring one where it fits
  /// inside the volume; the candidates are tried from a random one on.
  void PlaceAneurysm(const std::vector<Vessel>& vessels, Random& rng, int size, int generations)
  {
    const int generation = generations > 0 ? std::max(1, generations / 2) : 0;
    std::vector<const Vessel*> candidates;
    for (const Vessel& vessel : vessels)
    {
      if (vessel.Generation == generation)
      {
        candidates.push_back(&vessel);
      }
    }
    const std::size_t first = static_cast<std::size_t>(rng.Next() % candidates.size());
    const double phi = rng.Uniform(0.0, 2.0 * Pi);
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
      const Vessel& vessel = *candidates[(first + i) % candidates.size()];
      const double r = 0.5 * (vessel.RadiusStart + vessel.RadiusEnd);
      const double radius = std::max(2.5 * r, 2.0);
      const dvec3 side = Perpendicular(vessel.TangentAt(0.5), phi);
      const dvec3 centre = vessel.At(0.5) + side * (0.75 * radius);
      bool fits = true;
      for (int j = 0; j < 3; ++j)
      {
        fits = fits && centre[j] - radius >= 1.0 && centre[j] + radius <= size - 2.0;
      }
      if (i == 0 || fits)
      {
        this->AneurysmCenter = centre;
        this->AneurysmRadius = radius;
        this->AneurysmVesselRadius = r;
      }
      if (fits)
      {
        break;
      }
    }
    const double reach = this->AneurysmRadius + 0.5 * WallRamp;
    for (int j = 0; j < 3; ++j)
    {
      this->AneurysmBox[2 * j] = static_cast<int>(std::floor(this->AneurysmCenter[j] - reach));
      this->AneurysmBox[2 * j + 1] = static_cast<int>(std::ceil(this->AneurysmCenter[j] + reach));
    }
  }
};

//------------------------------------------------------------------------------
VesselTree::VesselTree()
  : Tree(new Geometry)
{
}

VesselTree::~VesselTree() = default;

void VesselTree::Build(int size, int seed, int generations)
{
  Geometry& in = *this->Tree;
  if (!in.Built || in.Size != size || in.Seed != seed || in.Generations != generations)
  {
    in.Build(size, seed, generations);
  }
}

int VesselTree::GetNumberOfVessels() const
{
  return this->Tree->NumberOfVessels;
}

void VesselTree::GetAneurysmCenter(double center[3]) const
{
  for (int j = 0; j < 3; ++j)
  {
    center[j] = this->Tree->AneurysmCenter[j];
  }
}

double VesselTree::GetAneurysmRadius() const
{
  return this->Tree->AneurysmRadius;
}

double VesselTree::GetAneurysmVesselRadius() const
{
  return this->Tree->AneurysmVesselRadius;
}

void VesselTree::Fill(int seed, int noise, int vesselIntensity, bool aneurysm, const int extent[6],
  std::uint8_t* out) const
{
  const Geometry& in = *this->Tree;
  const int* e = extent;
  const int width = e[1] - e[0] + 1;
  const Index rowStride = width;
  const Index sliceStride = rowStride * (e[3] - e[2] + 1);
  const double intensity = vesselIntensity;
  const auto rowOf = [&](int y, int z)
  { return out + (z - e[4]) * sliceStride + (y - e[2]) * rowStride; };
  const auto brighten = [intensity](unsigned char& voxel, double distance)
  {
    if (distance < 0.5 * WallRamp)
    {
      const auto value = static_cast<unsigned char>(intensity * WallProfile(distance) + 0.5);
      voxel = std::max(voxel, value);
    }
  };
  // Rasterises whatever of the box `box` lies in slice z of the piece.
  const auto forEachVoxel = [&](const int box[6], int z, auto&& visit)
  {
    if (z < box[4] || z > box[5])
    {
      return;
    }
    const int y0 = std::max(box[2], e[2]);
    const int y1 = std::min(box[3], e[3]);
    const int x0 = std::max(box[0], e[0]);
    const int x1 = std::min(box[1], e[1]);
    for (int y = y0; y <= y1; ++y)
    {
      unsigned char* row = rowOf(y, z);
      for (int x = x0; x <= x1; ++x)
      {
        visit(row[x - e[0]], dvec3(x, y, z));
      }
    }
  };

  ParallelFor(e[4], e[5] + 1,
    [&](Index zBegin, Index zEnd)
    {
      for (int z = static_cast<int>(zBegin); z < zEnd; ++z)
      {
        for (int y = e[2]; y <= e[3]; ++y)
        {
          unsigned char* row = rowOf(y, z);
          if (noise == 0)
          {
            std::memset(row, 0, width);
            continue;
          }
          for (int x = e[0]; x <= e[1]; ++x)
          {
            row[x - e[0]] = Noise(x, y, z, seed, noise);
          }
        }
        // The maximum over vessels does not depend on their order: threads cannot disagree.
        for (const Tube& tube : in.Tubes)
        {
          forEachVoxel(tube.Box, z,
            [&](unsigned char& voxel, const dvec3& p) { brighten(voxel, tube.Distance(p)); });
        }
        if (aneurysm)
        {
          forEachVoxel(in.AneurysmBox, z,
            [&](unsigned char& voxel, const dvec3& p)
            { brighten(voxel, Length(p - in.AneurysmCenter) - in.AneurysmRadius); });
        }
      }
    });
}
} // namespace obscurance
