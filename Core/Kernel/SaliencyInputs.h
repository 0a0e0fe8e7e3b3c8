// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   SaliencyInputs.h
 * @brief  Private to the core: the checks of the views the saliency functions read.
 */
#ifndef SaliencyInputs_h
#define SaliencyInputs_h

#include "obscurance/Obscurance.h" // ImageView

#include <string>

namespace obscurance
{
namespace
{
/// Why a view cannot be read (no scalars, a stride below `minimumStride`), or empty.
inline std::string CheckView(const ImageView& view, int minimumStride = 1)
{
  if (!view.Scalars)
  {
    return "No input scalars";
  }
  if (view.Stride < minimumStride)
  {
    return "The scalars' stride must be at least " + std::to_string(minimumStride) + ", got " +
      std::to_string(view.Stride);
  }
  return std::string();
}
} // namespace
} // namespace obscurance

#endif
