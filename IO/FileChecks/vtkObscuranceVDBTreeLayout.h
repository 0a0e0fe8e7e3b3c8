// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObscuranceVDBTreeLayout
 * @brief Private: a bounds-checked walk over every grid of a .vdb file before OpenVDB reads it.
 *
 * OpenVDB 10 trusts the sizes it reads inside a grid: a chunk of node values whose stored
 * size is larger than its node makes `io::bloscFromStream` / `io::unzipFromStream` write
 * past a heap buffer (they compare the sizes only after reading), and a damaged size makes
 * them allocate gigabytes.  This walks the grid layout OpenVDB 10 reads (io/Archive.cc
 * doReadGrid, for file format versions 222 to 224), with every count, size and offset
 * checked against the node it belongs to and the grid's end offset:
 * - the grid's compression flags (COMPRESS_ZIP, COMPRESS_ACTIVE_MASK, COMPRESS_BLOSC);
 * - its metadata (every record; `is_saved_as_half_float`; the `file_delayed_load` record,
 *   whose per-leaf masks and chunk sizes must match the leaves, since OpenVDB seeks with
 *   them when it reads part of a grid);
 * - its transform (the map types OpenVDB registers);
 * - for FloatGrid and Vec3SGrid trees (Tree_float_5_4_3, Tree_vec3s_5_4_3; trees of other
 *   types are never read by vtkObscuranceVDBReader): the topology (root background,
 *   tiles and children, each node's child and value masks, and its values exactly as
 *   io::readCompressedValues reads them: per-node metadata byte, inactive values,
 *   selection mask, then one chunk of the number of values actually stored), which must
 *   end at the grid's block offset, then the leaf buffers, which must end at its end
 *   offset.
 * Each chunk must hold exactly the node's bytes: an uncompressed chunk that size, a zip
 * chunk one that inflates to exactly that size, a blosc chunk a valid blosc buffer of the
 * stored size that decompresses to exactly that size (the inflating and decompressing can
 * be left out for files of known integrity).  Node origins must be aligned and
 * unique, child masks must not overlap value masks, booleans must be 0 or 1.
 *
 * Anything else (older format versions, files without grid offsets, unregistered
 * metadata or map types OpenVDB would read differently) is refused with a message that
 * names the grid and the byte offset.
 */
#ifndef vtkObscuranceVDBTreeLayout_h
#define vtkObscuranceVDBTreeLayout_h

#include "vtkObscuranceVDBFileLayout.h"

#include <string>

class vtkObscuranceVDBTreeLayout
{
public:
  /// False, with the reason in `error`, unless every grid of `layout` (what
  /// vtkObscuranceVDBFileLayout found in the file) reads as OpenVDB 10 would read it.
  /// With `decompress` off, zip and blosc chunks are checked by their sizes and blosc
  /// headers only, not inflated or decompressed (which costs about as much as OpenVDB's
  /// own decompression): enough for memory safety, since OpenVDB decompresses into
  /// buffers of the node's size, for files whose integrity is known otherwise.
  static bool Check(const std::string& fileName, const vtkObscuranceVDBFileLayout::Layout& layout,
    bool decompress, std::string& error);
};

#endif
