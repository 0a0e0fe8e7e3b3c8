/**
 * @class   vtkSparseObscuranceVDB
 * @brief   Writes a sparse obscurance result as an OpenVDB FloatGrid (private).
 *
 * Kept apart from vtkSparseImageObscurance so that OpenVDB's headers stay out of every
 * public header and out of the filter's own translation unit.  Without OpenVDB
 * (OBSCURANCE_USE_OPENVDB off) Write() fails and says so.
 */
#ifndef vtkSparseObscuranceVDB_h
#define vtkSparseObscuranceVDB_h

#include "vtkType.h"

#include <string>

class vtkSparseObscuranceVDB
{
public:
  /// One active voxel list and the image geometry it lives in.
  struct Grid
  {
    vtkIdType Count = 0;
    const int* Index = nullptr;    ///< global ijk, 3 per voxel
    const float* Values = nullptr; ///< one per voxel
    float Background = 1.0f;
    double Origin[3] = { 0, 0, 0 };
    double Spacing[3] = { 1, 1, 1 };
    double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; ///< row major
    // Recorded as grid metadata.
    double Threshold = 0;
    int NumberOfDirections = 0;
    double MaxDistance = 0;
    std::string DistanceFunction;
  };

  /// True when built with OpenVDB.
  static bool IsAvailable();

  /// Writes `grid` as the FloatGrid "obscurance" of `fileName`; false with `error` set.
  static bool Write(const char* fileName, const Grid& grid, std::string& error);
};

#endif
