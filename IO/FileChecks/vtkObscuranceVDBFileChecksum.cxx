// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVDBFileChecksum.h"

#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

namespace
{
// The record is in the file-level metadata, which OpenVDB writes right after the short
// header: a damaged header cannot push it further than this.
constexpr std::size_t SearchLimit = 1 << 16;

// OpenVDB's metadata record: name, type name ("string") and value size, each string
// preceded by its 32-bit little-endian length.
std::string RecordPrefix()
{
  const std::string name = vtkObscuranceVDBFileChecksum::MetadataName();
  auto u32 = [](std::uint32_t v)
  {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i)
    {
      s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    }
    return s;
  };
  return u32(static_cast<std::uint32_t>(name.size())) + name + u32(6) + "string" + u32(16);
}

inline std::uint64_t Step(std::uint64_t h, std::uint64_t word)
{
  // h ^ word: a bijection of either for the other fixed; the multiply by an odd constant
  // and the xor-shift are bijections of the state.
  h ^= word;
  h *= 0x9E3779B97F4A7C15ull;
  h ^= h >> 29;
  return h;
}
}

long long vtkObscuranceVDBFileChecksum::FindValueOffset(
  const std::string& fileName, std::string& error)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    error = "cannot open " + fileName;
    return -2;
  }
  std::string head(SearchLimit, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::string prefix = RecordPrefix();
  const std::size_t at = head.find(prefix);
  if (at == std::string::npos)
  {
    return -1;
  }
  return static_cast<long long>(at + prefix.size());
}

bool vtkObscuranceVDBFileChecksum::Hash(
  const std::string& fileName, long long valueOffset, unsigned long long& hash, std::string& error)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    error = "cannot open " + fileName;
    return false;
  }
  std::vector<char> buffer(std::size_t(1) << 22);
  std::uint64_t h = 0xCBF29CE484222325ull;
  std::uint64_t length = 0;
  for (;;)
  {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::size_t n = static_cast<std::size_t>(in.gcount());
    if (n == 0)
    {
      break;
    }
    // Put the placeholder back where this chunk overlaps the checksum characters.
    const long long chunkBegin = static_cast<long long>(length);
    const long long chunkEnd = chunkBegin + static_cast<long long>(n);
    const long long from = std::max(chunkBegin, valueOffset);
    const long long to = std::min(chunkEnd, valueOffset + 16);
    for (long long i = from; i < to; ++i)
    {
      buffer[static_cast<std::size_t>(i - chunkBegin)] = '0';
    }
    // Whole words, then the tail padded with zeros (the length is hashed at the end).
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8)
    {
      std::uint64_t w;
      std::memcpy(&w, buffer.data() + i, 8);
      h = Step(h, w);
    }
    if (i < n)
    {
      std::uint64_t w = 0;
      std::memcpy(&w, buffer.data() + i, n - i);
      h = Step(h, w);
    }
    length += n;
    if (n < buffer.size())
    {
      break;
    }
  }
  if (in.bad())
  {
    error = "read error in " + fileName;
    return false;
  }
  hash = Step(h, length);
  return true;
}

bool vtkObscuranceVDBFileChecksum::Seal(const std::string& fileName, std::string& error)
{
  const long long offset = FindValueOffset(fileName, error);
  if (offset < 0)
  {
    if (offset == -1)
    {
      error = "the checksum placeholder is missing from " + fileName;
    }
    return false;
  }
  unsigned long long hash = 0;
  if (!Hash(fileName, offset, hash, error))
  {
    return false;
  }
  char digits[17];
  std::snprintf(digits, sizeof(digits), "%016llx", hash);
  std::fstream out(fileName, std::ios::binary | std::ios::in | std::ios::out);
  out.seekp(offset);
  out.write(digits, 16);
  out.close();
  if (!out)
  {
    error = "cannot write the checksum into " + fileName;
    return false;
  }
  return true;
}

vtkObscuranceVDBFileChecksum::Result vtkObscuranceVDBFileChecksum::Verify(
  const std::string& fileName, std::string& error)
{
  const long long offset = FindValueOffset(fileName, error);
  if (offset == -1)
  {
    return Result::Absent;
  }
  if (offset < 0)
  {
    return Result::Unreadable;
  }
  char stored[17] = { 0 };
  {
    std::ifstream in(fileName, std::ios::binary);
    in.seekg(offset);
    in.read(stored, 16);
    if (in.gcount() != 16)
    {
      error = "the file is truncated (it ends inside its checksum)";
      return Result::Mismatch;
    }
  }
  unsigned long long hash = 0;
  if (!Hash(fileName, offset, hash, error))
  {
    return Result::Unreadable;
  }
  char digits[17];
  std::snprintf(digits, sizeof(digits), "%016llx", hash);
  if (std::memcmp(digits, stored, 16) != 0)
  {
    error = std::string("checksum mismatch (stored ") + stored + ", computed " + digits +
      "): the file is truncated or corrupt";
    return Result::Mismatch;
  }
  return Result::Valid;
}
