# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# ObscuranceViewer: interactive editing with background recomputation (the paper's section
# 5.1).  main.cxx and a file per part: its options, its scene (the volume and the transfer
# function's defaults), its window and controls, its worker thread, its --test script.
find_package(Threads REQUIRED)
add_executable(ObscuranceViewer
  main.cxx
  ObscuranceViewerOptions.cxx
  ObscuranceViewerScene.cxx
  ObscuranceViewerWindow.cxx
  ObscuranceWorker.cxx
  ObscuranceViewerTest.cxx)
target_link_libraries(ObscuranceViewer PRIVATE
  Obscurance::Filters Obscurance::Rendering Obscurance::IOVolume Threads::Threads
  ObscuranceApplicationsCommon # the project's one parser, the input flags, the phantoms
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage
  VTK::InteractionStyle VTK::InteractionWidgets VTK::RenderingCore VTK::RenderingFreeType
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
# Installed in bin/, next to lib/ (the project's default RPATH is $ORIGIN, for libraries).
set_target_properties(ObscuranceViewer PROPERTIES CXX_STANDARD 17
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
vtk_module_autoinit(TARGETS ObscuranceViewer
  MODULES VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
install(TARGETS ObscuranceViewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if (BUILD_TESTING)
  obscurance_add_status_test(NAME "example: ObscuranceViewer --help" STATUS 0
    EXPECTED "Usage: .*--test" COMMAND ObscuranceViewer --help)
  obscurance_add_status_test(NAME "example: ObscuranceViewer bad arguments" STATUS 1
    EXPECTED "--coarse and --fine must be 12, 42, 162, 642 or 2562"
    COMMAND ObscuranceViewer --coarse 13)
  # (The tests keep their names of the time the viewer was an example.)
  # Scripted interaction under the suite's X display: drags the threshold slider, waits for
  # the coarse and the refined obscurance, moves low, presses keys, checks and writes a
  # screenshot and the timings (it fails when either cannot be written).
  add_test(NAME "example: ObscuranceViewer --test"
    COMMAND ObscuranceViewer --test --volume 48 --width 200 --timeout 150
      --screenshot "${CMAKE_BINARY_DIR}/Testing/Temporary/ObscuranceViewer.png"
      --timings "${CMAKE_BINARY_DIR}/Testing/Temporary/ObscuranceViewer-timings.json")
  set_tests_properties("example: ObscuranceViewer --test" PROPERTIES
    LABELS "rendering;interactive" TIMEOUT 180
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;FAILED;texels")
  # A budget no preview can meet: after the first (2x2x2 blocks), the previews average 4x4x4
  # blocks, and the test's checks still pass on them.
  add_test(NAME "example: ObscuranceViewer --test coarsens previews beyond --preview-budget"
    COMMAND ObscuranceViewer --test --volume 48 --width 200 --timeout 150
      --preview-budget 1e-9)
  set_tests_properties("example: ObscuranceViewer --test coarsens previews beyond --preview-budget"
    PROPERTIES LABELS "rendering;interactive" TIMEOUT 180
    PASS_REGULAR_EXPRESSION "preview .approximate: 2x-downsampled.*preview .approximate: 4x-downsampled.*viewer test passed"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;FAILED;texels")
  obscurance_add_status_test(NAME "example: ObscuranceViewer --preview-budget below 0"
    STATUS 1 EXPECTED "--preview-budget" COMMAND ObscuranceViewer --preview-budget -1)
endif ()

