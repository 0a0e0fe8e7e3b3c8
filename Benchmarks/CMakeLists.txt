# Benchmarks: standalone programs, not tests (they take minutes and their numbers depend on
# the machine).  Run them by hand; see docs/benchmarks/ and docs/error-vs-runtime.md.

# The same default as the tests (Testing/CMakeLists.txt): the shared data folder beside the
# source tree.  Absent data makes the programs fall back to synthetic volumes.
set(OBSCURANCE_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder with the real test volumes (optional)")

# The brute-force reference lives with the tests; build it here when the tests are off.
if (NOT BUILD_TESTING)
  add_library(ObscuranceReference STATIC
    "${CMAKE_SOURCE_DIR}/Testing/Reference/ObscuranceReference.cxx")
  target_include_directories(ObscuranceReference PUBLIC "${CMAKE_SOURCE_DIR}/Testing/Reference")
  target_link_libraries(ObscuranceReference PUBLIC
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
  set_target_properties(ObscuranceReference PROPERTIES CXX_STANDARD 17)
endif ()

foreach (program IN ITEMS BenchmarkObscurance ErrorVsRuntime)
  add_executable(${program} ${program}.cxx BenchmarkCommon.h)
  target_link_libraries(${program} PRIVATE
    Obscurance::Filters ObscuranceReference
    VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::IOXML VTK::RenderingCore
    VTK::vtksys)
  target_compile_definitions(${program} PRIVATE
    "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
  set_target_properties(${program} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
endforeach ()
