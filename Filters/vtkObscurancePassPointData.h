// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscurancePassPointData.h
 * @brief  Private: the input's point arrays carried to an output of a sub-extent.
 *
 * The image filters that add an array to their input's (obscurance, saliency, saliency
 * opacity) can keep the input's arrays beside it, so that one dataset holds the scalars to
 * render and what shades them.  The arrays are shared when the extents agree and copied for
 * the output extent otherwise (a streamed piece).
 */
#ifndef vtkObscurancePassPointData_h
#define vtkObscurancePassPointData_h

#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>

/// Passes `input`'s point arrays to `output`, whose extent is `outExtent` (inside input's).
inline void vtkObscurancePassPointData(
  vtkImageData* input, const int outExtent[6], vtkImageData* output)
{
  if (std::equal(outExtent, outExtent + 6, input->GetExtent()))
  {
    output->GetPointData()->PassData(input->GetPointData());
    return;
  }
  const vtkIdType outVoxels = static_cast<vtkIdType>(outExtent[1] - outExtent[0] + 1) *
    (outExtent[3] - outExtent[2] + 1) * (outExtent[5] - outExtent[4] + 1);
  output->GetPointData()->CopyAllocate(input->GetPointData(), outVoxels);
  output->GetPointData()->CopyStructuredData(input->GetPointData(), input->GetExtent(), outExtent);
}

#endif
// VTK-HeaderTest-Exclude: vtkObscurancePassPointData.h
