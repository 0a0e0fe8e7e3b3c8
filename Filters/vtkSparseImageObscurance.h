// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSparseImageObscurance
 * @brief   Obscurance of the visible voxels only, with storage proportional to them.
 *
 * Computes the obscurance of vtkImageObscurance (same definition, directions, lines,
 * distances and rho) for the *active* voxels only: those whose density is strictly above
 * Threshold.  An occluder must be denser than the voxel it occludes, so the values on the
 * active voxels equal the dense filter's; inactive (and NaN) voxels get no value.  Time and
 * memory follow the active voxels, and with SlabThickness > 0 the input is read in slabs of
 * z slices: a 1024^3 source never exists as a whole.
 *
 * Output: a vtkPolyData, one point per active voxel (no cells, x fastest) at the voxel
 * centre in world coordinates, with the point arrays "Obscurance" (float, active scalars)
 * and "VoxelIndex" (int, 3 components).  CopyToImage() fills a dense vtkImageData of any
 * sub-extent; WriteVDB() saves an OpenVDB FloatGrid (through Obscurance::IO).  Parameters:
 * vtkImageObscurance's (vtkObscuranceParameterMacros.h), Threshold, SlabThickness and
 * InactiveValue; no spectral obscurance.  Bad parameters or input fail RequestData with an error.
 *
 * Details (algorithm, memory, errors): docs/sparse-obscurance.md
 *
 * @sa vtkImageObscurance
 */
#ifndef vtkSparseImageObscurance_h
#define vtkSparseImageObscurance_h

#include "vtkObscuranceFiltersModule.h"   // for export macro
#include "vtkObscuranceParameterMacros.h" // for the shared parameters
#include "vtkPolyDataAlgorithm.h"

class vtkImageData;
class vtkPiecewiseFunction;

class VTKOBSCURANCEFILTERS_EXPORT vtkSparseImageObscurance : public vtkPolyDataAlgorithm
{
public:
  static vtkSparseImageObscurance* New();
  vtkTypeMacro(vtkSparseImageObscurance, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Voxels whose density is strictly greater than Threshold are active.  In Intensity mode
   * the scalar is compared (exactly for integers of any width), in Opacity mode its float
   * opacity.  Default 0
   * (everything but empty space); any value but NaN (-inf makes every voxel active, +inf
   * none).  NaN makes RequestData fail with an error.
   */
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  /// The parameters shared with vtkImageObscurance (see the class description).
  vtkObscuranceParametersMacro();

  ///@{
  /**
   * Thickness in z slices of the slabs requested from the input one after the other; 0
   * (the default) asks for the whole extent at once.  Streaming only pays off when the
   * upstream produces requested extents (a source or a reader); with an image already in
   * memory it changes nothing.  Clamped to [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(SlabThickness, int, 0, VTK_INT_MAX);
  vtkGetMacro(SlabThickness, int);
  ///@}

  ///@{
  /**
   * Value CopyToImage() and WriteVDB() give to the voxels that have no result (inactive
   * voxels): the background.  Default 1 (unoccluded); any float.
   */
  vtkSetMacro(InactiveValue, float);
  vtkGetMacro(InactiveValue, float);
  ///@}

  /// Active voxels found by the last execution (the output's number of points).
  vtkGetMacro(NumberOfActiveVoxels, vtkIdType);

  /// Voxels of the input's whole extent seen by the last execution.
  vtkGetMacro(NumberOfInputVoxels, vtkIdType);

  /**
   * Largest number of bytes the last execution held at once in its own buffers and its
   * output (the input excluded): proportional to the active voxels, plus a few arrays per
   * volume side.
   */
  vtkGetMacro(PeakMemoryBytes, vtkTypeInt64);

  /// Bytes of the output (points and arrays) of the last execution.
  vtkTypeInt64 GetOutputMemoryBytes();

  /**
   * Writes the last result into `image`: allocates its point scalars "Obscurance" (float)
   * for the image's current extent, gives it the input's origin, spacing and direction
   * matrix, sets the active voxels' values and InactiveValue elsewhere.  The extent may be
   * any part of the input's whole extent (or reach outside it).  Returns false with an
   * error when there is no result (run Update() first) or the image's extent is empty.
   */
  bool CopyToImage(vtkImageData* image);

  /**
   * Saves the last result as an OpenVDB file holding one FloatGrid named "obscurance"
   * (background InactiveValue, active voxels = the active voxels, index-to-world transform
   * of the input).  Returns false with an error when there is no result, the file cannot be
   * written or there is no OpenVDB writer: the writer is in Obscurance::IO (built only with
   * OpenVDB), which registers it when its library is loaded (linked by the program, or
   * imported with vtkobscurance in Python); Obscurance::Filters itself needs no OpenVDB.
   */
  bool WriteVDB(const char* fileName);

  /// True when WriteVDB() is available (Obscurance::IO, built with OpenVDB, is loaded).
  static bool HasVDBSupport();

  /**
   * Includes the opacity function's modification time: a function edited in place
   * (AddPoint on the function set here) makes the next Update() recompute.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkSparseImageObscurance();
  ~vtkSparseImageObscurance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Checks the parameters that do not need the input; reports the first problem.
  bool ValidateParameters(const double spacing[3]);
  /// Stops a streaming loop after an error or an abort.
  int StopStreaming(vtkInformation* request, int result);

  vtkObscuranceParameterMembersMacro();
  double Threshold = 0.0;
  int SlabThickness = 0;
  float InactiveValue = 1.0f;
  vtkIdType NumberOfActiveVoxels = 0;
  vtkIdType NumberOfInputVoxels = 0;
  vtkTypeInt64 PeakMemoryBytes = 0;

private:
  vtkSparseImageObscurance(const vtkSparseImageObscurance&) = delete;
  void operator=(const vtkSparseImageObscurance&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
