# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks: standalone programs, not tests (they take minutes and their numbers depend on
# the machine).  Run them by hand; see docs/benchmarks/ and docs/error-vs-runtime.md.
# BenchmarkObscuranceUpdate is the child of compare_libraries.py (two builds of the library,
# interleaved in one run; docs/benchmarks/core-readable.md).

foreach (program IN ITEMS BenchmarkObscurance BenchmarkObscuranceUpdate ErrorVsRuntime)
  add_executable(${program} ${program}.cxx BenchmarkCommon.h)
  target_link_libraries(${program} PRIVATE
    Obscurance::Filters ObscuranceReference
    ObscuranceApplicationsCommon # ObscuranceArgumentParser, the project's one parser
    VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::IOXML VTK::RenderingCore
    VTK::vtksys)
  target_compile_definitions(${program} PRIVATE
    "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
  set_target_properties(${program} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
endforeach ()

# --- BenchmarkSaliency: vtkImageSaliency and vtkViewpointSaliency against their targets ---
# A program, not a test: its numbers depend on the machine.  Run it by hand.
add_executable(BenchmarkSaliency BenchmarkSaliency.cxx)
target_link_libraries(BenchmarkSaliency PRIVATE
  Obscurance::Filters ObscuranceApplicationsCommon
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::vtksys)
target_compile_definitions(BenchmarkSaliency PRIVATE
  "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
set_target_properties(BenchmarkSaliency PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# --- end BenchmarkSaliency ---

# --- BenchmarkClinical: vtkImageObscurance at 512 x 512 x 2N (docs/benchmarks/clinical.md) ---
# Its --image-error renders (BenchmarkImageError.h): it needs an X display for that only.
add_executable(BenchmarkClinical BenchmarkClinical.cxx BenchmarkCommon.h BenchmarkImageError.h)
target_link_libraries(BenchmarkClinical PRIVATE
  Obscurance::Filters Obscurance::Rendering ObscuranceApplicationsCommon
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::ImagingCore VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::vtksys)
target_compile_definitions(BenchmarkClinical PRIVATE
  "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
set_target_properties(BenchmarkClinical PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
vtk_module_autoinit(TARGETS BenchmarkClinical
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
if (BUILD_TESTING)
  # --write-volume (the viewer's clinical-size input): a volume that cannot be read, and a
  # file that cannot be written, end with an error and status 1.
  obscurance_add_status_test(NAME "benchmark: BenchmarkClinical --write-volume of a missing volume fails"
    STATUS 1 EXPECTED "BenchmarkClinical --write-volume: "
    COMMAND BenchmarkClinical --data "${CMAKE_BINARY_DIR}/no-such-folder" --volumes stanford_cthead
      --grids native --write-volume "${CMAKE_BINARY_DIR}/Testing/Temporary/clinical.vti")
  if (EXISTS "${OBSCURANCE_DATA_DIR}/stanford_cthead.vti")
    obscurance_add_status_test(NAME "benchmark: BenchmarkClinical --write-volume to a missing folder fails"
      STATUS 1 EXPECTED "BenchmarkClinical --write-volume: cannot write "
      COMMAND BenchmarkClinical --volumes stanford_cthead --grids native
        --write-volume "${CMAKE_BINARY_DIR}/no-such-folder/clinical.vti")
  else ()
    obscurance_add_skipped_test(NAME "benchmark: BenchmarkClinical --write-volume to a missing folder fails"
      REASON "no ${OBSCURANCE_DATA_DIR}/stanford_cthead.vti")
  endif ()
  # A direction count the filter refuses is refused with the options, before any work.
  obscurance_add_status_test(NAME "benchmark: BenchmarkClinical --directions 13 is refused"
    STATUS 1 EXPECTED "--directions: 12, 42, 162, 642 or 2562, got 13"
    COMMAND BenchmarkClinical --directions 13)
  # --streaming: the memory-traffic row beside the exact one.
  if (EXISTS "${OBSCURANCE_DATA_DIR}/stanford_cthead.vti")
    obscurance_add_status_test(NAME "benchmark: BenchmarkClinical --streaming times the memory traffic alone"
      STATUS 0 EXPECTED "streaming +12 +[0-9.]+ s wall +[0-9.]+ s CPU  .memory traffic alone: 6 passes.*ct-bone +all +12 +[0-9.]+ s wall.*wrote "
      COMMAND BenchmarkClinical --volumes stanford_cthead --grids native --densities ct-bone
        --directions 12 --repeat 1 --no-memory --no-preview --streaming
        --json "${CMAKE_BINARY_DIR}/Testing/Temporary/clinical-streaming.json")
  else ()
    obscurance_add_skipped_test(NAME "benchmark: BenchmarkClinical --streaming times the memory traffic alone"
      REASON "no ${OBSCURANCE_DATA_DIR}/stanford_cthead.vti")
  endif ()
endif ()

# --- BenchmarkObscuranceRendering (Rendering/: vtkObscuranceVolumeShading) ------------------
# Frame time with obscurance shading vs. without, same run; prints a table, --json FILE.
# Needs an X display (xvfb-run).  Not a test.
add_executable(BenchmarkObscuranceRendering BenchmarkObscuranceRendering.cxx)
target_link_libraries(BenchmarkObscuranceRendering PRIVATE
  Obscurance::Filters Obscurance::Rendering ObscuranceApplicationsCommon
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
set_target_properties(BenchmarkObscuranceRendering PROPERTIES CXX_STANDARD 17)
vtk_module_autoinit(TARGETS BenchmarkObscuranceRendering
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# --- end BenchmarkObscuranceRendering ---------------------------------------------------------

# --- BenchmarkVDBIO (IO/: vtkObscuranceVDBWriter/Reader vs .vti) -----------------------------
if (OBSCURANCE_USE_OPENVDB)
  add_executable(BenchmarkVDBIO BenchmarkVDBIO.cxx BenchmarkCommon.h)
  target_link_libraries(BenchmarkVDBIO PRIVATE ObscuranceApplicationsCommon
    Obscurance::Filters Obscurance::IO
    VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::vtksys)
  target_compile_definitions(BenchmarkVDBIO PRIVATE
    "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
  set_target_properties(BenchmarkVDBIO PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
endif ()
# --- end BenchmarkVDBIO ----------------------------------------------------------------------

# --- BenchmarkStreaming: memory and time against the number of pieces -----------------------
# A program, not a test: minutes at 512^3 and more.  See docs/benchmarks/streaming.md.
add_executable(BenchmarkStreaming BenchmarkStreaming.cxx BenchmarkCommon.h)
target_link_libraries(BenchmarkStreaming PRIVATE ObscuranceApplicationsCommon
  Obscurance::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::IOXML VTK::vtksys)
set_target_properties(BenchmarkStreaming PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# --- end BenchmarkStreaming -------------------------------------------------------------------

# --- BenchmarkSparseObscurance (vtkSparseImageObscurance: 1024^3 target, 256^3 vs dense) ---
# A program, not a test: its numbers depend on the machine.  Run it by hand; see
# docs/benchmarks/sparse-obscurance.md.
add_executable(BenchmarkSparseObscurance BenchmarkSparseObscurance.cxx BenchmarkCommon.h)
target_link_libraries(BenchmarkSparseObscurance PRIVATE ObscuranceApplicationsCommon
  Obscurance::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem VTK::IOXML
  VTK::vtksys)
target_compile_definitions(BenchmarkSparseObscurance PRIVATE
  "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
set_target_properties(BenchmarkSparseObscurance PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# --- end BenchmarkSparseObscurance ---

# --- Every program's arguments: the same help and error output, the same statuses ----------
if (BUILD_TESTING)
  set(_programs obscurance ObscuranceViewer ObscuranceDemo ObscuranceRenderingExample
    ObscuranceApiTour BenchmarkObscurance BenchmarkObscuranceUpdate ErrorVsRuntime
    BenchmarkClinical
    BenchmarkSaliency BenchmarkObscuranceRendering BenchmarkSparseObscurance
    BenchmarkStreaming BenchmarkVDBIO ObscuranceMPI)
  set(_program_files "")
  foreach (_program IN LISTS _programs)
    if (TARGET ${_program})
      list(APPEND _program_files "$<TARGET_FILE:${_program}>")
    endif ()
  endforeach ()
  list(JOIN _program_files "|" _program_files)
  add_test(NAME "programs: --help and a bad option answered alike"
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAMS=${_program_files}"
      -P "${CMAKE_SOURCE_DIR}/Testing/CheckProgramArguments.cmake")
  set_tests_properties("programs: --help and a bad option answered alike" PROPERTIES
    LABELS cli TIMEOUT 300 ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif ()
