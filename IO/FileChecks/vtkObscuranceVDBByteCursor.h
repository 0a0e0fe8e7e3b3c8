// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObscuranceVDBByteCursor
 * @brief Private: reads little-endian values from a file, never past a given end.
 *
 * The layout walks (vtkObscuranceVDBFileLayout, vtkObscuranceVDBTreeLayout) read every
 * count, length and offset of a .vdb file through this, so that a damaged value makes a
 * read fail instead of reaching beyond the file or allocating what the file claims.
 */
#ifndef vtkObscuranceVDBByteCursor_h
#define vtkObscuranceVDBByteCursor_h

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

class vtkObscuranceVDBByteCursor
{
public:
  /// Opens `fileName` at its end, for its size: false when it cannot be opened.
  static bool Open(const std::string& fileName, std::ifstream& in, std::uint64_t& size)
  {
    in.open(fileName, std::ios::binary | std::ios::ate);
    if (!in)
    {
      return false;
    }
    size = static_cast<std::uint64_t>(in.tellg());
    return true;
  }

  vtkObscuranceVDBByteCursor(std::ifstream& in, std::uint64_t size)
    : In(in)
    , Size(size)
  {
  }
  bool Seek(std::uint64_t at)
  {
    if (at > this->Size)
      return false;
    this->At = at;
    this->In.clear();
    this->In.seekg(static_cast<std::streamoff>(at));
    return static_cast<bool>(this->In);
  }
  bool Bytes(void* out, std::uint64_t n)
  {
    if (n > this->Size - this->At)
      return false;
    this->In.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
    this->At += n;
    return static_cast<bool>(this->In);
  }
  bool Skip(std::uint64_t n) { return n <= this->Size - this->At && this->Seek(this->At + n); }
  template <typename T>
  bool Value(T& value)
  {
    unsigned char b[sizeof(T)];
    if (!this->Bytes(b, sizeof(T)))
      return false;
    std::uint64_t v = 0;
    for (int i = static_cast<int>(sizeof(T)) - 1; i >= 0; --i)
      v = (v << 8) | b[i];
    std::memcpy(&value, &v, sizeof(T)); // little-endian hosts only, as OpenVDB's files
    return true;
  }
  /// A string: uint32 length, then the characters (kept when `out` is given).
  bool String(std::string* out = nullptr)
  {
    std::uint32_t n = 0;
    if (!this->Value(n) || n > this->Size - this->At)
      return false;
    if (!out)
      return this->Skip(n);
    out->resize(n);
    return n == 0 || this->Bytes(&(*out)[0], n);
  }
  std::uint64_t Position() const { return this->At; }
  std::uint64_t FileSize() const { return this->Size; }
  /// Bytes between the position and the end.
  std::uint64_t Left() const { return this->Size - this->At; }
  /// Moves the end closer (never past the file): reads stop at a grid's end offset.
  void SetEnd(std::uint64_t end) { this->Size = end; }

private:
  std::ifstream& In;
  std::uint64_t Size;
  std::uint64_t At = 0;
};

#endif
