# The fuzz targets (see CMakeLists.txt here): Fuzz<Name>.cxx, seeds/<Name>/, regressions/<Name>/.
# The filter itself, differentially against the definition.  Its seeds run in every build;
# no libFuzzer run in the suite: clang takes long to instrument the filter's template
# instantiations (use scripts/fuzz.sh ObscuranceFilter SECONDS).
obscurance_fuzz_target(ObscuranceFilter NO_SHORT_RUN
  MODULE Obscurance::Filters ObscuranceReference
  SOURCES Filters/vtkImageObscurance.cxx Filters/vtkObscuranceDirections.cxx
    Testing/Reference/ObscuranceReference.cxx
  EXPORT_HEADERS vtkObscuranceFiltersModule
  VTK CommonCore CommonDataModel CommonExecutionModel RenderingCore)
obscurance_fuzz_target(CommandLine
  MODULE ObscuranceCommandLineOptions
  SOURCES Applications/CommandLine/ObscuranceCommandLineOptions.cxx)
obscurance_fuzz_target(TransferFunction
  MODULE Obscurance::Rendering
  SOURCES Rendering/vtkObscuranceTransferFunctionReader.cxx
    Rendering/vtkObscuranceTransferFunctionPresets.cxx
  EXPORT_HEADERS vtkObscuranceRenderingModule
  VTK CommonCore CommonDataModel RenderingCore)
if (TARGET Obscurance::IO OR obscurance_fuzz_standalone)
  # No short run in the suite: libFuzzer reaches a heap overflow inside OpenVDB 10 within
  # seconds (known-openvdb/README.md), which would fail the suite at random.
  obscurance_fuzz_target(VDBReader NO_SHORT_RUN
    MODULE Obscurance::IO
    SOURCES IO/vtkObscuranceVDBReader.cxx IO/vtkObscuranceVDBFileChecksum.cxx
    EXPORT_HEADERS vtkObscuranceIOModule
    VTK CommonCore CommonDataModel CommonExecutionModel CommonMath IOCore vtksys
    LIBRARIES OpenVDB::openvdb)
endif ()
