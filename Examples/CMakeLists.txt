# Examples: small standalone programs, each with --help.  Examples/Consumer/ is a separate
# project built against an installed tree by the install test (Testing/InstallTest.cmake).

# The demo that scripts/demo.sh runs.
add_executable(ObscuranceDemo Cxx/ObscuranceDemo.cxx)
target_link_libraries(ObscuranceDemo PRIVATE
  Obscurance::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
# Without this the OpenGL overrides (vtkGPUVolumeRayCastMapper's included) are not registered.
vtk_module_autoinit(TARGETS ObscuranceDemo
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
