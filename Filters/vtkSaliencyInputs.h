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

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkSetGet.h"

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
    1, SaliencyPort, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Saliency");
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

/// The two images of a RequestData call (the saliency one is the volume when port 1 is not
/// connected); reports an error of `self` and returns false when either is missing.
struct Images
{
  vtkImageData* Volume = nullptr;
  vtkImageData* Saliency = nullptr;

  bool Get(vtkAlgorithm* self, vtkInformationVector** inputVector)
  {
    this->Volume = vtkImageData::GetData(inputVector[0]);
    this->Saliency = inputVector[SaliencyPort]->GetNumberOfInformationObjects() > 0
      ? vtkImageData::GetData(inputVector[SaliencyPort])
      : this->Volume;
    if (!this->Volume || !this->Saliency)
    {
      vtkErrorWithObjectMacro(
        self, "The inputs must be vtkImageData (the volume, and optionally the saliency)");
      return false;
    }
    return true;
  }
};
}

#endif
