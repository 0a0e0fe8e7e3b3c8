# Tests: Catch2 unit tests (numerics against brute-force references), VTK regression-image
# tests (rendered under Xvfb), Python tests, and an install/consumer test.
find_package(Catch2 2 REQUIRED)
include(Catch)

# Real volumes make some tests meaningful; those tests skip with a message without them.
set(OBSCURANCE_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder with the real test volumes (optional)")

add_library(ObscuranceReference STATIC Reference/ObscuranceReference.cxx)
target_include_directories(ObscuranceReference PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Reference")
target_link_libraries(ObscuranceReference PUBLIC
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
set_target_properties(ObscuranceReference PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)

set(unit_tests
  Cxx/TestObscuranceDirections.cxx
  Cxx/TestImageObscurance.cxx
  Cxx/TestPhantomSources.cxx)
add_executable(ObscuranceUnitTests Cxx/UnitTestMain.cxx ${unit_tests})
target_link_libraries(ObscuranceUnitTests PRIVATE
  Obscurance::Filters ObscuranceReference Catch2::Catch2
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOXML)
target_compile_definitions(ObscuranceUnitTests PRIVATE
  "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
set_target_properties(ObscuranceUnitTests PROPERTIES CXX_STANDARD 17)
catch_discover_tests(ObscuranceUnitTests TEST_PREFIX "unit: ")

# --- Obscurance shading (Rendering/) ---------------------------------------------------------
add_subdirectory(Cxx/RenderingTests)
