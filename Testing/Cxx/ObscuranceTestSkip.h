// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Skipping a Catch2 test case so that ctest reports it as skipped, never as passed, and the
// optional real volumes such cases need.
#ifndef ObscuranceTestSkip_h
#define ObscuranceTestSkip_h

#include <cstdlib>
#include <iostream>
#include <string>

/// Ends the current test case, printing "SKIPPED: <reason>" on a line of its own.  Catch2 2
/// has no skip of its own; the ctest entries of the unit and stability tests carry
/// SKIP_REGULAR_EXPRESSION for this line (Testing/CMakeLists.txt), so ctest lists the case
/// as skipped and scripts/test.sh prints the reason.  Written to std::cout rather than with
/// WARN, which Catch2 wraps at 80 columns.
#define OBSCURANCE_SKIP(reason)                                                                    \
  do                                                                                               \
  {                                                                                                \
    std::cout << "SKIPPED: " << reason << std::endl;                                               \
    return;                                                                                        \
  } while (false)

#ifdef OBSCURANCE_DATA_DIR // defined for the unit tests (Testing/CMakeLists.txt)
namespace ObscuranceTest
{
/// The real volume `name` of the data folder: $OBSCURANCE_DATA_DIR when set (so that a run can
/// point elsewhere, or nowhere, without rebuilding), else the folder configured at build time
/// (the CMake cache variable OBSCURANCE_DATA_DIR).
inline std::string DataFile(const std::string& name)
{
  const char* folder = std::getenv("OBSCURANCE_DATA_DIR");
  return std::string(folder && *folder ? folder : OBSCURANCE_DATA_DIR) + "/" + name;
}
} // namespace ObscuranceTest
#endif

#endif
