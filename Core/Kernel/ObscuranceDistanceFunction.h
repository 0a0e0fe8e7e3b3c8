// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ObscuranceDistanceFunction.h
 * @brief Private: the distance of an occluder and its rho, shared by vtkImageObscurance and
 * vtkSparseImageObscurance so that both evaluate the definition with the same operations
 * (their results are compared bit for bit).
 */
#ifndef ObscuranceDistanceFunction_h
#define ObscuranceDistanceFunction_h

#include <cmath>

/**
 * World distance of an occluder `steps` voxels along the major axis and (da, db) along the
 * two minor ones, given the spacings of those three axes.
 */
inline double ObscuranceOccluderDistance(
  double spacingMajor, double spacingMinorA, double spacingMinorB, int steps, int da, int db)
{
  const double dm = steps * spacingMajor;
  const double d1 = da * spacingMinorA;
  const double d2 = db * spacingMinorB;
  return std::sqrt(dm * dm + d1 * d1 + d2 * d2);
}

/**
 * rho(d) for d <= dmax, by the filters' DistanceFunction values (0 AllOrNothing, 1 Linear,
 * 2 Exponential, 3 SquareRoot).  Callers handle d > dmax (no occluder within reach).
 */
inline double ObscuranceRho(int function, double d, double dmax)
{
  const double x = d / dmax;
  switch (function)
  {
    case 0:
      return 0.0;
    case 1:
      return x;
    case 2:
      return 1.0 - std::exp(-x);
    default:
      return std::sqrt(x);
  }
}

#endif
