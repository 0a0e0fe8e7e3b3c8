#include "vtkObscuranceVDBFileLayout.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace
{
// Reads little-endian values from a file, never past its end.
class Cursor
{
public:
  Cursor(std::ifstream& in, std::uint64_t size)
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
  // A string: uint32 length, then the characters (kept when `out` is given).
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

private:
  std::ifstream& In;
  std::uint64_t Size;
  std::uint64_t At = 0;
};
}

bool vtkObscuranceVDBFileLayout::Check(const std::string& fileName, std::string& error)
{
  std::ifstream in(fileName, std::ios::binary | std::ios::ate);
  if (!in)
  {
    error = "cannot open the file";
    return false;
  }
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  Cursor c(in, size);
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
  if (version < 222)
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
    std::string name;
    std::int64_t gridPos = 0, blockPos = 0, endPos = 0;
    if (!c.String(&name) || !c.String() || !c.String() || !c.Value(gridPos) ||
      !c.Value(blockPos) || !c.Value(endPos))
    {
      error = truncated + "grid descriptor " + std::to_string(i) + " runs past the end";
      return false;
    }
    const std::int64_t here = static_cast<std::int64_t>(c.Position());
    if (!(gridPos >= here && gridPos <= blockPos && blockPos <= endPos &&
          static_cast<std::uint64_t>(endPos) <= size))
    {
      error = truncated + "grid '" + name + "' would end at byte " + std::to_string(endPos) +
        " of a file of " + std::to_string(size) + " bytes";
      return false;
    }
    c.Seek(static_cast<std::uint64_t>(endPos));
  }
  return true;
}
