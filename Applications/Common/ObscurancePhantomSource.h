// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The built-in phantoms by the name that the obscurance program and the viewer give them.
#ifndef ObscurancePhantomSource_h
#define ObscurancePhantomSource_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageAlgorithm;

/**
 * A phantom source, not yet updated, `size` voxels per axis: "cube"
 * (vtkImageCubePhantomSource), "vessels" (vtkImageVesselTreeSource, at least 16 per axis)
 * or "spheres" (vtkImageConcentricSpheresSource); null for another name.
 */
vtkSmartPointer<vtkImageAlgorithm> ObscuranceNewPhantomSource(const std::string& name, int size);

#endif
