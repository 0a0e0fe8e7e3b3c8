// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceScalarTypes.h
 * @brief  Private to the core: a call for the C++ type of an ImageView's scalars.
 */
#ifndef ObscuranceScalarTypes_h
#define ObscuranceScalarTypes_h

#include "obscurance/Obscurance.h"

#include <cstdint>

namespace obscurance
{
namespace
{
/// run(pointer) with the scalars as a pointer to their C++ type; false for an unknown type.
template <typename Run>
bool ForScalarType(ScalarType type, const void* scalars, Run&& run)
{
  switch (type)
  {
    case ScalarType::Int8:
      return run(static_cast<const std::int8_t*>(scalars));
    case ScalarType::UInt8:
      return run(static_cast<const std::uint8_t*>(scalars));
    case ScalarType::Int16:
      return run(static_cast<const std::int16_t*>(scalars));
    case ScalarType::UInt16:
      return run(static_cast<const std::uint16_t*>(scalars));
    case ScalarType::Int32:
      return run(static_cast<const std::int32_t*>(scalars));
    case ScalarType::UInt32:
      return run(static_cast<const std::uint32_t*>(scalars));
    case ScalarType::Int64:
      return run(static_cast<const std::int64_t*>(scalars));
    case ScalarType::UInt64:
      return run(static_cast<const std::uint64_t*>(scalars));
    case ScalarType::Float32:
      return run(static_cast<const float*>(scalars));
    case ScalarType::Float64:
      return run(static_cast<const double*>(scalars));
  }
  return false;
}
} // namespace
} // namespace obscurance

#endif
