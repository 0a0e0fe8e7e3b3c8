// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkSaliencyInputMacros.h
 * @brief  The inputs vtkImageSaliencyOpacity and vtkViewpointSaliency share, declared once.
 *
 * Both filters read a volume (port 0: array 0, component InputComponent, through
 * OpacityTransferFunction) and its saliency (port 1, optional, or the volume's own
 * "Saliency" array); they derive from different VTK algorithms, so they share these macros
 * (as VTK's classes share vtkSetGet.h's), and the wrappers see the expanded declarations.
 *
 * vtkSaliencyInputsMacro() declares, in a class's public section:
 * - OpacityTransferFunction: the scalar-to-opacity function, required (default none); its
 *   modification time counts in GetMTime (editing it re-executes the filter);
 * - InputComponent: the component of the volume's array used as the scalar; default 0,
 *   clamped to [0, VTK_INT_MAX], must exist;
 * - SetSaliencyInputConnection / SetSaliencyInputData: the saliency image (port 1,
 *   optional: without it the volume must carry the array).
 *
 * vtkSaliencyInputMembersMacro() declares, in the protected section, the members and
 * FillInputPortInformation; vtkSaliencyInputs.h (private) defines the methods
 * (vtkSaliencyInputsCxxMacro) and the checks of the arrays.
 */
#ifndef vtkSaliencyInputMacros_h
#define vtkSaliencyInputMacros_h

#include "vtkSetGet.h"

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkInformation;
class vtkPiecewiseFunction;

// clang-format off
#define vtkSaliencyInputsMacro()                                                               \
  vtkMTimeType GetMTime() override;                                                            \
  virtual void SetOpacityTransferFunction(vtkPiecewiseFunction*);                              \
  vtkGetObjectMacro(OpacityTransferFunction, vtkPiecewiseFunction);                            \
  vtkSetClampMacro(InputComponent, int, 0, VTK_INT_MAX);                                       \
  vtkGetMacro(InputComponent, int);                                                            \
  void SetSaliencyInputConnection(vtkAlgorithmOutput* output);                                 \
  void SetSaliencyInputData(vtkDataObject* data)

#define vtkSaliencyInputMembersMacro()                                                         \
  int FillInputPortInformation(int port, vtkInformation* info) override;                       \
  vtkPiecewiseFunction* OpacityTransferFunction = nullptr;                                     \
  int InputComponent = 0
// clang-format on

#endif
