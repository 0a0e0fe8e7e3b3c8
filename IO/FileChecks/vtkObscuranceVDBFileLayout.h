// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObscuranceVDBFileLayout
 * @brief Private: a bounds-checked walk over the header of a .vdb file before OpenVDB opens it.
 *
 * OpenVDB 10 trusts the counts and lengths it reads: a truncated or damaged header makes it
 * loop over billions of garbage grid descriptors, allocate strings of gigabytes, or report
 * a truncated file as one with no grids.  This walks the same layout (magic, version,
 * library version, grid-offset flag, UUID, file metadata, then each grid descriptor, which
 * OpenVDB reads at the end offset of the previous grid) with every length and offset
 * checked against the file size, so that such files are refused with a reason.  Files of
 * format versions before 222 or without grid offsets are not checked here (Walked is false);
 * the grids' contents are walked by vtkObscuranceVDBTreeLayout from the descriptors found.
 */
#ifndef vtkObscuranceVDBFileLayout_h
#define vtkObscuranceVDBFileLayout_h

#include <cstdint>
#include <string>
#include <vector>

class vtkObscuranceVDBFileLayout
{
public:
  /// One grid descriptor: where OpenVDB reads the grid (compression flags, metadata,
  /// transform, topology), its buffers, and where it ends.
  struct Grid
  {
    std::string Name; // the unique name, with OpenVDB's record-separator suffix if any
    std::string Type; // the tree type, with "_HalfFloat" if the descriptor says so
    std::string InstanceParent;
    std::uint64_t GridPos = 0;
    std::uint64_t BlockPos = 0;
    std::uint64_t EndPos = 0;
  };
  struct Layout
  {
    std::uint32_t FormatVersion = 0;
    bool Walked = false; // false: a layout this does not check (old version, no offsets)
    std::vector<Grid> Grids;
  };

  /// False, with the reason in `error`, when the header cannot be that of a whole file;
  /// `layout`, when given, receives what was found.
  static bool Check(const std::string& fileName, std::string& error, Layout* layout = nullptr);
};

#endif
