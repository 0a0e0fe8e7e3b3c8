// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Runs inputs through a fuzz target without libFuzzer, so that every build (gcc included)
// checks the seeds and the inputs that once crashed a parser:
//
//   ObscuranceFuzzRegressions TARGET PATH...   (a PATH that is a folder: each file in it)
//
// Exits 0 when every input was consumed; a crash or a sanitizer report ends the process.
#include "ObscuranceFuzzTargets.h" // generated: ObscuranceFuzzTargets[] = { name, function }

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ObscuranceAddressSanitizer.h"

namespace
{
/**
 * Inputs named oom-* make a library (OpenVDB) ask operator new for an absurd size: a normal
 * build gets std::bad_alloc, which the parser reports as an error (what the test checks), but
 * AddressSanitizer aborts instead of throwing, so its build skips them.
 */
bool Skipped(const std::filesystem::path& file)
{
#ifdef OBSCURANCE_ASAN
  return file.filename().string().rfind("oom-", 0) == 0;
#else
  (void)file;
  return false;
#endif
}

std::vector<std::uint8_t> ReadAll(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(
    (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s TARGET PATH...\ntargets:", argv[0]);
    for (const auto& target : ObscuranceFuzzTargets)
    {
      std::fprintf(stderr, " %s", target.Name);
    }
    std::fprintf(stderr, "\n");
    return 2;
  }
  const auto* target =
    std::find_if(std::begin(ObscuranceFuzzTargets), std::end(ObscuranceFuzzTargets),
      [&](const ObscuranceFuzzTargetEntry& t) { return std::strcmp(t.Name, argv[1]) == 0; });
  if (target == std::end(ObscuranceFuzzTargets))
  {
    std::fprintf(stderr, "unknown fuzz target '%s'\n", argv[1]);
    return 2;
  }
  std::vector<std::filesystem::path> files;
  for (int i = 2; i < argc; ++i)
  {
    const std::filesystem::path path(argv[i]);
    if (std::filesystem::is_directory(path))
    {
      for (const auto& entry : std::filesystem::directory_iterator(path))
        if (entry.is_regular_file() && entry.path().filename().string()[0] != '.')
          files.push_back(entry.path());
    }
    else if (std::filesystem::exists(path))
    {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files)
  {
    if (Skipped(file))
    {
      std::printf("%s: %s skipped under AddressSanitizer\n", target->Name, file.string().c_str());
      continue;
    }
    const std::vector<std::uint8_t> data = ReadAll(file);
    std::printf("%s: %s (%zu bytes)\n", target->Name, file.string().c_str(), data.size());
    std::fflush(stdout);
    target->Function(data.data(), data.size());
  }
  std::printf("%zu inputs run through %s\n", files.size(), target->Name);
  return files.empty() ? 1 : 0; // no input at all means a wrong path
}
