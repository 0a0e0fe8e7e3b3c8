# Obscurance::Filters: everything that computes (no OpenGL, usable on batch and MPI nodes).
set(classes
  vtkImageConcentricSpheresSource
  vtkImageCubePhantomSource
  vtkImageObscurance
  vtkImageObscurancePreview
  vtkImageSaliency
  vtkImageSaliencyOpacity
  vtkImageVesselTreeSource
  vtkSparseImageObscurance
  vtkViewpointSaliency)

set(private_classes
  vtkObscuranceDirections
  vtkSparseObscuranceVDB)

# The filters' kernels and shared pieces (private, included by the filters' sources):
# vtkImageObscurance's is vtkObscuranceDenseSweep.h and what it includes, from the paper's
# line sweep (vtkObscuranceLineSweep.h) and its rho tables to the cache-level bundle sweep;
# vtkSparseImageObscurance's reuses the line sweep and the tables.
set(private_headers
  vtkObscuranceAccumulators.h
  vtkObscuranceBundleLayout.h
  vtkObscuranceBundleOcclusion.h
  vtkObscuranceBundleSweep.h
  vtkObscuranceConstantLines.h
  vtkObscuranceDenseSweep.h
  vtkObscuranceDensitySources.h
  vtkObscuranceDistanceFunction.h
  vtkObscuranceLineGeometry.h
  vtkObscuranceLineSweep.h
  vtkObscuranceOcclusionTables.h
  vtkObscuranceParameters.h
  vtkObscurancePassPointData.h
  vtkObscurancePieceRequest.h
  vtkObscurancePlatform.h
  vtkImageSaliencyKernel.h
  vtkPhantomSourceHelpers.h
  vtkSaliencyInputs.h
  vtkSparseObscuranceInternals.h
  vtkSparseObscuranceSweep.h
  vtkViewpointSaliencyKernel.h)

# Installed with the public headers, not wrapped: the parameter and input declarations that
# two filters each share (macros; the wrappers see them expanded in the filters' headers).
set(nowrap_headers
  vtkObscuranceParameterMacros.h
  vtkSaliencyInputMacros.h)

vtk_module_add_module(Obscurance::Filters
  CLASSES ${classes}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})

# Our sources use C++17; VTK's public headers stay C++11-clean.
vtk_module_set_properties(Obscurance::Filters CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# Nothing beyond VTK (and the header-only glm): vtkSparseImageObscurance::WriteVDB's OpenVDB
# side is in Obscurance::IO, which registers it when loaded (vtkSparseObscuranceVDB.h).
vtk_module_link(Obscurance::Filters PRIVATE glm::glm)

# The saliency kernels vectorise their square roots only when sqrt need not set errno (we
# never read errno).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkImageSaliency.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
endif ()
