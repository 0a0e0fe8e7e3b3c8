// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscurancePhantomSource.h"

#include "vtkImageConcentricSpheresSource.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageVesselTreeSource.h"

#include <algorithm>

vtkSmartPointer<vtkImageAlgorithm> ObscuranceNewPhantomSource(const std::string& name, int size)
{
  if (name == "cube")
  {
    auto cube = vtkSmartPointer<vtkImageCubePhantomSource>::New();
    cube->SetSize(size);
    return cube;
  }
  if (name == "vessels")
  {
    auto vessels = vtkSmartPointer<vtkImageVesselTreeSource>::New();
    vessels->SetSize(std::max(16, size));
    return vessels;
  }
  if (name == "spheres")
  {
    auto spheres = vtkSmartPointer<vtkImageConcentricSpheresSource>::New();
    spheres->SetSize(size);
    return spheres;
  }
  return nullptr;
}
