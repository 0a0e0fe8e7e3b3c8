// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Directions.h
 * @brief  The obscurance directions: the vertices of a k-times subdivided icosahedron.
 *
 * The icosahedron's vertices (0,+-1,+-phi), (+-1,+-phi,0), (+-phi,0,+-1), normalised, are
 * subdivided k times by edge midpoints pushed back onto the unit sphere, giving
 * 10 * 4^k + 2 directions: 12, 42, 162, 642, 2562 for k = 0..4.  The set is centrally
 * symmetric; the directions are ordered so that direction 2j+1 is the opposite of
 * direction 2j, which lets a line sweep serve a direction and its opposite in one pass.
 */
#ifndef obscurance_Directions_h
#define obscurance_Directions_h

#include "obscurance/Vector3.h"

#include <vector>

namespace obscurance
{
/// The valid direction counts, lowest first (subdivision levels 0 to 4).
constexpr int DirectionCounts[] = { 12, 42, 162, 642, 2562 };
constexpr int NumberOfDirectionCounts = 5;

/// True for 12, 42, 162, 642 and 2562.
bool IsValidDirectionCount(int count);

/// Subdivision level k for a valid count, -1 otherwise.
int DirectionLevel(int count);

/// The valid counts as text, "12, 42, 162, 642 or 2562" (for messages).
const char* DirectionCountsText();

/**
 * Unit directions for a valid count (empty for an invalid one), in antipodal pairs:
 * result[2j+1] == -result[2j].
 */
std::vector<Vector3> GenerateDirections(int count);
} // namespace obscurance

#endif
