# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# The fuzz targets (see CMakeLists.txt here): Fuzz<Name>.cxx, seeds/<Name>/, regressions/<Name>/.
# The filter itself, differentially against the definition.  Its seeds run in every build;
# no libFuzzer run in the suite: clang takes long to instrument the filter's template
# instantiations (use scripts/fuzz.sh ObscuranceFilter SECONDS).
obscurance_fuzz_target(ObscuranceFilter NO_SHORT_RUN
  MODULE Obscurance::Filters ObscuranceReference
  SOURCES Filters/vtkImageObscurance.cxx Core/Directions.cxx Core/Obscurance.cxx
    Core/Parallel.cxx Core/PiecewiseFunction.cxx
    Testing/Reference/ObscuranceReference.cxx
  EXPORT_HEADERS vtkObscuranceFiltersModule
  VTK CommonCore CommonDataModel CommonExecutionModel RenderingCore)
# The obscurance program's option parser: its groups and the programs' common parser and
# input flags (ObscuranceInputOptions.cxx needs CommonCore only: its reader is apart).
obscurance_fuzz_target(CommandLine
  MODULE ObscuranceCommandLineOptions
  SOURCES Applications/CommandLine/ObscuranceCommandLineOptions.cxx
    Applications/CommandLine/ObscuranceCommandLineInputOptions.cxx
    Applications/CommandLine/ObscuranceCommandLineComputeOptions.cxx
    Applications/CommandLine/ObscuranceCommandLineRenderOptions.cxx
    Applications/CommandLine/ObscuranceCommandLineOutputOptions.cxx
    Applications/CommandLine/ObscuranceCommandLineHelp.cxx
    Applications/Common/ObscuranceArgumentParser.cxx # CLI11: header-only, /usr/include
    Applications/Common/ObscuranceInputOptions.cxx
    Core/Directions.cxx) # the valid direction counts, as the library defines them
obscurance_fuzz_target(TransferFunction
  MODULE Obscurance::Rendering
  SOURCES Rendering/vtkObscuranceTransferFunctionReader.cxx
    Rendering/vtkObscuranceTransferFunctionPresets.cxx
  EXPORT_HEADERS vtkObscuranceRenderingModule
  VTK CommonCore CommonDataModel RenderingCore)
if (TARGET Obscurance::IO OR obscurance_fuzz_standalone)
  # The reader, its checksum and the layout walks that refuse damaged files before OpenVDB
  # reads them; the tree walk inflates zip chunks and validates blosc ones.
  if (obscurance_fuzz_standalone)
    add_library(obscurance_fuzz_vdb_codecs INTERFACE)
    target_link_libraries(obscurance_fuzz_vdb_codecs INTERFACE Blosc::blosc ZLIB::ZLIB)
    target_compile_definitions(obscurance_fuzz_vdb_codecs INTERFACE OBSCURANCE_HAS_BLOSC)
  endif ()
  obscurance_fuzz_target(VDBReader
    MODULE Obscurance::IO
    SOURCES IO/vtkObscuranceVDBReader.cxx IO/FileChecks/vtkObscuranceVDBFileChecksum.cxx
      IO/FileChecks/vtkObscuranceVDBFileLayout.cxx IO/FileChecks/vtkObscuranceVDBTreeLayout.cxx
    EXPORT_HEADERS vtkObscuranceIOModule
    VTK CommonCore CommonDataModel CommonExecutionModel CommonMath IOCore vtksys
    LIBRARIES OpenVDB::openvdb obscurance_fuzz_vdb_codecs)
endif ()
