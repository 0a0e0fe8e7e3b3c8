// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the benchmark programs: volumes (real files or synthetic stand-ins),
// timing, statistics, process memory and a small JSON writer.  Header-only on purpose: the
// programs are standalone tools, not a library.
#ifndef BenchmarkCommon_h
#define BenchmarkCommon_h

#include "vtkDataArray.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersion.h"
#include "vtkXMLImageDataReader.h"

#include <vtksys/SystemInformation.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h> // getrusage
#include <unistd.h>       // readlink

namespace Bench
{
//------------------------------------------------------------------------------
// Volumes

/// A loaded or generated volume and where it came from.
struct Volume
{
  std::string Name;   // short name: "aneurism", "stanford_cthead", "cube128", ...
  std::string Source; // file path, or a description of the generator
  bool Synthetic = false;
  vtkSmartPointer<vtkImageData> Image;

  vtkIdType Voxels() const { return this->Image ? this->Image->GetNumberOfPoints() : 0; }
  vtkDataArray* Scalars() const { return this->Image->GetPointData()->GetScalars(); }
  double Bytes() const
  {
    vtkDataArray* s = this->Scalars();
    return static_cast<double>(s->GetNumberOfTuples()) * s->GetNumberOfComponents() *
      s->GetDataTypeSize();
  }
  std::string Describe() const
  {
    const int* e = this->Image->GetExtent();
    const double* sp = this->Image->GetSpacing();
    std::ostringstream os;
    os << (e[1] - e[0] + 1) << "x" << (e[3] - e[2] + 1) << "x" << (e[5] - e[4] + 1) << " "
       << this->Scalars()->GetDataTypeAsString() << ", spacing " << sp[0] << "," << sp[1] << ","
       << sp[2];
    return os.str();
  }
};

/// Reads a .vti file; on failure returns an empty volume and says why in `error`.
inline Volume ReadVolume(const std::string& path, const std::string& name, std::string& error)
{
  Volume volume;
  volume.Name = name;
  volume.Source = path;
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "file not found: " + path;
    return volume;
  }
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    error = "not a VTK XML image file: " + path;
    return volume;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkPointData* pd = image ? image->GetPointData() : nullptr;
  if (!pd || (!pd->GetArray("scalars") && !pd->GetScalars()))
  {
    error = "no point scalars in " + path;
    return volume;
  }
  if (pd->GetArray("scalars"))
  {
    pd->SetActiveScalars("scalars");
  }
  volume.Image = vtkSmartPointer<vtkImageData>::New();
  volume.Image->ShallowCopy(image); // the reader (and its buffers) go away with this scope
  return volume;
}

/// A synthetic vessel volume of `size`^3 voxels (the aneurism's stand-in).
inline Volume VesselPhantom(int size, int seed)
{
  Volume volume;
  volume.Synthetic = true;
  std::ostringstream name;
  name << "vessels" << size;
  volume.Name = name.str();
  vtkNew<vtkImageVesselTreeSource> source;
  source->SetSize(size);
  source->SetSeed(seed);
  source->Update();
  volume.Image = vtkSmartPointer<vtkImageData>::New();
  volume.Image->ShallowCopy(source->GetOutput());
  volume.Source =
    "vtkImageVesselTreeSource Size " + std::to_string(size) + " Seed " + std::to_string(seed);
  return volume;
}

/// The cube phantom of the paper's Fig. 4.
inline Volume CubePhantom(int size)
{
  Volume volume;
  volume.Synthetic = true;
  volume.Name = "cube" + std::to_string(size);
  vtkNew<vtkImageCubePhantomSource> source;
  source->SetSize(size);
  source->Update();
  volume.Image = vtkSmartPointer<vtkImageData>::New();
  volume.Image->ShallowCopy(source->GetOutput());
  volume.Source = "vtkImageCubePhantomSource Size " + std::to_string(size);
  return volume;
}

//------------------------------------------------------------------------------
// Timing and statistics

inline double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU seconds (user + system, all threads) used by this process so far.
inline double CpuSeconds()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/// Seconds taken by `work`.
template <typename F>
double Time(F&& work)
{
  const double start = Now();
  work();
  return Now() - start;
}

inline double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Linear-interpolated quantile (q in [0, 1]) of values (sorted in place).
inline double Quantile(std::vector<double>& values, double q)
{
  if (values.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(values.begin(), values.end());
  const double position = q * (values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(values.size() - 1, below + 1);
  const double f = position - below;
  return values[below] * (1 - f) + values[above] * f;
}

//------------------------------------------------------------------------------
// Process memory

/// A "VmXXX:" value of /proc/self/status in KiB, or -1 when it cannot be read.
inline long ProcStatusKiB(const char* key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while (std::getline(status, line))
  {
    if (line.compare(0, prefix.size(), prefix) == 0)
    {
      return std::stol(line.substr(prefix.size()));
    }
  }
  return -1;
}

/// Resets VmHWM to the current RSS (Linux >= 4.0); false when the kernel refuses.
inline bool ResetPeakMemory()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return static_cast<bool>(clear);
}

/// The absolute path of the running program (for re-executing it).
inline std::string SelfPath(const char* argv0)
{
  std::vector<char> buffer(4096, '\0');
  const auto length = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  return length > 0 ? std::string(buffer.data(), length) : std::string(argv0);
}

inline std::string ShellQuote(const std::string& text)
{
  std::string quoted = "'";
  for (char c : text)
  {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

/// Runs a shell command and returns its standard output; `status` gets its exit status.
inline std::string Capture(const std::string& command, int& status)
{
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
  {
    status = -1;
    return output;
  }
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0)
  {
    output.append(buffer, n);
  }
  status = pclose(pipe);
  return output;
}

//------------------------------------------------------------------------------
// Machine description

inline std::string Today()
{
  const std::time_t t = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M %Z", std::localtime(&t));
  return text;
}

inline std::string CpuModel()
{
  std::ifstream info("/proc/cpuinfo");
  std::string line;
  while (std::getline(info, line))
  {
    if (line.compare(0, 10, "model name") == 0)
    {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown";
}

inline std::string OsName()
{
  std::ifstream release("/etc/os-release");
  std::string line;
  while (std::getline(release, line))
  {
    if (line.compare(0, 12, "PRETTY_NAME=") == 0)
    {
      std::string value = line.substr(12);
      value.erase(std::remove(value.begin(), value.end(), '"'), value.end());
      return value;
    }
  }
  return "unknown";
}

inline double TotalMemoryGiB()
{
  vtksys::SystemInformation info;
  info.RunMemoryCheck();
  return info.GetTotalPhysicalMemory() / 1024.0;
}

inline double LoadAverage()
{
  std::ifstream load("/proc/loadavg");
  double value = -1;
  load >> value;
  return value;
}

//------------------------------------------------------------------------------
// JSON

inline std::string JsonString(const std::string& text)
{
  std::ostringstream os;
  os << '"';
  for (char c : text)
  {
    switch (c)
    {
      case '"':
        os << "\\\"";
        break;
      case '\\':
        os << "\\\\";
        break;
      case '\n':
        os << "\\n";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          os << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
             << std::dec;
        }
        else
        {
          os << c;
        }
    }
  }
  os << '"';
  return os.str();
}

inline std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream os;
  os << std::setprecision(9) << value;
  return os.str();
}

inline std::string JsonArray(const std::vector<double>& values)
{
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    text += (i ? ", " : "") + JsonNumber(values[i]);
  }
  return text + "]";
}

/// A JSON array of strings, on one line.
inline std::string JsonStringArray(const std::vector<std::string>& texts)
{
  std::string text = "[";
  for (std::size_t i = 0; i < texts.size(); ++i)
  {
    text += (i ? ", " : "") + JsonString(texts[i]);
  }
  return text + "]";
}

/// A JSON array of values that are already JSON text (objects), one per line.
inline std::string JsonLines(const std::vector<std::string>& values)
{
  std::string text = "[\n";
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    text += "    " + values[i] + (i + 1 < values.size() ? ",\n" : "\n");
  }
  return text + "  ]";
}

/// A JSON object built member by member (values are already JSON text).
class JsonObject
{
public:
  JsonObject& Add(const std::string& key, const std::string& json)
  {
    this->Members.emplace_back(key, json);
    return *this;
  }
  JsonObject& Number(const std::string& key, double value)
  {
    return this->Add(key, JsonNumber(value));
  }
  JsonObject& String(const std::string& key, const std::string& value)
  {
    return this->Add(key, JsonString(value));
  }
  JsonObject& Bool(const std::string& key, bool value)
  {
    return this->Add(key, value ? "true" : "false");
  }
  std::string Text(int indent = 0) const
  {
    const std::string pad(indent + 2, ' ');
    std::string text = "{\n";
    for (std::size_t i = 0; i < this->Members.size(); ++i)
    {
      text += pad + JsonString(this->Members[i].first) + ": " + this->Members[i].second +
        (i + 1 < this->Members.size() ? ",\n" : "\n");
    }
    return text + std::string(indent, ' ') + "}";
  }

private:
  std::vector<std::pair<std::string, std::string>> Members;
};

/// The machine and build, for the record.
inline JsonObject MachineJson()
{
  JsonObject machine;
  machine.String("date", Today())
    .String("cpu", CpuModel())
    .Number("logical_cores", static_cast<double>(std::thread::hardware_concurrency()))
    .Number("memory_gib", TotalMemoryGiB())
    .String("os", OsName())
    .String("vtk", vtkVersion::GetVTKVersion())
    .String("smp_backend", vtkSMPTools::GetBackend())
    .Number("smp_threads", vtkSMPTools::GetEstimatedNumberOfThreads())
    .Number("load_average_at_start", LoadAverage());
  return machine;
}
}

#endif
