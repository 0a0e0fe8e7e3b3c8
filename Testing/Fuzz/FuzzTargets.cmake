# The fuzz targets (see CMakeLists.txt here): Fuzz<Name>.cxx, seeds/<Name>/, regressions/<Name>/.
obscurance_fuzz_target(ObscuranceFilter
  MODULE Obscurance::Filters ObscuranceReference
  SOURCES Filters/vtkImageObscurance.cxx Filters/vtkObscuranceDirections.cxx
    Testing/Reference/ObscuranceReference.cxx
  EXPORT_HEADERS vtkObscuranceFiltersModule
  VTK CommonCore CommonDataModel CommonExecutionModel RenderingCore)
