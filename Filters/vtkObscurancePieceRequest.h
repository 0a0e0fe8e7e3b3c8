// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkObscurancePieceRequest.h
 * @brief   Piece requests for the halo filters (private header).
 *
 * A distributed pipeline (vtkMPIController, ParaView's pvbatch) asks each rank for piece p of
 * n by number (UPDATE_PIECE_NUMBER, UPDATE_NUMBER_OF_PIECES, UPDATE_NUMBER_OF_GHOST_LEVELS).
 * VTK 9.1's executive turns such a request into an extent only at sources that can produce
 * sub-extents; a filter receives the numbers with its output's UPDATE_EXTENT still the whole
 * extent.  Worse, the numbers also travel upstream, and the source then produces piece p of
 * its own whole extent, overriding the halo a filter asked for.  These helpers make a filter
 * honour the piece (the block the executive would give a source, grown by the requested
 * ghost levels) and pass upstream a plain extent request (piece 0 of 1, no ghost levels) for
 * that block grown by the filter's halo, which the source then produces exactly.
 */
#ifndef vtkObscurancePieceRequest_h
#define vtkObscurancePieceRequest_h

#include "vtkExtentTranslator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

namespace vtkObscurancePieceRequest
{
/**
 * The output extent that `outInfo` requests: its UPDATE_EXTENT, or, when it names a piece of
 * several, that piece of `whole` grown by the requested ghost levels (clamped to `whole`).
 * In the latter case the extent is written back as the output's UPDATE_EXTENT, so that
 * RequestData and the executive's checks see the piece.
 */
inline void ResolveOutputExtent(vtkInformation* outInfo, const int whole[6], int extent[6])
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (pieces <= 1)
  {
    outInfo->Get(SDDP::UPDATE_EXTENT(), extent);
    return;
  }
  const int piece =
    outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  const int ghosts = outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  vtkNew<vtkExtentTranslator> translator;
  int wholeCopy[6];
  std::copy(whole, whole + 6, wholeCopy);
  translator->PieceToExtentThreadSafe(
    piece, pieces, ghosts, wholeCopy, extent, vtkExtentTranslator::BLOCK_MODE, 0);
  outInfo->Set(SDDP::UPDATE_EXTENT(), extent, 6);
}

/// Asks the input for exactly `extent`: piece 0 of 1, no ghost levels.
inline void RequestInputExtent(vtkInformation* inInfo, const int extent[6])
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  inInfo->Set(SDDP::UPDATE_EXTENT(), extent, 6);
  inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

/// A halo that covers any extent: the whole extent along that axis.
constexpr long long WholeAxis = 1LL << 40;

/**
 * The halo, in voxels along each axis of `whole`, of a neighbourhood of world radius
 * `distance`: ceil(distance / spacing_j), at most the axis's length; the whole axis when
 * the spacing or the distance is not usable (RequestData reports those).
 */
inline void DistanceHalo(
  double distance, const double spacing[3], const int whole[6], long long halo[3])
{
  for (int j = 0; j < 3; ++j)
  {
    const double size = static_cast<double>(whole[2 * j + 1]) - whole[2 * j];
    double h = (spacing[j] > 0 && distance > 0) ? std::ceil(distance / spacing[j]) : size;
    h = std::isfinite(h) ? std::max(0.0, std::min(h, size)) : std::max(0.0, size);
    halo[j] = static_cast<long long>(h);
  }
}

/**
 * RequestUpdateExtent of a filter whose output voxels depend on the input voxels within
 * halo[j] voxels along axis j: the requested output extent (a piece asked for by number
 * becomes its extent) grown by the halo on each side, clamped to `whole`, asked of the
 * input.  In 64 bits: a halo as long as an axis of 2^31 voxels must not overflow an int.
 */
inline void RequestGrownExtent(
  vtkInformation* inInfo, vtkInformation* outInfo, const int whole[6], const long long halo[3])
{
  int extent[6];
  ResolveOutputExtent(outInfo, whole, extent);
  for (int j = 0; j < 3; ++j)
  {
    extent[2 * j] = static_cast<int>(std::max<long long>(whole[2 * j], extent[2 * j] - halo[j]));
    extent[2 * j + 1] =
      static_cast<int>(std::min<long long>(whole[2 * j + 1], extent[2 * j + 1] + halo[j]));
  }
  RequestInputExtent(inInfo, extent);
}

/**
 * RequestUpdateExtent of a filter with a halo on its input port 0: `haloOf(inInfo, whole,
 * halo)` fills the halo for the input's information and whole extent, then the grown
 * extent is requested (RequestGrownExtent).  Returns 1, as RequestUpdateExtent does.
 */
template <typename HaloFunction>
int RequestHaloExtent(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, HaloFunction&& haloOf)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  long long halo[3];
  haloOf(inInfo, whole, halo);
  RequestGrownExtent(inInfo, outputVector->GetInformationObject(0), whole, halo);
  return 1;
}
}

#endif
