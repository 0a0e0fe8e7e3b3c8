// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageConcentricSpheresSource
 * @brief   Three nested spheres of increasing density: the phantom of Ruiz et al. 2008, Fig. 2.
 *
 * The paper uses this model to contrast obscurances with local volumetric shadowing.  An
 * N x N x N volume (Size; extent [0, N-1], spacing 1, origin 0) holds three nested spheres
 * about its centre, of radii Radii times the half-size (N - 1) / 2; a voxel gets the
 * density of the innermost sphere that holds it (Densities[0] outermost, Densities[2]
 * innermost), 0 outside them all.  Output: unsigned char point scalars named "scalars",
 * generated for the requested update extent only (the source streams).
 *
 * Usage: `spheres->SetRadii(0.9, 0.6, 0.3); spheres->SetDensities(64, 128, 255);`
 *
 * @warning Radii must satisfy 1 >= Radii[0] > Radii[1] > Radii[2] > 0 and densities
 * 0 <= Densities[0] < Densities[1] < Densities[2] <= 255; otherwise RequestData reports an
 * error and produces no output.
 *
 * Details (the geometry, why the steps are sharp): docs/user-guide.md, "Phantom sources"
 *
 * @sa vtkImageCubePhantomSource vtkImageVesselTreeSource vtkImageObscurance
 */
#ifndef vtkImageConcentricSpheresSource_h
#define vtkImageConcentricSpheresSource_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceFiltersModule.h" // for export macro

class VTKOBSCURANCEFILTERS_EXPORT vtkImageConcentricSpheresSource : public vtkImageAlgorithm
{
public:
  static vtkImageConcentricSpheresSource* New();
  vtkTypeMacro(vtkImageConcentricSpheresSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Voxels per side N.  Default 64, clamped to [2, 4096].
  vtkSetClampMacro(Size, int, 2, 4096);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /**
   * Sphere radii, outer to inner, as fractions of the half-size (N - 1) / 2.  Default
   * (0.9, 0.6, 0.3).  Must be strictly decreasing and in (0, 1]: checked in RequestData.
   */
  vtkSetVector3Macro(Radii, double);
  vtkGetVector3Macro(Radii, double);
  ///@}

  ///@{
  /**
   * Densities d1 < d2 < d3 of the outer, middle and inner sphere; the background is 0.
   * Default (64, 128, 255).  Must be strictly increasing and in [0, 255]: checked in
   * RequestData.
   */
  vtkSetVector3Macro(Densities, int);
  vtkGetVector3Macro(Densities, int);
  ///@}

  /// Whether Radii and Densities are valid (see the class warning); reports nothing.
  bool HasValidParameters() const;

protected:
  vtkImageConcentricSpheresSource();
  ~vtkImageConcentricSpheresSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Size = 64;
  double Radii[3] = { 0.9, 0.6, 0.3 };
  int Densities[3] = { 64, 128, 255 };

private:
  vtkImageConcentricSpheresSource(const vtkImageConcentricSpheresSource&) = delete;
  void operator=(const vtkImageConcentricSpheresSource&) = delete;
};

#endif
