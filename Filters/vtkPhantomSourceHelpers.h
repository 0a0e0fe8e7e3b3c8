// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkPhantomSourceHelpers.h
 * @brief   Pipeline plumbing shared by the phantom sources (private header).
 *
 * The phantoms are all N^3 unsigned char volumes at the origin with unit spacing whose voxel
 * values are functions of the global structured index only, which is what makes them stream:
 * a piece is filled exactly as the same voxels of the whole volume would be.
 */
#ifndef vtkPhantomSourceHelpers_h
#define vtkPhantomSourceHelpers_h

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

namespace vtkPhantomSourceHelpers
{
/// Declares the whole extent [0, size - 1]^3, unit spacing, origin 0 and uint8 scalars.
inline void SetCubicInformation(vtkInformation* outInfo, int size)
{
  const int extent[6] = { 0, size - 1, 0, size - 1, 0, size - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), 1.0, 1.0, 1.0);
  outInfo->Set(vtkDataObject::ORIGIN(), 0.0, 0.0, 0.0);
  // Any sub-extent can be generated on its own, so the executive may split requests.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
}

/// The voxels of the requested piece: x fastest, then y, then z (VTK's layout).
struct Piece
{
  unsigned char* Data = nullptr;
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  vtkIdType RowStride = 0;   // voxels per row
  vtkIdType SliceStride = 0; // voxels per slice

  bool IsEmpty() const
  {
    return this->Extent[1] < this->Extent[0] || this->Extent[3] < this->Extent[2] ||
      this->Extent[5] < this->Extent[4];
  }
  /// First voxel of row (y, z), in global indices.
  unsigned char* Row(int y, int z) const
  {
    return this->Data + (z - this->Extent[4]) * this->SliceStride +
      (y - this->Extent[2]) * this->RowStride;
  }
};

/**
 * Gives `output` the update extent of `outInfo`, unit spacing, origin 0 and an allocated
 * uint8 point-scalar array "scalars", and describes it in `piece`.  An empty update extent
 * gives an empty image (piece.IsEmpty(), nothing to fill).  Returns false only when the
 * array cannot be allocated.
 */
inline bool AllocatePiece(vtkInformation* outInfo, vtkImageData* output, Piece& piece)
{
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), piece.Extent);
  output->SetExtent(piece.Extent);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkIdType voxels = 0;
  if (!piece.IsEmpty())
  {
    piece.RowStride = static_cast<vtkIdType>(piece.Extent[1]) - piece.Extent[0] + 1;
    piece.SliceStride =
      piece.RowStride * (static_cast<vtkIdType>(piece.Extent[3]) - piece.Extent[2] + 1);
    voxels = piece.SliceStride * (static_cast<vtkIdType>(piece.Extent[5]) - piece.Extent[4] + 1);
  }
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetName("scalars");
  if (voxels > 0 && !scalars->Allocate(voxels))
  {
    return false;
  }
  scalars->SetNumberOfTuples(voxels);
  output->GetPointData()->SetScalars(scalars);
  piece.Data = voxels > 0 ? scalars->GetPointer(0) : nullptr;
  return true;
}
} // namespace vtkPhantomSourceHelpers

#endif
