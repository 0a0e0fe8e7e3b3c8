// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Obscurance of a 16^3 volume that holds a dense 8^3 cube.
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageObscurance.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cstdlib>
#include <iostream>

int main()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(16, 16, 16);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x)
      {
        const bool cube = x >= 4 && x < 12 && y >= 4 && y < 12 && z >= 4 && z < 12;
        image->SetScalarComponentFromFloat(x, y, z, 0, cube ? 1.0f : 0.0f);
      }

  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(image);
  obscurance->SetNumberOfDirections(42);
  obscurance->SetMaxDistance(8.0);
  obscurance->Update();

  vtkDataArray* o = obscurance->GetOutput()->GetPointData()->GetArray("Obscurance");
  int inside[3] = { 8, 8, 8 }, beside[3] = { 3, 8, 8 };
  const double inCube = o->GetTuple1(image->ComputePointId(inside));
  const double nextToCube = o->GetTuple1(image->ComputePointId(beside));
  std::cout << "obscurance inside the cube " << inCube << ", next to it " << nextToCube << "\n";
  // Nothing is denser than the cube (1); the cube occludes part of its neighbour's view.
  return inCube == 1.0 && nextToCube < 1.0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
