// The parts of vtkobscurance._core defined in files of their own (CoreModule.cxx calls them).
#ifndef vtkobscurance_Bindings_h
#define vtkobscurance_Bindings_h

#include <nanobind/nanobind.h>

/// cube_phantom, concentric_spheres and VesselTree (BindPhantoms.cxx).
void BindPhantoms(nanobind::module_& m);

#endif
