// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageVesselTreeSource
 * @brief   Synthetic rotational angiography: a branching vessel tree with an aneurysm.
 *
 * A stand-in for the paper's aneurism data set (256^3, Table 1) when the real volume is not
 * at hand: bright contrast-filled vessels on a dark background, mostly empty, so that
 * obscurance and sparse storage behave as they would on the real scan.  The N^3 volume
 * (Size; extent [0, N-1], spacing 1, origin 0) holds a root trunk entering through the
 * z = 0 face, NumberOfGenerations levels of bifurcations and one saccular aneurysm (see
 * GetAneurysmCenter()).  With the defaults about 0.3 to 0.5% of the voxels are brighter
 * than 20 at sizes 128 to 2048 (the wall ramp, a fixed 1.5 voxels, weighs less in larger
 * volumes): 1024^3 stays sparse.
 *
 * Output: unsigned char point scalars named "scalars".  The geometry is a function of Size,
 * Seed and NumberOfGenerations only, and each voxel of the geometry and its global index:
 * any update extent gives the same voxels as the whole volume.
 * Usage: `vessels->SetSize(1024); vessels->SetSeed(7); vessels->Update();`
 *
 * Details (the tree, the intensity profile): docs/user-guide.md, "Phantom sources"
 *
 * @sa vtkImageCubePhantomSource vtkImageConcentricSpheresSource vtkImageObscurance
 */
#ifndef vtkImageVesselTreeSource_h
#define vtkImageVesselTreeSource_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceFiltersModule.h" // for export macro

class VTKOBSCURANCEFILTERS_EXPORT vtkImageVesselTreeSource : public vtkImageAlgorithm
{
public:
  static vtkImageVesselTreeSource* New();
  vtkTypeMacro(vtkImageVesselTreeSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Voxels per side N.  Default 256 (the aneurism data set's size), clamped to [16, 2048].
  vtkSetClampMacro(Size, int, 16, 2048);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /// Seed of the tree's pseudo-random geometry (any value).  Default 1.
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Levels of bifurcation below the root trunk: the tree has 2^(G+1) - 1 vessels.
   * Default 5, clamped to [0, 10].
   */
  vtkSetClampMacro(NumberOfGenerations, int, 0, 10);
  vtkGetMacro(NumberOfGenerations, int);
  ///@}

  ///@{
  /// Value inside the vessels' lumen.  Default 220, clamped to [0, 255].
  vtkSetClampMacro(VesselIntensity, int, 0, 255);
  vtkGetMacro(VesselIntensity, int);
  ///@}

  ///@{
  /**
   * Largest background value: each background voxel gets a deterministic pseudo-random value
   * in [0, BackgroundNoise].  Default 0 (an exactly zero background), clamped to [0, 20] so
   * that the background stays below any "bright" threshold above 20.
   */
  vtkSetClampMacro(BackgroundNoise, int, 0, 20);
  vtkGetMacro(BackgroundNoise, int);
  ///@}

  ///@{
  /**
   * Whether the aneurysm is drawn.  Default on.  Off leaves the tree unchanged (the
   * aneurysm's position is still computed and reported).
   */
  vtkSetMacro(Aneurysm, bool);
  vtkGetMacro(Aneurysm, bool);
  vtkBooleanMacro(Aneurysm, bool);
  ///@}

  ///@{
  /**
   * The aneurysm's centre (voxel coordinates), its radius, and the radius of the vessel it
   * sits on, for the current parameters.  The geometry is computed on demand: no pipeline
   * update is needed.
   */
  void GetAneurysmCenter(double center[3]);
  double GetAneurysmRadius();
  double GetAneurysmVesselRadius();
  ///@}

  /// Number of vessels in the tree for the current parameters: 2^(G+1) - 1.
  int GetNumberOfVessels();

protected:
  vtkImageVesselTreeSource();
  ~vtkImageVesselTreeSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Recomputes the tree when a parameter changed since the last time.
  void UpdateGeometry();

  int Size = 256;
  int Seed = 1;
  int NumberOfGenerations = 5;
  int VesselIntensity = 220;
  int BackgroundNoise = 0;
  bool Aneurysm = true;

private:
  vtkImageVesselTreeSource(const vtkImageVesselTreeSource&) = delete;
  void operator=(const vtkImageVesselTreeSource&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
