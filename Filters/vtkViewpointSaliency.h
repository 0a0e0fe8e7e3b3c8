// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkViewpointSaliency
 * @brief   Saliency of viewpoints (Ruiz et al. 2008, eq. 6) and the most salient views.
 *
 * For each of K viewpoints on a sphere around the volume, S(v) = sum_p S(p) V(p), where
 * S(p) is the voxel saliency (vtkImageSaliency) and V(p) the visibility of voxel p from v
 * under orthographic projection: p's contribution to the image, its own opacity times the
 * transmittance of the voxels in front of it, over the image area of its ray.
 *
 * Definition, exactly as implemented:
 * - Viewpoints: the K vertices u of the icosphere used by vtkImageObscurance (K = 12, 42,
 *   162, 642, or 2562), in the same order (vtkImageObscurance::GetDirections).  u is the
 *   unit vector, in the image's axis frame, from the volume's centre towards the viewer;
 *   the camera looks along -u.
 * - Opacity: alpha(p) = OpacityTransferFunction(scalar(p)) clamped to [0, 1], the transfer
 *   function's value itself (no sample-distance correction).  A NaN scalar, and a NaN or
 *   negative saliency, count as 0.
 * - The voxels in front of p: the voxels of p's line for u, towards the viewer, inside the
 *   extent, with vtkImageObscurance's line definition: v = u / spacing, major axis
 *   m = argmax |v_j| (lowest index on ties), minor axes a < b, slope_j = v_j / v_m, line
 *   key o_j = i_j - floor(i_m slope_j + 0.5), and the k-th voxel in front of p is
 *   q_m = i_m + sign(v_m) k, q_j = o_j + floor(q_m slope_j + 0.5), k = 1, 2, ...
 * - Compositing weight: w(p) = alpha(p) prod_{q in front of p} (1 - alpha(q)).
 * - Rays: the lines (one per key (o_a, o_b) holding at least one voxel) are the rays of
 *   the orthographic image.  A ray's footprint on the image plane is the cell of the line
 *   lattice (s_a by s_b on the plane i_m = const) projected along u: a_v = s_a s_b |u_m|;
 *   the footprints tile the projection of the volume.
 * - VoxelSaliency(v) = sum_p S(p) w(p): eq. 6 read literally, V(p) = w(p).
 * - Saliency(v) = a_v VoxelSaliency(v), V(p) = w(p) a_v: the integral over the image
 *   plane of the composited saliency (world units squared).  This is the value ranked.
 *   The literal sum counts rays, not image area, and an oblique view has up to sqrt(3)
 *   times as many rays per unit of image area as an axis-aligned one: a sphere whose +x
 *   half is salient would then look best from 50 degrees off +x.
 * - ProjectedArea(v) = (number of rays whose accumulated opacity 1 - prod (1 - alpha) is
 *   greater than AreaOpacityThreshold) x a_v, in world units squared.
 * - SaliencyPerUnitArea(v) = Saliency(v) / ProjectedArea(v) (the mean composited saliency
 *   of the covered image), or 0 where the area is 0.
 *
 * The algorithm composites every ray front to back: the volume is swept row by row with
 * each axis run from the viewer's side, which visits every line's voxels in front to back
 * order, keeping one transmittance per ray; the fastest axis of the sweep is the view's
 * first minor axis, so a row's voxels lie on consecutive rays (views of major axis x sweep a
 * y-fastest copy).  The cost is voxels x K, with the transparent ends of rows skipped; views
 * that sweep in the same order share each row while it is in cache, and groups of views run
 * in parallel with vtkSMPTools.
 *
 * Inputs: port 0 is the volume: array 0 (default: the active point scalars), component
 * InputComponent, gives the opacity.  Port 1 (optional, SetSaliencyInputConnection) is the
 * saliency image, with the same extent as the volume: array 1, the point array "Saliency"
 * by default, one component.  Without a port 1 connection the saliency array is looked up
 * on the volume.  The filter asks both inputs for their whole extent.
 *
 * Output: a vtkTable with one row per viewpoint and the columns "ViewpointDirection" (3
 * components: u), "Saliency", "VoxelSaliency", "ProjectedArea" and "SaliencyPerUnitArea"
 * (all double), then PlaceCamera's camera for the view: "CameraPosition", "CameraFocalPoint",
 * "CameraViewUp" (3 components) and "CameraParallelScale".  The table's field data holds
 * the rows of the best views: "MostSalientView", "LeastSalientView" and
 * "MostSalientPerUnitAreaView" (one int each).  Errors (no opacity function, missing or
 * multi-component saliency array, mismatched extents, K not an icosphere count) make RequestData
 * fail with a message and leave the table empty.
 *
 * Usage:
 * @code
 * vtkNew<vtkViewpointSaliency> views;
 * views->SetInputConnection(reader->GetOutputPort());
 * views->SetSaliencyInputConnection(saliency->GetOutputPort());
 * views->SetOpacityTransferFunction(opacity);
 * views->Update();
 * views->PlaceCamera(renderer->GetActiveCamera(), views->GetMostSalientView());
 * @endcode
 *
 * @warning Memory: four floats per voxel (opacity and opacity x saliency, in an x-fastest
 * and a y-fastest copy; two when no view has major axis x) and, per group of views being
 * processed (at most 8 views, one group per thread), one float per ray and view.
 * Transmittances are single precision: S(v) is accurate to about 1e-5 relative, and an
 * opacity below about 3e-8 does not change a ray's transmittance (nor count in its area).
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
  int NumberOfViewpoints = 162;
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
