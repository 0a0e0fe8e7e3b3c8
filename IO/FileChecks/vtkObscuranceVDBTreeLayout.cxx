// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVDBTreeLayout.h"

#include "vtkObscuranceVDBByteCursor.h"
#include "vtkObscuranceVDBFormatScope.h"

#include <openvdb/Metadata.h>
#include <openvdb/math/Maps.h>

#include <zlib.h>
#ifdef OBSCURANCE_HAS_BLOSC
#include <blosc.h>
#endif

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

namespace
{
// OpenVDB 10's constants (io/Compression.h), restated so that the walk reads as the format it
// checks; the versions it walks are in vtkObscuranceVDBFormatScope.h.
constexpr std::uint32_t CompressZip = 0x1;
constexpr std::uint32_t CompressActiveMask = 0x2;
constexpr std::uint32_t CompressBlosc = 0x4;
constexpr int NoMaskOrInactiveVals = 0;
constexpr int NoMaskAndMinusBackground = 1;
constexpr int NoMaskAndOneInactiveVal = 2;
constexpr int MaskAndNoInactiveVals = 3;
constexpr int MaskAndOneInactiveVal = 4;
constexpr int MaskAndTwoInactiveVals = 5;
constexpr int NoMaskAndAllVals = 6;
constexpr std::uint64_t BloscHeaderBytes = 16; // BLOSC_MIN_HEADER_LENGTH
constexpr std::uint64_t BloscPadBytes = 128;   // points/StreamCompression.h BLOSC_PAD_BYTES

// Tree_*_5_4_3: log2 of the node widths from the top internal node down to the leaves.
constexpr int Log2Dims[3] = { 5, 4, 3 };
constexpr int TotalLog2(int level) // level 0: the top internal node
{
  return level == 2 ? 3 : Log2Dims[level] + TotalLog2(level + 1);
}

// A node mask as OpenVDB stores it: 64-bit little-endian words, bit i of the node in
// bit (i & 63) of word (i >> 6), i.e. bit (i & 7) of byte (i >> 3).
struct NodeMask
{
  std::vector<unsigned char> Bytes;
  bool IsOn(std::uint64_t i) const { return (this->Bytes[i >> 3] >> (i & 7)) & 1; }
  std::uint64_t CountOn() const
  {
    std::uint64_t n = 0;
    for (unsigned char b : this->Bytes)
      n += static_cast<std::uint64_t>(__builtin_popcount(b));
    return n;
  }
};

// file_delayed_load (io::DelayedLoadMetadata): per-leaf metadata bytes and chunk sizes that
// OpenVDB uses instead of the file's when it seeks over leaves outside a clipping box.
struct DelayedLoad
{
  bool Present = false;
  std::vector<std::int8_t> Masks;
  bool HasSizes = false;
  std::vector<std::int64_t> Sizes;
};

struct LeafRecord
{
  NodeMask ValueMask;
  int Metadata = 0;
  std::int64_t ChunkBytes = -1; // header + payload; -1: no chunk (half floats, no values)
};

std::string DisplayName(const std::string& uniqueName)
{
  return uniqueName.substr(0, uniqueName.find('\x1e')); // OpenVDB's duplicate-name suffix
}

std::string BaseType(const std::string& type, bool* half = nullptr)
{
  const std::string suffix = "_HalfFloat";
  const bool suffixed = type.size() > suffix.size() &&
    type.compare(type.size() - suffix.size(), suffix.size(), suffix) == 0;
  if (half)
    *half = suffixed;
  return suffixed ? type.substr(0, type.size() - suffix.size()) : type;
}

// Bytes OpenVDB reads for a value of each metadata type it registers (TypedMetadata reads
// sizeof(T) whatever the stored size says); 0 for string and the delayed-load record,
// -1 for types it does not register (read as raw bytes).
int RegisteredMetadataBytes(const std::string& type)
{
  static const std::map<std::string, int> sizes = { { "bool", 1 }, { "double", 8 }, { "float", 4 },
    { "int32", 4 }, { "int64", 8 }, { "string", 0 }, { "vec2i", 8 }, { "vec2s", 8 },
    { "vec2d", 16 }, { "vec3i", 12 }, { "vec3s", 12 }, { "vec3d", 24 }, { "vec4i", 16 },
    { "vec4s", 16 }, { "vec4d", 32 }, { "mat4s", 64 }, { "mat4d", 128 }, { "__delayedload", 0 },
    { "ptidx32", 4 }, { "ptidx64", 8 }, { "ptdataidx32", 4 }, { "ptdataidx64", 8 } };
  auto it = sizes.find(type);
  return it == sizes.end() ? -1 : it->second;
}

// Bytes of the linear maps OpenVDB registers (math/Maps.h read()); 0 for others.
std::uint64_t LinearMapBytes(const std::string& type)
{
  static const std::map<std::string, std::uint64_t> sizes = { { "AffineMap", 128 },
    { "UnitaryMap", 128 }, { "ScaleMap", 120 }, { "UniformScaleMap", 120 },
    { "TranslationMap", 24 }, { "ScaleTranslateMap", 144 }, { "UniformScaleTranslateMap", 144 } };
  auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

class GridWalk
{
public:
  GridWalk(vtkObscuranceVDBByteCursor& cursor, const vtkObscuranceVDBFileLayout::Grid& grid,
    const vtkObscuranceVDBFileLayout::Layout& layout, bool decompress)
    : C(cursor)
    , Grid(grid)
    , Layout(layout)
    , Decompress(decompress)
  {
  }

  bool Walk(std::string& error);

private:
  bool Fail(const std::string& what)
  {
    this->Error = "refusing grid '" + DisplayName(this->Grid.Name) + "': " + what;
    return false;
  }
  bool Truncated(std::uint64_t at, const char* what)
  {
    std::ostringstream os;
    os << what << " at byte " << at << " runs past the grid's end (byte " << this->Grid.EndPos
       << ")";
    return this->Fail(os.str());
  }
  bool Metadata();
  bool DelayedLoadRecord(std::uint64_t at, std::uint32_t numBytes, DelayedLoad& out);
  bool BloscArray(
    std::uint64_t at, std::uint32_t bytes, std::uint64_t expected, std::vector<unsigned char>& out);
  bool Transform();
  bool Topology();
  bool InternalTopology(int level);
  bool Buffers();
  bool Mask(int log2Dim, NodeMask& mask);
  bool Values(
    std::uint64_t count, const NodeMask& valueMask, int& metadata, std::int64_t& chunkBytes);
  bool Chunk(std::uint64_t expected, std::int64_t& chunkBytes);
  bool CheckDelayedLoad();

  vtkObscuranceVDBByteCursor& C;
  const vtkObscuranceVDBFileLayout::Grid& Grid;
  const vtkObscuranceVDBFileLayout::Layout& Layout;
  const bool Decompress;
  std::string Error;
  std::uint32_t Compression = 0;
  bool Half = false;
  std::uint64_t ValueBytes = 0; // sizeof(ValueType)
  std::uint64_t HalfBytes = 0;  // sizeof(half ValueType)
  DelayedLoad Delayed;
  std::vector<LeafRecord> Leaves; // in the order OpenVDB reads their buffers
};

bool GridWalk::Walk(std::string& error)
{
  const auto& g = this->Grid;
  bool suffixHalf = false;
  const std::string type = BaseType(g.Type, &suffixHalf);
  const bool tree = type == "Tree_float_5_4_3" || type == "Tree_vec3s_5_4_3";
  this->ValueBytes = type == "Tree_float_5_4_3" ? 4 : 12;
  this->HalfBytes = this->ValueBytes / 2;

  const std::uint64_t fileEnd = this->C.FileSize();
  const bool ok = [&]
  {
    if (!this->C.Seek(g.GridPos))
      return this->Truncated(g.GridPos, "the grid");
    this->C.SetEnd(g.EndPos);
    if (!this->C.Value(this->Compression))
      return this->Truncated(g.GridPos, "the compression flags");
    if (this->Compression & ~(CompressZip | CompressActiveMask | CompressBlosc))
    {
      return this->Fail("unknown compression flags " + std::to_string(this->Compression) +
        " at byte " + std::to_string(g.GridPos));
    }
    if (!this->Metadata() || !this->Transform())
      return false;
    if (this->Half != suffixHalf)
    {
      return this->Fail(std::string("its descriptor ") + (suffixHalf ? "says" : "does not say") +
        " half float, its metadata is_saved_as_half_float the opposite");
    }
    if (!g.InstanceParent.empty())
    {
      // An instance shares its parent's tree, which is walked as the parent's.
      if (this->C.Position() != g.EndPos)
      {
        return this->Fail("the instance's transform ends at byte " +
          std::to_string(this->C.Position()) + ", its descriptor says " + std::to_string(g.EndPos));
      }
      for (const auto& other : this->Layout.Grids)
        if (other.Name == g.InstanceParent && other.InstanceParent.empty() &&
          BaseType(other.Type) == type)
          return true;
      return this->Fail("its instance parent '" + DisplayName(g.InstanceParent) +
        "' is missing or not a grid of the same type");
    }
    if (!tree)
      return true; // never read by vtkObscuranceVDBReader beyond its metadata
    if (!this->Topology())
      return false;
    if (this->C.Position() != g.BlockPos)
    {
      return this->Fail("its topology ends at byte " + std::to_string(this->C.Position()) +
        ", its descriptor says " + std::to_string(g.BlockPos));
    }
    if (!this->Buffers())
      return false;
    if (this->C.Position() != g.EndPos)
    {
      return this->Fail("its buffers end at byte " + std::to_string(this->C.Position()) +
        ", its descriptor says " + std::to_string(g.EndPos));
    }
    return this->CheckDelayedLoad();
  }();
  this->C.SetEnd(fileEnd);
  if (!ok)
    error = this->Error;
  return ok;
}

bool GridWalk::Metadata()
{
  const std::uint64_t at = this->C.Position();
  std::uint32_t count = 0;
  if (!this->C.Value(count))
    return this->Truncated(at, "the metadata count");
  if (static_cast<std::uint64_t>(count) * 12 > this->C.Left())
  {
    return this->Fail("metadata count " + std::to_string(count) + " at byte " + std::to_string(at) +
      " does not fit in the grid");
  }
  for (std::uint32_t i = 0; i < count; ++i)
  {
    const std::uint64_t recordAt = this->C.Position();
    std::string name, type;
    std::uint32_t numBytes = 0;
    if (!this->C.String(&name) || !this->C.String(&type) || !this->C.Value(numBytes))
      return this->Truncated(recordAt, "a metadata record");
    const std::uint64_t valueAt = this->C.Position();
    const int fixed = RegisteredMetadataBytes(type);
    const bool registered = openvdb::Metadata::isRegisteredType(type);
    if (registered != (fixed >= 0))
    {
      return this->Fail("metadata '" + name + "' at byte " + std::to_string(recordAt) +
        " has type '" + type + "', which this OpenVDB reads in a way the reader cannot verify");
    }
    if (name == "is_saved_as_half_float")
      this->Half = false; // a later record replaces an earlier one, as in MetaMap
    if (name == "file_delayed_load")
      this->Delayed = DelayedLoad();
    if (fixed > 0)
    {
      if (numBytes != static_cast<std::uint32_t>(fixed))
      {
        return this->Fail("metadata '" + name + "' at byte " + std::to_string(recordAt) +
          " claims " + std::to_string(numBytes) + " bytes, a " + type + " has " +
          std::to_string(fixed));
      }
      unsigned char value[128];
      if (!this->C.Bytes(value, numBytes))
        return this->Truncated(recordAt, "a metadata record");
      if (type == "bool")
      {
        if (value[0] > 1)
        {
          return this->Fail("bool metadata '" + name + "' at byte " + std::to_string(valueAt) +
            " is " + std::to_string(value[0]) + ", not 0 or 1");
        }
        if (name == "is_saved_as_half_float")
          this->Half = value[0] == 1;
      }
    }
    else if (type == "__delayedload")
    {
      DelayedLoad record;
      if (!this->DelayedLoadRecord(valueAt, numBytes, record))
        return false;
      if (name == "file_delayed_load")
        this->Delayed = record;
    }
    else if (!this->C.Skip(numBytes)) // string, or raw bytes of an unregistered type
    {
      return this->Truncated(recordAt, "a metadata record");
    }
  }
  return true;
}

bool GridWalk::BloscArray(
  std::uint64_t at, std::uint32_t bytes, std::uint64_t expected, std::vector<unsigned char>& out)
{
  // points/StreamCompression.cc: arrays under 128 bytes are compressed padded to 128.
  std::vector<unsigned char> compressed;
  if (bytes > this->C.Left())
    return this->Truncated(at, "the delayed-load metadata");
  compressed.resize(bytes);
  if (!this->C.Bytes(compressed.data(), bytes))
    return this->Truncated(at, "the delayed-load metadata");
#ifdef OBSCURANCE_HAS_BLOSC
  std::size_t nbytes = 0, cbytes = 0, blocksize = 0;
  if (bytes < BloscHeaderBytes || blosc_cbuffer_validate(compressed.data(), bytes, &nbytes) != 0)
  {
    return this->Fail(
      "the delayed-load metadata at byte " + std::to_string(at) + " holds an invalid blosc buffer");
  }
  blosc_cbuffer_sizes(compressed.data(), &nbytes, &cbytes, &blocksize);
  const bool padded = nbytes == BloscPadBytes && expected <= BloscPadBytes;
  if (cbytes != bytes || (nbytes != expected && !padded))
  {
    return this->Fail("the delayed-load metadata at byte " + std::to_string(at) + " claims " +
      std::to_string(nbytes) + " bytes in " + std::to_string(cbytes) + ", expected " +
      std::to_string(expected) + " in " + std::to_string(bytes));
  }
  out.resize(nbytes);
  if (blosc_decompress_ctx(compressed.data(), out.data(), nbytes, 1) != static_cast<int>(nbytes))
  {
    return this->Fail(
      "the delayed-load metadata at byte " + std::to_string(at) + " does not decompress");
  }
  out.resize(expected);
  return true;
#else
  (void)expected;
  (void)out;
  return this->Fail("the delayed-load metadata at byte " + std::to_string(at) +
    " is blosc-compressed, which this build cannot verify");
#endif
}

bool GridWalk::DelayedLoadRecord(std::uint64_t at, std::uint32_t numBytes, DelayedLoad& out)
{
  // io/DelayedLoadMetadata.cc readValue: count, then the masks (blosc or raw), then the
  // chunk sizes (blosc, raw, or none when the size field is 0xffffffff).
  out.Present = true;
  if (numBytes == 0)
    return true;
  std::uint32_t count = 0, bytes = 0;
  if (!this->C.Value(count) || !this->C.Value(bytes))
    return this->Truncated(at, "the delayed-load metadata");
  // A leaf takes at least 128 bytes of the grid (its mask twice), which bounds the count.
  if (static_cast<std::uint64_t>(count) * 128 > this->Grid.EndPos - this->Grid.GridPos)
  {
    return this->Fail("the delayed-load metadata at byte " + std::to_string(at) + " claims " +
      std::to_string(count) + " leaves, more than the grid can hold");
  }
  std::vector<unsigned char> masks;
  if (bytes > 0)
  {
    if (!this->BloscArray(at, bytes, count, masks))
      return false;
  }
  else
  {
    masks.resize(count);
    if (!this->C.Bytes(masks.data(), count))
      return this->Truncated(at, "the delayed-load metadata");
  }
  out.Masks.assign(masks.begin(), masks.end());
  if (!this->C.Value(bytes))
    return this->Truncated(at, "the delayed-load metadata");
  if (bytes != std::numeric_limits<std::uint32_t>::max())
  {
    out.HasSizes = true;
    std::vector<unsigned char> sizes;
    if (bytes > 0)
    {
      if (!this->BloscArray(at, bytes, static_cast<std::uint64_t>(count) * 8, sizes))
        return false;
    }
    else
    {
      sizes.resize(static_cast<std::size_t>(count) * 8);
      if (!this->C.Bytes(sizes.data(), sizes.size()))
        return this->Truncated(at, "the delayed-load metadata");
    }
    out.Sizes.resize(count);
    for (std::uint32_t i = 0; i < count; ++i)
    {
      std::uint64_t v = 0;
      for (int b = 7; b >= 0; --b)
        v = (v << 8) | sizes[8 * i + b];
      out.Sizes[i] = static_cast<std::int64_t>(v);
    }
  }
  // OpenVDB skips to numBytes when it read less; when it read more, it is past the record.
  const std::uint64_t total = this->C.Position() - at;
  if (total > numBytes)
  {
    return this->Fail("the delayed-load metadata at byte " + std::to_string(at) + " claims " +
      std::to_string(numBytes) + " bytes and holds " + std::to_string(total));
  }
  const std::uint64_t end = at + numBytes;
  if (end < this->C.Position() || !this->C.Seek(end) || end > this->Grid.EndPos)
    return this->Truncated(at, "the delayed-load metadata");
  return true;
}

bool GridWalk::Transform()
{
  const std::uint64_t at = this->C.Position();
  std::string type;
  if (!this->C.String(&type))
    return this->Truncated(at, "the transform");
  std::uint64_t bytes = LinearMapBytes(type);
  if (type == "NonlinearFrustumMap")
  {
    // Bounding box, taper and depth, then the linear map's type and values.
    std::string second;
    if (!this->C.Skip(48 + 16) || !this->C.String(&second))
      return this->Truncated(at, "the transform");
    bytes = LinearMapBytes(second);
    type = second;
  }
  if (bytes == 0 || !openvdb::math::MapRegistry::isRegistered(type))
  {
    return this->Fail("unknown transform map type '" + type + "' at byte " + std::to_string(at));
  }
  if (!this->C.Skip(bytes))
    return this->Truncated(at, "the transform");
  return true;
}

bool GridWalk::Mask(int log2Dim, NodeMask& mask)
{
  mask.Bytes.resize((std::uint64_t(1) << (3 * log2Dim)) / 8);
  return this->C.Bytes(mask.Bytes.data(), mask.Bytes.size());
}

bool GridWalk::Topology()
{
  const std::uint64_t at = this->C.Position();
  std::int32_t bufferCount = 0;
  std::uint32_t numTiles = 0, numChildren = 0;
  if (!this->C.Value(bufferCount) || !this->C.Skip(this->ValueBytes) || !this->C.Value(numTiles) ||
    !this->C.Value(numChildren))
    return this->Truncated(at, "the root node");
  if (bufferCount != 1)
  {
    return this->Fail("buffer count " + std::to_string(bufferCount) + " at byte " +
      std::to_string(at) + " (OpenVDB writes 1)");
  }
  const std::uint64_t tileBytes = 12 + this->ValueBytes + 1;
  const std::uint64_t childBytes = 12 + 2 * 4096; // origin and masks, at the least
  if (numTiles * tileBytes + numChildren * childBytes > this->C.Left())
  {
    return this->Fail("the root node at byte " + std::to_string(at) + " claims " +
      std::to_string(numTiles) + " tiles and " + std::to_string(numChildren) +
      " children, which do not fit in the grid");
  }
  const std::int32_t align = (1 << TotalLog2(0)) - 1;
  std::set<std::tuple<std::int32_t, std::int32_t, std::int32_t>> origins;
  auto origin = [&](const char* what, std::tuple<std::int32_t, std::int32_t, std::int32_t>& key)
  {
    const std::uint64_t originAt = this->C.Position();
    std::int32_t xyz[3];
    for (auto& v : xyz)
      if (!this->C.Value(v))
        return this->Truncated(originAt, what);
    if ((xyz[0] & align) || (xyz[1] & align) || (xyz[2] & align))
    {
      return this->Fail(std::string(what) + " at byte " + std::to_string(originAt) +
        " has origin (" + std::to_string(xyz[0]) + ", " + std::to_string(xyz[1]) + ", " +
        std::to_string(xyz[2]) + "), not a multiple of " + std::to_string(align + 1));
    }
    key = std::make_tuple(xyz[0], xyz[1], xyz[2]);
    if (!origins.insert(key).second)
    {
      return this->Fail(std::string(what) + " at byte " + std::to_string(originAt) +
        " repeats the origin of another root entry");
    }
    return true;
  };
  for (std::uint32_t n = 0; n < numTiles; ++n)
  {
    std::tuple<std::int32_t, std::int32_t, std::int32_t> key;
    if (!origin("a root tile", key))
      return false;
    unsigned char active = 0;
    const std::uint64_t valueAt = this->C.Position();
    if (!this->C.Skip(this->ValueBytes) || !this->C.Value(active))
      return this->Truncated(valueAt, "a root tile");
    if (active > 1)
    {
      return this->Fail("a root tile's active flag at byte " + std::to_string(valueAt) + " is " +
        std::to_string(active) + ", not 0 or 1");
    }
  }
  // OpenVDB reads the buffers in the order of its (sorted) root table: the children must
  // come in that order for the buffers to match them.
  bool first = true;
  std::tuple<std::int32_t, std::int32_t, std::int32_t> previous;
  for (std::uint32_t n = 0; n < numChildren; ++n)
  {
    const std::uint64_t childAt = this->C.Position();
    std::tuple<std::int32_t, std::int32_t, std::int32_t> key;
    if (!origin("a root child", key))
      return false;
    if (!first && !(previous < key))
    {
      return this->Fail("the root child at byte " + std::to_string(childAt) +
        " is out of order (OpenVDB writes them sorted by origin)");
    }
    first = false;
    previous = key;
    if (!this->InternalTopology(0))
      return false;
  }
  return true;
}

bool GridWalk::InternalTopology(int level)
{
  const std::uint64_t at = this->C.Position();
  NodeMask childMask, valueMask;
  if (!this->Mask(Log2Dims[level], childMask) || !this->Mask(Log2Dims[level], valueMask))
    return this->Truncated(at, "an internal node");
  for (std::size_t i = 0; i < childMask.Bytes.size(); ++i)
  {
    if (childMask.Bytes[i] & valueMask.Bytes[i])
    {
      return this->Fail("the internal node at byte " + std::to_string(at) +
        " has a child and an active tile in the same place");
    }
  }
  const std::uint64_t numValues = std::uint64_t(1) << (3 * Log2Dims[level]);
  int metadata = 0;
  std::int64_t chunkBytes = 0;
  if (!this->Values(numValues, valueMask, metadata, chunkBytes))
    return false;
  for (std::uint64_t i = 0; i < numValues; ++i)
  {
    if (!childMask.IsOn(i))
      continue;
    if (level + 1 < 2)
    {
      if (!this->InternalTopology(level + 1))
        return false;
    }
    else
    {
      LeafRecord leaf;
      const std::uint64_t leafAt = this->C.Position();
      if (!this->Mask(Log2Dims[2], leaf.ValueMask))
        return this->Truncated(leafAt, "a leaf node's mask");
      this->Leaves.push_back(std::move(leaf));
    }
  }
  return true;
}

bool GridWalk::Buffers()
{
  const std::uint64_t numValues = std::uint64_t(1) << (3 * Log2Dims[2]);
  for (auto& leaf : this->Leaves)
  {
    const std::uint64_t at = this->C.Position();
    NodeMask mask;
    if (!this->Mask(Log2Dims[2], mask))
      return this->Truncated(at, "a leaf buffer");
    // Depending on the stream, OpenVDB keeps either mask: they must be the same.
    if (mask.Bytes != leaf.ValueMask.Bytes)
    {
      return this->Fail("the leaf buffer at byte " + std::to_string(at) +
        " has another value mask than its leaf in the topology");
    }
    if (!this->Values(numValues, leaf.ValueMask, leaf.Metadata, leaf.ChunkBytes))
      return false;
  }
  return true;
}

bool GridWalk::Values(
  std::uint64_t count, const NodeMask& valueMask, int& metadata, std::int64_t& chunkBytes)
{
  // io::readCompressedValues: metadata byte, inactive values, selection mask, values.
  const std::uint64_t at = this->C.Position();
  const bool maskCompressed = this->Compression & CompressActiveMask;
  std::int8_t byte = 0;
  if (!this->C.Value(byte))
    return this->Truncated(at, "a node's values");
  metadata = byte;
  if (metadata < NoMaskOrInactiveVals || metadata > NoMaskAndAllVals ||
    (!maskCompressed && metadata != NoMaskOrInactiveVals && metadata != NoMaskAndMinusBackground &&
      metadata != NoMaskAndAllVals))
  {
    // Without mask compression OpenVDB skips the extra data when it seeks but reads it
    // otherwise: only the values that need none are consistent.
    return this->Fail("the node values at byte " + std::to_string(at) + " have metadata " +
      std::to_string(metadata) + ", which OpenVDB never writes " +
      (maskCompressed ? "" : "without active-mask compression"));
  }
  std::uint64_t extra = 0;
  if (metadata == NoMaskAndOneInactiveVal || metadata == MaskAndOneInactiveVal)
    extra += this->ValueBytes;
  if (metadata == MaskAndTwoInactiveVals)
    extra += 2 * this->ValueBytes;
  if (metadata == MaskAndNoInactiveVals || metadata == MaskAndOneInactiveVal ||
    metadata == MaskAndTwoInactiveVals)
    extra += count / 8; // the selection mask
  if (!this->C.Skip(extra))
    return this->Truncated(at, "a node's inactive values");
  const std::uint64_t stored =
    (maskCompressed && metadata != NoMaskAndAllVals) ? valueMask.CountOn() : count;
  chunkBytes = -1;
  if (this->Half && stored < 1)
    return true; // io::HalfReader reads nothing at all
  return this->Chunk(stored * (this->Half ? this->HalfBytes : this->ValueBytes), chunkBytes);
}

bool GridWalk::Chunk(std::uint64_t expected, std::int64_t& chunkBytes)
{
  const std::uint64_t at = this->C.Position();
  auto claims = [&](const std::string& what, std::uint64_t claimed)
  {
    std::ostringstream os;
    os << "chunk at byte " << at << " claims " << claimed << " " << what << ", the node holds "
       << expected;
    return this->Fail(os.str());
  };
  if (!(this->Compression & (CompressBlosc | CompressZip)))
  {
    if (!this->C.Skip(expected))
      return this->Truncated(at, "an uncompressed chunk");
    return true;
  }
  std::int64_t stored = 0;
  if (!this->C.Value(stored))
    return this->Truncated(at, "a chunk's size");
  if (stored <= 0)
  {
    // Uncompressed: OpenVDB reads the claimed size into the node before comparing.
    if (stored == std::numeric_limits<std::int64_t>::min() ||
      static_cast<std::uint64_t>(-stored) != expected)
      return claims("bytes",
        stored == std::numeric_limits<std::int64_t>::min() ? std::uint64_t(1) << 63
                                                           : static_cast<std::uint64_t>(-stored));
    if (!this->C.Skip(expected))
      return this->Truncated(at, "an uncompressed chunk");
    chunkBytes = 8 + static_cast<std::int64_t>(expected);
    return true;
  }
  const std::uint64_t size = static_cast<std::uint64_t>(stored);
  const bool blosc = this->Compression & CompressBlosc; // blosc wins, as in io::readData
  // Writers store a compressed chunk only when it is smaller (zip) or at most a header
  // larger (blosc) than the values; a larger claim is damage, and is never allocated.
  const std::uint64_t bound = blosc ? expected + BloscHeaderBytes : compressBound(expected);
  if (size > bound)
    return claims("compressed bytes", size);
  if (size > this->C.Left())
    return this->Truncated(at, "a compressed chunk");
  chunkBytes = 8 + stored;
  if (!this->Decompress && !blosc)
    return this->C.Skip(size) || this->Truncated(at, "a compressed chunk");
  // Only the header of a blosc chunk is read when it is not decompressed.
  std::vector<unsigned char> compressed(
    this->Decompress ? size : std::min<std::uint64_t>(size, BloscHeaderBytes));
  if (!this->C.Bytes(compressed.data(), compressed.size()) ||
    !this->C.Skip(size - compressed.size()))
    return this->Truncated(at, "a compressed chunk");
  std::vector<unsigned char> values(this->Decompress && expected > 0 ? expected : 1);
  if (!blosc)
  {
    z_stream z{};
    if (inflateInit(&z) != Z_OK)
      return this->Fail("zlib cannot start");
    z.next_in = compressed.data();
    z.avail_in = static_cast<uInt>(size);
    z.next_out = values.data();
    z.avail_out = static_cast<uInt>(expected);
    const int status = inflate(&z, Z_FINISH);
    const std::uint64_t produced = z.total_out;
    inflateEnd(&z);
    if (status != Z_STREAM_END || produced != expected)
    {
      return this->Fail("zip chunk at byte " + std::to_string(at) + " of " + std::to_string(size) +
        " bytes does not inflate to the node's " + std::to_string(expected) + " bytes");
    }
    return true;
  }
#ifdef OBSCURANCE_HAS_BLOSC
  std::size_t nbytes = 0, cbytes = 0, blocksize = 0;
  if (size < BloscHeaderBytes || blosc_cbuffer_validate(compressed.data(), size, &nbytes) != 0)
  {
    // (blosc_cbuffer_validate reads the 16-byte header only.)
    return this->Fail("blosc chunk at byte " + std::to_string(at) + " of " + std::to_string(size) +
      " bytes has no valid blosc header");
  }
  blosc_cbuffer_sizes(compressed.data(), &nbytes, &cbytes, &blocksize);
  if (nbytes != expected)
    return claims("bytes once decompressed", nbytes);
  if (cbytes != size)
  {
    return this->Fail("blosc chunk at byte " + std::to_string(at) + " is stored in " +
      std::to_string(size) + " bytes, its header says " + std::to_string(cbytes));
  }
  if (this->Decompress &&
    blosc_decompress_ctx(compressed.data(), values.data(), expected, 1) !=
      static_cast<int>(expected))
  {
    return this->Fail("blosc chunk at byte " + std::to_string(at) + " does not decompress to " +
      std::to_string(expected) + " bytes");
  }
  return true;
#else
  return this->Fail(
    "blosc chunk at byte " + std::to_string(at) + ": this build has no blosc to verify it");
#endif
}

bool GridWalk::CheckDelayedLoad()
{
  const DelayedLoad& d = this->Delayed;
  const std::size_t leaves = this->Leaves.size();
  if (!d.Present || leaves == 0)
    return true;
  const bool maskCompressed = this->Compression & CompressActiveMask;
  const bool compressed = this->Compression & (CompressBlosc | CompressZip);
  if (d.Masks.size() != leaves && (maskCompressed || !d.Masks.empty()))
  {
    return this->Fail("its delayed-load metadata describes " + std::to_string(d.Masks.size()) +
      " leaves, the tree has " + std::to_string(leaves));
  }
  if (compressed && (!d.HasSizes || d.Sizes.size() != leaves))
  {
    return this->Fail("its delayed-load metadata has " + std::to_string(d.Sizes.size()) +
      " chunk sizes, the tree has " + std::to_string(leaves) + " leaves");
  }
  for (std::size_t i = 0; i < leaves; ++i)
  {
    const LeafRecord& leaf = this->Leaves[i];
    if (maskCompressed && d.Masks[i] != leaf.Metadata)
    {
      return this->Fail("its delayed-load metadata gives leaf " + std::to_string(i) + " metadata " +
        std::to_string(d.Masks[i]) + ", the leaf has " + std::to_string(leaf.Metadata));
    }
    if (compressed && leaf.ChunkBytes >= 0 && d.Sizes[i] != leaf.ChunkBytes)
    {
      return this->Fail("its delayed-load metadata gives leaf " + std::to_string(i) + " a " +
        std::to_string(d.Sizes[i]) + "-byte chunk, the leaf has " +
        std::to_string(leaf.ChunkBytes));
    }
  }
  return true;
}
}

bool vtkObscuranceVDBTreeLayout::Check(const std::string& fileName,
  const vtkObscuranceVDBFileLayout::Layout& layout, bool decompress, std::string& error)
{
  error = vtkObscuranceVDBFormatScope::CheckFileVersion(layout.FormatVersion, layout.Walked);
  if (!error.empty())
  {
    return false;
  }
  std::ifstream in;
  std::uint64_t size = 0;
  if (!vtkObscuranceVDBByteCursor::Open(fileName, in, size))
  {
    error = "cannot open the file";
    return false;
  }
  vtkObscuranceVDBByteCursor cursor(in, size);
  for (const auto& grid : layout.Grids)
  {
    if (grid.EndPos > size)
    {
      error = "refusing grid '" + DisplayName(grid.Name) + "': it ends past the file";
      return false;
    }
    GridWalk walk(cursor, grid, layout, decompress);
    if (!walk.Walk(error))
      return false;
  }
  return true;
}
