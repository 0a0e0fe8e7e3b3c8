# --- BenchmarkObscuranceRendering (Rendering/: vtkObscuranceVolumeShading) ------------------
# Frame time with obscurance shading vs. without, same run; prints a table, --json FILE.
# Needs an X display (xvfb-run).  Not a test.
add_executable(BenchmarkObscuranceRendering BenchmarkObscuranceRendering.cxx)
target_link_libraries(BenchmarkObscuranceRendering PRIVATE
  Obscurance::Filters Obscurance::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
set_target_properties(BenchmarkObscuranceRendering PROPERTIES CXX_STANDARD 17)
vtk_module_autoinit(TARGETS BenchmarkObscuranceRendering
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# --- end BenchmarkObscuranceRendering ---------------------------------------------------------
