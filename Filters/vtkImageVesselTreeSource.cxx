#include "vtkImageVesselTreeSource.h"

#include "vtkPhantomSourceHelpers.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkImageVesselTreeSource);

namespace
{
using glm::dvec3;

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
  return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1.0 - c));
}

/// A unit vector perpendicular to the unit vector d, at angle phi around it.
dvec3 Perpendicular(const dvec3& d, double phi)
{
  const dvec3 helper = std::abs(d.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  const dvec3 u = glm::normalize(glm::cross(d, helper));
  const dvec3 v = glm::cross(d, u);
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
    const double length2 = glm::dot(this->AB, this->AB);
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
    const double t = std::min(1.0, std::max(0.0, glm::dot(ap, this->AB) * this->InverseLength2));
    const dvec3 offset = ap - this->AB * t;
    const double d2 = glm::dot(offset, offset);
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
    return glm::normalize(d);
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
    dvec3 end = start + glm::normalize(direction + endDirection) * length;
    for (int attempt = 0; attempt < 8 && generation > 0 && !this->Inside(end); ++attempt)
    {
      endDirection = glm::normalize(endDirection + 0.5 * glm::normalize(centre - start));
      end = start + glm::normalize(direction + endDirection) * length;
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
    this->GrowVessel(end, glm::normalize(Rotate(tangent, axis, angleLarge)), lengthLarge,
      std::max(minimumRadius, large), generation + 1, nextPlane);
    this->GrowVessel(end, glm::normalize(Rotate(tangent, axis, -angleSmall)), lengthSmall,
      std::max(minimumRadius, small), generation + 1, nextPlane + 0.5 * Pi);
  }

  int Size;
  int Generations;
  Random Rng;
  std::vector<Vessel> Vessels;
};
} // namespace

/// The tree cut into pieces, and the aneurysm, for one (Size, Seed, NumberOfGenerations).
class vtkImageVesselTreeSource::vtkInternals
{
public:
  bool Built = false;
  int Size = 0;
  int Seed = 0;
  int Generations = -1;
  int NumberOfVessels = 0;
  std::vector<Tube> Tubes;
  dvec3 AneurysmCenter{ 0.0 };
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
        this->Tubes.emplace_back(vessel.At(t0), vessel.At(t1), vessel.RadiusStart + t0 * dr,
          vessel.RadiusStart + t1 * dr);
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
vtkImageVesselTreeSource::vtkImageVesselTreeSource()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkImageVesselTreeSource::~vtkImageVesselTreeSource()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkImageVesselTreeSource::UpdateGeometry()
{
  vtkInternals& in = *this->Internals;
  if (!in.Built || in.Size != this->Size || in.Seed != this->Seed ||
    in.Generations != this->NumberOfGenerations)
  {
    in.Build(this->Size, this->Seed, this->NumberOfGenerations);
  }
}

//------------------------------------------------------------------------------
void vtkImageVesselTreeSource::GetAneurysmCenter(double center[3])
{
  this->UpdateGeometry();
  for (int j = 0; j < 3; ++j)
  {
    center[j] = this->Internals->AneurysmCenter[j];
  }
}

//------------------------------------------------------------------------------
double vtkImageVesselTreeSource::GetAneurysmRadius()
{
  this->UpdateGeometry();
  return this->Internals->AneurysmRadius;
}

//------------------------------------------------------------------------------
double vtkImageVesselTreeSource::GetAneurysmVesselRadius()
{
  this->UpdateGeometry();
  return this->Internals->AneurysmVesselRadius;
}

//------------------------------------------------------------------------------
int vtkImageVesselTreeSource::GetNumberOfVessels()
{
  this->UpdateGeometry();
  return this->Internals->NumberOfVessels;
}

//------------------------------------------------------------------------------
int vtkImageVesselTreeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPhantomSourceHelpers::SetCubicInformation(
    outputVector->GetInformationObject(0), this->Size);
  this->UpdateGeometry();
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageVesselTreeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkPhantomSourceHelpers::Piece piece;
  if (!vtkPhantomSourceHelpers::AllocatePiece(outInfo, output, piece))
  {
    vtkErrorMacro("Cannot allocate the phantom's scalars");
    return 0;
  }
  if (piece.IsEmpty())
  {
    return 1;
  }
  // The geometry depends on the parameters only, never on the extent: pieces match.
  this->UpdateGeometry();
  const vtkInternals& in = *this->Internals;

  const int* e = piece.Extent;
  const int width = e[1] - e[0] + 1;
  const int noise = this->BackgroundNoise;
  const int seed = this->Seed;
  const double intensity = this->VesselIntensity;
  const bool aneurysm = this->Aneurysm;
  const auto brighten = [intensity](unsigned char& voxel, double distance) {
    if (distance < 0.5 * WallRamp)
    {
      const auto value = static_cast<unsigned char>(intensity * WallProfile(distance) + 0.5);
      voxel = std::max(voxel, value);
    }
  };
  // Rasterises whatever of the box `box` lies in slice z of the piece.
  const auto forEachVoxel = [&](const int box[6], int z, auto&& visit) {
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
      unsigned char* row = piece.Row(y, z);
      for (int x = x0; x <= x1; ++x)
      {
        visit(row[x - e[0]], dvec3(x, y, z));
      }
    }
  };

  vtkSMPTools::For(e[4], e[5] + 1, [&](int zBegin, int zEnd) {
    for (int z = zBegin; z < zEnd; ++z)
    {
      for (int y = e[2]; y <= e[3]; ++y)
      {
        unsigned char* row = piece.Row(y, z);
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
        forEachVoxel(tube.Box, z, [&](unsigned char& voxel, const dvec3& p) {
          brighten(voxel, tube.Distance(p));
        });
      }
      if (aneurysm)
      {
        forEachVoxel(in.AneurysmBox, z, [&](unsigned char& voxel, const dvec3& p) {
          brighten(voxel, glm::length(p - in.AneurysmCenter) - in.AneurysmRadius);
        });
      }
    }
  });
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageVesselTreeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "NumberOfGenerations: " << this->NumberOfGenerations << "\n";
  os << indent << "VesselIntensity: " << this->VesselIntensity << "\n";
  os << indent << "BackgroundNoise: " << this->BackgroundNoise << "\n";
  os << indent << "Aneurysm: " << (this->Aneurysm ? "On" : "Off") << "\n";
}
