// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscuranceParameterMacros.h
 * @brief  The parameters vtkImageObscurance and vtkSparseImageObscurance share, declared once.
 *
 * The two filters compute the same obscurance, one dense (a vtkImageAlgorithm), one on the
 * active voxels only (a vtkPolyDataAlgorithm), so they cannot share a base class; they share
 * these macros instead (as VTK's classes share vtkSetGet.h's), and the Python and ParaView
 * wrappers see the expanded declarations.  A new parameter or a fix lands in both.
 *
 * vtkObscuranceParametersMacro() declares, in a class's public section:
 * - enum DistanceFunctions: how the distance d to the nearest occluder becomes a
 *   contribution rho: AllOrNothing = 0 (rho = 0, ambient occlusion), Linear = 1
 *   (d / dmax, vicinity shading), Exponential = 2 (1 - exp(-d / dmax)), SquareRoot = 3
 *   (sqrt(d / dmax));
 * - enum DensityModes: what is compared to decide occlusion: Intensity = 0 (the input
 *   scalar itself, independent of any transfer function), Opacity = 1 (the scalar's opacity
 *   under OpacityTransferFunction);
 * - NumberOfDirections: 12, 42, 162, 642 or 2562 (icosphere levels 0..4); any other value
 *   makes RequestData fail with an error.  Default 42 (vtkImageObscurance's static
 *   GetDefaultNumberOfDirections and IsValidNumberOfDirections give the core's).  From
 *   the rendered images' error (docs/error-vs-runtime.md): 42 while editing a transfer
 *   function (12 while a slider moves still puts the shadows in the right places), 162 for
 *   a final image;
 * - MaxDistance: dmax in world units, positive and finite (anything else makes RequestData
 *   fail with an error); setting it turns AutomaticMaxDistance off;
 * - AutomaticMaxDistance: on (the default), MaxDistance is 64 times the input's smallest
 *   spacing, resolved when the pipeline runs (GetMaxDistance() then returns the value used);
 * - DistanceFunction: the rho function, default SquareRoot, clamped to the enum's range,
 *   with SetDistanceFunctionToX() and GetDistanceFunctionAsString();
 * - DensityMode: default Intensity, clamped, with SetDensityModeToX(); Opacity needs an
 *   OpacityTransferFunction (RequestData fails without one);
 * - OpacityTransferFunction: the scalar-to-opacity function of the Opacity mode (default
 *   none; its modification time counts in the filter's GetMTime);
 * - InputComponent: the component of the input array used as the scalar; default 0, must
 *   exist.
 *
 * vtkObscuranceParameterMembersMacro() declares, in the protected section, the members with
 * their defaults and ResolveMaxDistance(); vtkObscuranceParameters.h (private) defines the
 * methods (vtkObscuranceParametersCxxMacro) and their checks.
 */
#ifndef vtkObscuranceParameterMacros_h
#define vtkObscuranceParameterMacros_h

#include "vtkObscuranceFiltersModule.h" // for export macro
#include "vtkSetGet.h"

class vtkPiecewiseFunction;

/// The shared parameters' defaults, as the core defines them (obscurance/Settings.h).
namespace vtkObscuranceDefaults
{
VTKOBSCURANCEFILTERS_EXPORT int NumberOfDirections();
/// MaxDistance before an input resolves the automatic one: the automatic factor (spacing 1).
VTKOBSCURANCEFILTERS_EXPORT double MaxDistance();
VTKOBSCURANCEFILTERS_EXPORT int DistanceFunction();
}

// clang-format off
#define vtkObscuranceParametersMacro()                                                         \
  enum DistanceFunctions                                                                       \
  {                                                                                            \
    AllOrNothing = 0,                                                                          \
    Linear = 1,                                                                                \
    Exponential = 2,                                                                           \
    SquareRoot = 3                                                                             \
  };                                                                                           \
  enum DensityModes                                                                            \
  {                                                                                            \
    Intensity = 0,                                                                             \
    Opacity = 1                                                                                \
  };                                                                                           \
  vtkSetMacro(NumberOfDirections, int);                                                        \
  vtkGetMacro(NumberOfDirections, int);                                                        \
  virtual void SetMaxDistance(double dmax);                                                    \
  vtkGetMacro(MaxDistance, double);                                                            \
  vtkSetMacro(AutomaticMaxDistance, bool);                                                     \
  vtkGetMacro(AutomaticMaxDistance, bool);                                                     \
  vtkBooleanMacro(AutomaticMaxDistance, bool);                                                 \
  vtkSetClampMacro(DistanceFunction, int, AllOrNothing, SquareRoot);                           \
  vtkGetMacro(DistanceFunction, int);                                                          \
  void SetDistanceFunctionToAllOrNothing() { this->SetDistanceFunction(AllOrNothing); }        \
  void SetDistanceFunctionToLinear() { this->SetDistanceFunction(Linear); }                    \
  void SetDistanceFunctionToExponential() { this->SetDistanceFunction(Exponential); }          \
  void SetDistanceFunctionToSquareRoot() { this->SetDistanceFunction(SquareRoot); }            \
  const char* GetDistanceFunctionAsString();                                                   \
  vtkSetClampMacro(DensityMode, int, Intensity, Opacity);                                      \
  vtkGetMacro(DensityMode, int);                                                               \
  void SetDensityModeToIntensity() { this->SetDensityMode(Intensity); }                        \
  void SetDensityModeToOpacity() { this->SetDensityMode(Opacity); }                            \
  virtual void SetOpacityTransferFunction(vtkPiecewiseFunction*);                              \
  vtkGetObjectMacro(OpacityTransferFunction, vtkPiecewiseFunction);                            \
  vtkSetMacro(InputComponent, int);                                                            \
  vtkGetMacro(InputComponent, int)

#define vtkObscuranceParameterMembersMacro()                                                   \
  /* MaxDistance for the given spacing, resolving the automatic default. */                    \
  double ResolveMaxDistance(const double spacing[3]) const;                                    \
  int NumberOfDirections = vtkObscuranceDefaults::NumberOfDirections();                        \
  double MaxDistance = vtkObscuranceDefaults::MaxDistance();                                   \
  bool AutomaticMaxDistance = true;                                                            \
  int DistanceFunction = vtkObscuranceDefaults::DistanceFunction();                            \
  int DensityMode = Intensity;                                                                 \
  vtkPiecewiseFunction* OpacityTransferFunction = nullptr;                                     \
  int InputComponent = 0
// clang-format on

#endif
