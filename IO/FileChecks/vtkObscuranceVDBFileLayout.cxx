// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVDBFileLayout.h"

#include "vtkObscuranceVDBFormatScope.h"

#include "vtkObscuranceVDBByteCursor.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

bool vtkObscuranceVDBFileLayout::Check(
  const std::string& fileName, std::string& error, Layout* layout)
{
  Layout found;
  std::ifstream in;
  std::uint64_t size = 0;
  if (!vtkObscuranceVDBByteCursor::Open(fileName, in, size))
  {
    error = "cannot open the file";
    return false;
  }
  vtkObscuranceVDBByteCursor c(in, size);
  c.Seek(0);
  const std::string truncated = "the file is truncated or corrupt: ";
  std::int64_t magic = 0;
  std::uint32_t version = 0, major = 0, minor = 0;
  char hasOffsets = 0;
  if (!c.Value(magic) || !c.Value(version))
  {
    error = truncated + "its header is incomplete";
    return false;
  }
  found.FormatVersion = version;
  if (layout)
  {
    *layout = found;
  }
  if (version < vtkObscuranceVDBFormatScope::FirstFileVersion)
  {
    return true; // an older layout: left to OpenVDB
  }
  if (!c.Value(major) || !c.Value(minor) || !c.Value(hasOffsets) || !c.Skip(36))
  {
    error = truncated + "its header is incomplete";
    return false;
  }
  if (!hasOffsets)
  {
    return true; // a stream-style file: left to OpenVDB
  }
  // File metadata: count, then (name, type name, uint32 size + value) each.
  std::int32_t count = 0;
  if (!c.Value(count) || count < 0 || static_cast<std::uint64_t>(count) * 12 > size)
  {
    error = truncated + "bad file metadata count";
    return false;
  }
  for (std::int32_t i = 0; i < count; ++i)
  {
    std::uint32_t valueSize = 0;
    if (!c.String() || !c.String() || !c.Value(valueSize) || !c.Skip(valueSize))
    {
      error = truncated + "file metadata record " + std::to_string(i) + " runs past the end";
      return false;
    }
  }
  // Grid descriptors: name, type, instance parent, then grid, block and end offsets; the
  // next descriptor is at the end offset.
  std::int32_t grids = 0;
  if (!c.Value(grids) || grids < 0 || static_cast<std::uint64_t>(grids) * 36 > size)
  {
    error = truncated + "bad grid count";
    return false;
  }
  for (std::int32_t i = 0; i < grids; ++i)
  {
    std::string name, type, parent;
    std::int64_t gridPos = 0, blockPos = 0, endPos = 0;
    if (!c.String(&name) || !c.String(&type) || !c.String(&parent) || !c.Value(gridPos) ||
      !c.Value(blockPos) || !c.Value(endPos))
    {
      error = truncated + "grid descriptor " + std::to_string(i) + " runs past the end";
      return false;
    }
    const std::int64_t here = static_cast<std::int64_t>(c.Position());
    // An instance (a grid sharing its parent's tree) has no blocks: its block offset is 0.
    const bool instance = !parent.empty();
    if (!(gridPos >= here && endPos >= gridPos && static_cast<std::uint64_t>(endPos) <= size &&
          (instance ? blockPos == 0 : (gridPos <= blockPos && blockPos <= endPos))))
    {
      error = truncated + "grid '" + name + "' would end at byte " + std::to_string(endPos) +
        " of a file of " + std::to_string(size) + " bytes";
      return false;
    }
    Grid grid;
    grid.Name = name;
    grid.Type = type;
    grid.InstanceParent = parent;
    grid.GridPos = static_cast<std::uint64_t>(gridPos);
    grid.BlockPos = static_cast<std::uint64_t>(blockPos);
    grid.EndPos = static_cast<std::uint64_t>(endPos);
    found.Grids.push_back(grid);
    c.Seek(static_cast<std::uint64_t>(endPos));
  }
  found.Walked = true;
  if (layout)
  {
    *layout = found;
  }
  return true;
}
