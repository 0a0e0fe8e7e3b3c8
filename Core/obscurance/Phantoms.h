// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Phantoms.h
 * @brief  The synthetic test volumes (the phantom sources' generators), 8-bit labels.
 *
 * The core of vtkImageCubePhantomSource, vtkImageConcentricSpheresSource and
 * vtkImageVesselTreeSource (their class documentation has the geometry).  Each fills the
 * voxels of a piece `extent` of the cubic volume [0, size - 1]^3 (x fastest, one byte a voxel)
 * from global indices only, so every piece matches the whole volume.
 */
#ifndef obscurance_Phantoms_h
#define obscurance_Phantoms_h

#include <cstdint>
#include <memory>
#include <string>

namespace obscurance
{
/// The cube phantom's labels (the paper's Fig. 6 corner).
enum CubeLabels
{
  EmptyLabel = 0,
  LeftWallLabel = 1,
  RightWallLabel = 2,
  FloorLabel = 3
};

/// The wall thickness used: `wallThickness` when positive, else max(1, size / 16); at most size.
int CubeWallThickness(int size, int wallThickness);

/// The cube phantom's labels for `extent`.
void FillCubePhantom(int size, int wallThickness, const int extent[6], std::uint8_t* out);

/// Why radii and densities are unusable (1 >= r0 > r1 > r2 > 0, 0 <= d0 < d1 < d2 <= 255),
/// or empty.
std::string ConcentricSpheresProblem(const double radii[3], const int densities[3]);

/// The three nested spheres for `extent` (valid parameters).
void FillConcentricSpheres(
  int size, const double radii[3], const int densities[3], const int extent[6], std::uint8_t* out);

/// The vessel tree: a branching tree of tapered tubes with an aneurysm, grown from a seed.
class VesselTree
{
public:
  VesselTree();
  ~VesselTree();
  VesselTree(const VesselTree&) = delete;
  VesselTree& operator=(const VesselTree&) = delete;

  /// Grows the tree for (size, seed, generations) unless it is already that one.
  void Build(int size, int seed, int generations);

  int GetNumberOfVessels() const;
  void GetAneurysmCenter(double center[3]) const;
  double GetAneurysmRadius() const;
  double GetAneurysmVesselRadius() const;

  /// The voxels of `extent`: background noise in [0, noise] (0: none), the vessels' walls
  /// ramped to `intensity`, and the aneurysm when asked for.
  void Fill(int seed, int noise, int intensity, bool aneurysm, const int extent[6],
    std::uint8_t* out) const;

private:
  class Geometry;
  std::unique_ptr<Geometry> Tree;
};
} // namespace obscurance

#endif
