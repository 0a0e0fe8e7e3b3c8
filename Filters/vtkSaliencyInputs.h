// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkSaliencyInputs.h
 * @brief  The two inputs of vtkImageSaliencyOpacity and vtkViewpointSaliency, handled once.
 *
 * Private to Obscurance::Filters.  Port 0 is the volume (array 0: its point scalars, of
 * which InputComponent is used); port 1, optional, is the saliency image (array 1: the
 * point array "Saliency").  Without a port 1 connection the saliency array is looked up on
 * the volume itself (a vtkImageSaliency output carries both).
 */
#ifndef vtkSaliencyInputs_h
#define vtkSaliencyInputs_h

#include "obscurance/Saliency.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSetGet.h"

#include <algorithm>

namespace vtkSaliencyInputs
{
/// The port of the saliency image.
constexpr int SaliencyPort = 1;

/// The default input arrays: the volume's point scalars and the point array "Saliency".
inline void SelectDefaultArrays(vtkAlgorithm* self)
{
  self->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  self->SetInputArrayToProcess(
    1, SaliencyPort, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, obscurance::SaliencyArrayName);
}

/// FillInputPortInformation: two images, the saliency one optional.
inline int FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == SaliencyPort)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

/**
 * Checks the arrays RequestData got for ports 0 and 1 (GetInputArrayToProcess(0, ...) and
 * (1, ...)): the volume's scalars with `component`, the saliency with one component.
 * Reports the first problem as an error of `self`.
 */
inline bool ValidateArrays(
  vtkAlgorithm* self, vtkDataArray* scalars, int component, vtkDataArray* saliency)
{
  if (!scalars)
  {
    vtkErrorWithObjectMacro(
      self, "No volume scalars (set point scalars or SetInputArrayToProcess(0, ...))");
    return false;
  }
  if (component >= scalars->GetNumberOfComponents())
  {
    vtkErrorWithObjectMacro(self,
      "InputComponent " << component << " does not exist: the array has "
                        << scalars->GetNumberOfComponents() << " components");
    return false;
  }
  if (!saliency)
  {
    const char* name = self->GetInputArrayInformation(1)->Get(vtkDataObject::FIELD_NAME());
    vtkErrorWithObjectMacro(self,
      "No saliency array '"
        << (name ? name : "")
        << "' (connect vtkImageSaliency's output with SetSaliencyInputConnection)");
    return false;
  }
  if (saliency->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(
      self, "The saliency array must have 1 component, not " << saliency->GetNumberOfComponents());
    return false;
  }
  return true;
}

/**
 * The output and the two images of a RequestData call (the saliency image is the volume
 * when port 1 is not connected), the output initialised.  Reports an error of `self` and
 * returns false when one is missing.
 */
template <typename Output>
bool Get(vtkAlgorithm* self, vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  Output*& output, vtkImageData*& volume, vtkImageData*& saliency)
{
  output = Output::GetData(outputVector);
  volume = vtkImageData::GetData(inputVector[0]);
  saliency = inputVector[SaliencyPort]->GetNumberOfInformationObjects() > 0
    ? vtkImageData::GetData(inputVector[SaliencyPort])
    : volume;
  if (!output || !volume || !saliency)
  {
    vtkErrorWithObjectMacro(
      self, "The inputs must be vtkImageData (the volume, and optionally the saliency)");
    return false;
  }
  output->Initialize();
  return true;
}
}

/**
 * The members both saliency filters define alike, for their .cxx file (as
 * vtkCxxSetObjectMacro): vtkStandardNewMacro, SetOpacityTransferFunction, the constructor
 * (two ports, the default arrays), the destructor, GetMTime (the opacity function's counts),
 * SetSaliencyInputConnection / SetSaliencyInputData and FillInputPortInformation.
 */
#define vtkSaliencyInputsCxxMacro(thisClass)                                                       \
  vtkStandardNewMacro(thisClass);                                                                  \
  vtkCxxSetObjectMacro(thisClass, OpacityTransferFunction, vtkPiecewiseFunction);                  \
  thisClass::thisClass()                                                                           \
  {                                                                                                \
    this->SetNumberOfInputPorts(2);                                                                \
    vtkSaliencyInputs::SelectDefaultArrays(this);                                                  \
  }                                                                                                \
  thisClass::~thisClass()                                                                          \
  {                                                                                                \
    this->SetOpacityTransferFunction(nullptr);                                                     \
  }                                                                                                \
  vtkMTimeType thisClass::GetMTime()                                                               \
  {                                                                                                \
    vtkMTimeType time = this->Superclass::GetMTime();                                              \
    return this->OpacityTransferFunction                                                           \
      ? std::max(time, this->OpacityTransferFunction->GetMTime())                                  \
      : time;                                                                                      \
  }                                                                                                \
  void thisClass::SetSaliencyInputConnection(vtkAlgorithmOutput* output)                           \
  {                                                                                                \
    this->SetInputConnection(vtkSaliencyInputs::SaliencyPort, output);                             \
  }                                                                                                \
  void thisClass::SetSaliencyInputData(vtkDataObject* data)                                        \
  {                                                                                                \
    this->SetInputData(vtkSaliencyInputs::SaliencyPort, data);                                     \
  }                                                                                                \
  int thisClass::FillInputPortInformation(int port, vtkInformation* info)                          \
  {                                                                                                \
    return vtkSaliencyInputs::FillInputPortInformation(port, info);                                \
  }

#endif
