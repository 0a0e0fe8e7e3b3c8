// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSparseObscuranceVDB
 * @brief   Where vtkSparseImageObscurance::WriteVDB finds its OpenVDB writer (private).
 *
 * Obscurance::Filters needs nothing beyond VTK: the OpenVDB writing lives in Obscurance::IO
 * (IO/vtkObscuranceSparseVDBExport.cxx), which registers it here when its library is
 * loaded (linking Obscurance::IO, or importing vtkobscurance in Python).  Without it,
 * Write() fails and says what is missing.
 */
#ifndef vtkSparseObscuranceVDB_h
#define vtkSparseObscuranceVDB_h

#include "vtkObscuranceFiltersModule.h" // for export macro
#include "vtkType.h"

#include <string>

class VTKOBSCURANCEFILTERS_EXPORT vtkSparseObscuranceVDB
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

  /// Writes `grid` as the FloatGrid "obscurance" of `fileName`; false with `error` set.
  using WriteFunction = bool (*)(const char* fileName, const Grid& grid, std::string& error);

  /// Called by Obscurance::IO when it loads.
  static void RegisterWriter(WriteFunction write);

  /// True when a writer is registered (Obscurance::IO is loaded).
  static bool IsAvailable();

  /// Writes through the registered writer; fails with `error` set when there is none.
  static bool Write(const char* fileName, const Grid& grid, std::string& error);
};

#endif
