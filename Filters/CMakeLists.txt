# Obscurance::Filters: everything that computes (no OpenGL, usable on batch and MPI nodes).
set(classes
  vtkImageConcentricSpheresSource
  vtkImageCubePhantomSource
  vtkImageObscurance
  vtkImageSaliency
  vtkImageSaliencyOpacity
  vtkImageVesselTreeSource
  vtkSparseImageObscurance
  vtkViewpointSaliency)

set(private_classes
  vtkObscuranceDirections
  vtkSparseObscuranceVDB)

set(private_headers
  vtkObscuranceDistanceFunction.h
  vtkObscuranceLineGeometry.h
  vtkObscurancePassPointData.h
  vtkObscurancePieceRequest.h
  vtkPhantomSourceHelpers.h)

vtk_module_add_module(Obscurance::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})

# Our sources use C++17 (OpenVDB needs it); VTK's public headers stay C++11-clean.
vtk_module_set_properties(Obscurance::Filters CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
vtk_module_link(Obscurance::Filters PRIVATE glm::glm)
if (OBSCURANCE_USE_OPENVDB)
  vtk_module_link(Obscurance::Filters PRIVATE OpenVDB::openvdb)
  vtk_module_definitions(Obscurance::Filters PRIVATE OBSCURANCE_HAVE_OPENVDB=1)
endif ()

# The saliency kernels vectorise their square roots only when sqrt need not set errno (we
# never read errno).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkImageSaliency.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
endif ()
