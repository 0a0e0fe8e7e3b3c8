# Obscurance::IO: OpenVDB files <-> vtkImageData.  Built only with OBSCURANCE_USE_OPENVDB;
# OpenVDB stays a private dependency (no OpenVDB type in a public header).
set(classes
  vtkObscuranceVDBReader
  vtkObscuranceVDBWriter)

set(private_classes
  vtkObscuranceVDBFileChecksum
  vtkObscuranceVDBFileLayout)

vtk_module_add_module(Obscurance::IO
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes})

vtk_module_set_properties(Obscurance::IO CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
vtk_module_link(Obscurance::IO PRIVATE OpenVDB::openvdb)
