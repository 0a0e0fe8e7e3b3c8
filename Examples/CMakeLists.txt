# --- ObscuranceRenderingExample (Rendering/: vtkObscuranceVolumeShading) --------------------
# Plain vs obscurance-shaded GPU ray cast of a phantom or a .vti volume, written as PNGs.
add_executable(ObscuranceRenderingExample Cxx/ObscuranceRenderingExample.cxx)
target_link_libraries(ObscuranceRenderingExample PRIVATE
  Obscurance::Filters Obscurance::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOImage VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
set_target_properties(ObscuranceRenderingExample PROPERTIES CXX_STANDARD 17)
vtk_module_autoinit(TARGETS ObscuranceRenderingExample
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# --- end ObscuranceRenderingExample -----------------------------------------------------------
