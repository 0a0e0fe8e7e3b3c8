// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscuranceVDBFormatScope.h
 * @brief  What the pre-validation of OpenVDB files was written for, in one place (private).
 *
 * OpenVDB 10 trusts the counts, sizes and offsets it reads, and crashes or allocates without
 * bound on some damaged files (docs/openvdb.md).  vtkObscuranceVDBReader therefore walks a
 * file's layout before OpenVDB reads it: vtkObscuranceVDBFileLayout (header, metadata, grid
 * descriptors), vtkObscuranceVDBTreeLayout (each grid's tree, as io/Archive.cc doReadGrid
 * reads it) and vtkObscuranceVDBFileChecksum.  That walk restates one library's reader for
 * a range of file format versions; it is exactly as good as that restatement, so it refuses
 * anything else with an error saying so instead of guessing:
 * - OpenVDB library major version 10 (the one it was written and fuzzed against);
 * - file format versions 222 (OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION) to 224
 *   (OPENVDB_FILE_VERSION_MULTIPASS_IO), written by io::File with grid offsets.
 * Supporting another version means reading that version's reader, then changing these.
 */
#ifndef vtkObscuranceVDBFormatScope_h
#define vtkObscuranceVDBFormatScope_h

#include <openvdb/version.h>

#include <cstdint>
#include <string>

namespace vtkObscuranceVDBFormatScope
{
/// The OpenVDB library major version the walk restates.
constexpr int LibraryMajorVersion = 10;
/// The file format versions it walks.
constexpr std::uint32_t FirstFileVersion = 222;
constexpr std::uint32_t LastFileVersion = 224;

/// Empty when the OpenVDB this was built with is the one the walk restates; else the
/// error a reader reports for every file.
inline std::string CheckLibrary()
{
  if (OPENVDB_LIBRARY_MAJOR_VERSION_NUMBER == LibraryMajorVersion)
  {
    return std::string();
  }
  return "the checks that keep damaged files away from OpenVDB were written for OpenVDB " +
    std::to_string(LibraryMajorVersion) + " (file format versions " +
    std::to_string(FirstFileVersion) + " to " + std::to_string(LastFileVersion) +
    "); this build uses OpenVDB " OPENVDB_LIBRARY_VERSION_STRING
    ", whose reader they do not describe (IO/FileChecks/vtkObscuranceVDBFormatScope.h)";
}

/// The error for a file of another format version ("" when it is one of those walked).
inline std::string CheckFileVersion(std::uint32_t version, bool hasOffsets)
{
  if (hasOffsets && version >= FirstFileVersion && version <= LastFileVersion)
  {
    return std::string();
  }
  return "refusing a file of OpenVDB format version " + std::to_string(version) +
    (hasOffsets ? "" : " without grid offsets") + ": only versions " +
    std::to_string(FirstFileVersion) + " to " + std::to_string(LastFileVersion) +
    " written by io::File can be verified";
}
}

#endif
