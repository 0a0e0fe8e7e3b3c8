// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObscuranceVDBFileChecksum
 * @brief Private: the whole-file checksum of the .vdb files of vtkObscuranceVDBWriter.
 *
 * OpenVDB files carry no checksum, and OpenVDB's reader takes many corrupt files for good
 * ones (a flipped bit in a voxel value, a mask or a node origin reads as other data).  The
 * writer therefore stores a 64-bit checksum of the whole file in the file-level string
 * metadata `vtk_file_checksum` (16 hexadecimal digits): it writes the file with 16 '0'
 * there, hashes the file's bytes and its length, and overwrites the placeholder in place.
 * The reader finds the metadata record by its bytes (name, type "string", size 16), hashes
 * the file with the placeholder put back, and compares.  Each step of the hash is a
 * bijection of the state for a fixed word and of the word for a fixed state, so any
 * change confined to one 8-byte word (every single flipped bit) changes the result.
 *
 * Files without the record (foreign files, or one whose record itself was damaged) are
 * "Absent": they are read without verification.
 */
#ifndef vtkObscuranceVDBFileChecksum_h
#define vtkObscuranceVDBFileChecksum_h

#include <string>

class vtkObscuranceVDBFileChecksum
{
public:
  /// The file-level metadata name, and the placeholder value written first.
  static const char* MetadataName() { return "vtk_file_checksum"; }
  static std::string Placeholder() { return std::string(16, '0'); }

  /// Hashes a file written with the placeholder and stores the checksum in it.
  static bool Seal(const std::string& fileName, std::string& error);

  enum class Result
  {
    Valid,    // the checksum is there and matches
    Absent,   // no checksum record: a foreign file
    Mismatch, // the file was changed or truncated after it was written
    Unreadable
  };
  /// Verifies the checksum of a file; `error` says why when the result is not Valid.
  static Result Verify(const std::string& fileName, std::string& error);

private:
  // Offset of the 16 checksum characters, or -1 when the record is not found.
  static long long FindValueOffset(const std::string& fileName, std::string& error);
  // The hash of the whole file, with the 16 bytes at valueOffset read as '0'.
  static bool Hash(const std::string& fileName, long long valueOffset, unsigned long long& hash,
    std::string& error);
};

#endif
