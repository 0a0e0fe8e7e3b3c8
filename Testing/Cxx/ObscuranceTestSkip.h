// Skipping a Catch2 test case so that ctest reports it as skipped, never as passed.
#ifndef ObscuranceTestSkip_h
#define ObscuranceTestSkip_h

#include <iostream>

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

#endif
