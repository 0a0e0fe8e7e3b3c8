// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImageCubePhantomSource
 * @brief   The cube phantom of Ruiz et al. 2008, Fig. 4 (first row): three opaque walls.
 *
 * An N x N x N volume (Size; extent [0, N-1] on each axis, spacing 1, origin 0) in which
 * three adjacent faces of the cube, meeting at the corner at the origin, are slabs of
 * thickness t (WallThickness) and everything else is empty.  Each face carries its own
 * label (LeftWallLabel 1, RightWallLabel 2, FloorLabel 3; EmptyLabel 0) so that a colour
 * transfer function can paint it as the paper does, and the corner shows how each rho
 * function darkens, and bleeds colour into, a concave edge.
 *
 * Output: unsigned char point scalars named "scalars".  Only the requested update extent is
 * generated (the source streams).
 *
 * Usage: `cube->SetSize(128); obscurance->SetInputConnection(cube->GetOutputPort());`
 *
 * Details (which voxels carry which label, the paper's colours): docs/user-guide.md,
 * "Phantom sources"
 *
 * @sa vtkImageConcentricSpheresSource vtkImageVesselTreeSource vtkImageObscurance
 */
#ifndef vtkImageCubePhantomSource_h
#define vtkImageCubePhantomSource_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceFiltersModule.h" // for export macro

class VTKOBSCURANCEFILTERS_EXPORT vtkImageCubePhantomSource : public vtkImageAlgorithm
{
public:
  static vtkImageCubePhantomSource* New();
  vtkTypeMacro(vtkImageCubePhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Voxel labels; the colours are those of the paper's Fig. 4.
  enum Labels
  {
    EmptyLabel = 0,     ///< transparent
    LeftWallLabel = 1,  ///< x < t: green in the paper
    RightWallLabel = 2, ///< y < t: blue in the paper
    FloorLabel = 3      ///< z < t: white in the paper
  };

  ///@{
  /// Voxels per side N.  Default 128 (the paper's 128^3), clamped to [2, 4096].
  vtkSetClampMacro(Size, int, 2, 4096);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /**
   * Wall thickness t in voxels.  0 (the default) means automatic: max(1, N / 16).  Clamped
   * to [0, 4096]; a thickness above N makes the floor fill the whole volume.
   */
  vtkSetClampMacro(WallThickness, int, 0, 4096);
  vtkGetMacro(WallThickness, int);
  ///@}

  /// The thickness actually used for the current Size: automatic value resolved, at most N.
  int GetEffectiveWallThickness() const;

protected:
  vtkImageCubePhantomSource();
  ~vtkImageCubePhantomSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Size = 128;
  int WallThickness = 0;

private:
  vtkImageCubePhantomSource(const vtkImageCubePhantomSource&) = delete;
  void operator=(const vtkImageCubePhantomSource&) = delete;
};

#endif
