// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkViewpointSaliency
 * @brief   Saliency of viewpoints (Ruiz et al. 2008, eq. 6) and the most salient views.
 *
 * For each of K viewpoints on a sphere around the volume (the vertices of
 * vtkImageObscurance's icosphere), S(v) = sum_p S(p) V(p), where S(p) is the voxel saliency
 * (vtkImageSaliency) and V(p) the visibility of voxel p from v under orthographic
 * projection: p's contribution to the image, its own opacity times the transmittance of the
 * voxels in front of it, over the image area of its ray.  The cost is voxels x K.
 *
 * Inputs: port 0 is the volume, whose array 0 (default: the active point scalars) gives the
 * opacity through OpacityTransferFunction; port 1 (optional, SetSaliencyInputConnection) is
 * the saliency image, with the volume's extent ("Saliency" by default), else the saliency
 * array is looked up on the volume.  Output: a vtkTable with one row per viewpoint (its
 * direction, Saliency, VoxelSaliency, ProjectedArea, SaliencyPerUnitArea, a camera);
 * GetMostSalientView(), GetLeastSalientView() and GetMostSalientPerUnitAreaView() give rows,
 * PlaceCamera(camera, row) sets a camera to one.  Errors make RequestData fail.
 *
 * Details (the exact definition, algorithm, memory): docs/user-guide.md, "vtkViewpointSaliency"
 *
 * @sa vtkImageSaliency vtkImageObscurance vtkImageSaliencyOpacity
 */
#ifndef vtkViewpointSaliency_h
#define vtkViewpointSaliency_h

#include "vtkObscuranceFiltersModule.h" // for export macro
#include "vtkSaliencyInputMacros.h"     // for the shared inputs
#include "vtkTableAlgorithm.h"

#include <vector> // for the per-view results

class vtkCamera;
class vtkTable;

class VTKOBSCURANCEFILTERS_EXPORT vtkViewpointSaliency : public vtkTableAlgorithm
{
public:
  static vtkViewpointSaliency* New();
  vtkTypeMacro(vtkViewpointSaliency, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of viewpoints K: 12, 42, 162, 642 or 2562 (icosphere levels 0..4).  Any other
   * value makes RequestData fail with an error.  Default 162.
   */
  vtkSetMacro(NumberOfViewpoints, int);
  vtkGetMacro(NumberOfViewpoints, int);
  ///@}

  /// The default number of viewpoints, 162 (the core's).
  static int GetDefaultNumberOfViewpoints();

  ///@{
  /**
   * A ray counts in ProjectedArea when its accumulated opacity is greater than this.
   * Default 0 (any visible voxel); clamped to [0, 1].
   */
  vtkSetClampMacro(AreaOpacityThreshold, double, 0.0, 1.0);
  vtkGetMacro(AreaOpacityThreshold, double);
  ///@}

  /**
   * Shared with vtkImageSaliencyOpacity (vtkSaliencyInputMacros.h describes each):
   * OpacityTransferFunction (required; editing it re-executes the filter), InputComponent
   * (default 0, must exist), SetSaliencyInputConnection and SetSaliencyInputData (the
   * saliency image of port 1).
   */
  vtkSaliencyInputsMacro();

  ///@{
  /**
   * Results of the last execution: the view (table row) of largest Saliency, of smallest
   * Saliency and of largest SaliencyPerUnitArea; -1 before a successful execution.  Ties
   * go to the lowest index.
   */
  int GetMostSalientView() const { return this->MostSalientView; }
  int GetLeastSalientView() const { return this->LeastSalientView; }
  int GetMostSalientPerUnitAreaView() const { return this->MostSalientPerUnitAreaView; }
  ///@}

  /// Number of views of the last execution (0 before one).
  int GetNumberOfViews() const { return static_cast<int>(this->Directions.size() / 3); }

  /// Direction u of a view of the last execution; false when the index is out of range.
  bool GetViewpointDirection(int view, double direction[3]) const;

  /**
   * Places the camera at a view of the last execution: focal point at the volume's centre,
   * position at the centre plus three bounding radii along u (mapped to world space through
   * the volume's direction matrix), parallel projection with a parallel scale of one
   * bounding radius, a view-up vector orthogonal to u (the world axis least aligned with u,
   * orthogonalised) and a clipping range that holds the volume.  Returns false (camera
   * untouched) for a null camera or an index out of range.
   */
  bool PlaceCamera(vtkCamera* camera, int view) const;

protected:
  vtkViewpointSaliency();
  ~vtkViewpointSaliency() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkSaliencyInputMembersMacro();
  int NumberOfViewpoints = GetDefaultNumberOfViewpoints();
  double AreaOpacityThreshold = 0.0;

  // Results of the last execution.
  int MostSalientView = -1;
  int LeastSalientView = -1;
  int MostSalientPerUnitAreaView = -1;
  std::vector<double> Directions; // 3 per view
  double Center[3] = { 0, 0, 0 }; // world
  double Radius = 0.0;            // world
  double DirectionMatrix[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

private:
  vtkViewpointSaliency(const vtkViewpointSaliency&) = delete;
  void operator=(const vtkViewpointSaliency&) = delete;

  /// The camera columns and the best views' field data (see the class description).
  void AddCameraColumns(vtkTable* output) const;
};

#endif
