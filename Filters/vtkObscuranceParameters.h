// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscuranceParameters.h
 * @brief  The parameters vtkImageObscurance and vtkSparseImageObscurance share, handled once.
 *
 * Private to Obscurance::Filters.  Both filters compute the same obscurance, so their common
 * parameters (declared by vtkObscuranceParameterMacros.h: NumberOfDirections, MaxDistance
 * and AutomaticMaxDistance, DistanceFunction, DensityMode with its OpacityTransferFunction,
 * InputComponent) are defined (vtkObscuranceParametersCxxMacro), resolved, named and checked
 * here: a new check or a fix lands in both.
 */
#ifndef vtkObscuranceParameters_h
#define vtkObscuranceParameters_h

#include "obscurance/Directions.h"
#include "obscurance/Settings.h"

#include "vtkDataArray.h"
#include "vtkIndent.h"
#include "vtkObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSetGet.h"

#include <algorithm>
#include <cmath>

namespace vtkObscuranceParameters
{
/// The rho function's name, for GetDistanceFunctionAsString and PrintSelf.
inline const char* DistanceFunctionName(int function)
{
  return obscurance::DistanceFunctionName(function);
}

/// The automatic MaxDistance (obscurance::AutomaticMaxDistance).
inline double AutomaticMaxDistance(const double spacing[3])
{
  return obscurance::AutomaticMaxDistance(spacing);
}

/// MaxDistance for `spacing`, resolving the automatic default.
inline double ResolveMaxDistance(bool automatic, double maxDistance, const double spacing[3])
{
  return automatic ? AutomaticMaxDistance(spacing) : maxDistance;
}

/// SetMaxDistance of a filter's `maxDistance` and `automatic` members: an explicit distance
/// turns AutomaticMaxDistance off.
inline void SetMaxDistance(vtkObject* self, double& maxDistance, bool& automatic, double dmax)
{
  if (maxDistance != dmax || automatic)
  {
    maxDistance = dmax;
    automatic = false;
    self->Modified();
  }
}

/// Checks that `spacing` (of the `what` image) is positive and finite, as every filter here
/// needs; reports a problem as an error of `self`.
inline bool ValidateSpacing(vtkObject* self, const double spacing[3], const char* what)
{
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !std::isfinite(spacing[j]))
    {
      vtkErrorWithObjectMacro(self, << what << " spacing must be positive and finite, got ("
                                    << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
                                    << ")");
      return false;
    }
  }
  return true;
}

/**
 * The checks of the shared parameters that do not need the input array, for the input
 * `spacing`; reports the first problem as an error of `self`.
 */
template <typename Filter>
bool Validate(Filter* self, const double spacing[3])
{
  if (!obscurance::IsValidDirectionCount(self->GetNumberOfDirections()))
  {
    vtkErrorWithObjectMacro(self,
      "NumberOfDirections must be " << obscurance::DirectionCountsText() << ", not "
                                    << self->GetNumberOfDirections());
    return false;
  }
  if (!ValidateSpacing(self, spacing, "Input"))
  {
    return false;
  }
  const double dmax =
    ResolveMaxDistance(self->GetAutomaticMaxDistance(), self->GetMaxDistance(), spacing);
  if (!(dmax > 0.0) || !std::isfinite(dmax))
  {
    vtkErrorWithObjectMacro(self, "MaxDistance must be positive and finite, got " << dmax);
    return false;
  }
  if (self->GetDensityMode() == Filter::Opacity && !self->GetOpacityTransferFunction())
  {
    vtkErrorWithObjectMacro(self, "DensityMode is Opacity but no OpacityTransferFunction is set");
    return false;
  }
  if (self->GetInputComponent() < 0)
  {
    vtkErrorWithObjectMacro(
      self, "InputComponent must be non-negative, got " << self->GetInputComponent());
    return false;
  }
  return true;
}

/// Checks that the input array exists, has the component asked for and one tuple per voxel.
template <typename Filter>
bool ValidateInputArray(Filter* self, vtkDataArray* scalars, vtkIdType voxels)
{
  if (!scalars)
  {
    vtkErrorWithObjectMacro(
      self, "No input array to process (set point scalars or SetInputArrayToProcess)");
    return false;
  }
  if (self->GetInputComponent() >= scalars->GetNumberOfComponents())
  {
    vtkErrorWithObjectMacro(self,
      "InputComponent " << self->GetInputComponent() << " does not exist: the array '"
                        << (scalars->GetName() ? scalars->GetName() : "") << "' has "
                        << scalars->GetNumberOfComponents() << " components");
    return false;
  }
  if (scalars->GetNumberOfTuples() != voxels)
  {
    vtkErrorWithObjectMacro(self, "The input array must have one tuple per point");
    return false;
  }
  return true;
}

/// PrintSelf of the shared parameters, in the order of the filters' headers.
template <typename Filter>
void Print(Filter* self, ostream& os, vtkIndent indent)
{
  os << indent << "NumberOfDirections: " << self->GetNumberOfDirections() << "\n";
  os << indent << "MaxDistance: " << self->GetMaxDistance() << "\n";
  os << indent << "AutomaticMaxDistance: " << (self->GetAutomaticMaxDistance() ? "On" : "Off")
     << "\n";
  os << indent << "DistanceFunction: " << self->GetDistanceFunctionAsString() << "\n";
  os << indent
     << "DensityMode: " << (self->GetDensityMode() == Filter::Opacity ? "Opacity" : "Intensity")
     << "\n";
  os << indent << "OpacityTransferFunction: " << self->GetOpacityTransferFunction() << "\n";
  os << indent << "InputComponent: " << self->GetInputComponent() << "\n";
}

/// GetMTime of a filter that reads transfer functions: theirs count too (null ones do not).
template <typename... Functions>
vtkMTimeType WithFunctions(vtkMTimeType time, Functions*... functions)
{
  for (vtkObject* function : { static_cast<vtkObject*>(functions)... })
  {
    if (function)
    {
      time = std::max(time, function->GetMTime());
    }
  }
  return time;
}
}

/**
 * The shared parameters' methods, for the filter's .cxx file (as vtkCxxSetObjectMacro):
 * SetOpacityTransferFunction, SetMaxDistance (an explicit distance turns
 * AutomaticMaxDistance off), GetDistanceFunctionAsString and ResolveMaxDistance.
 */
#define vtkObscuranceParametersCxxMacro(thisClass)                                                 \
  vtkCxxSetObjectMacro(thisClass, OpacityTransferFunction, vtkPiecewiseFunction);                  \
  void thisClass::SetMaxDistance(double dmax)                                                      \
  {                                                                                                \
    vtkObscuranceParameters::SetMaxDistance(                                                       \
      this, this->MaxDistance, this->AutomaticMaxDistance, dmax);                                  \
  }                                                                                                \
  const char* thisClass::GetDistanceFunctionAsString()                                             \
  {                                                                                                \
    return vtkObscuranceParameters::DistanceFunctionName(this->DistanceFunction);                  \
  }                                                                                                \
  double thisClass::ResolveMaxDistance(const double spacing[3]) const                              \
  {                                                                                                \
    return vtkObscuranceParameters::ResolveMaxDistance(                                            \
      this->AutomaticMaxDistance, this->MaxDistance, spacing);                                     \
  }

#endif
