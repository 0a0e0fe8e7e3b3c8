// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkObscuranceVolumeRepresentation
 * @brief   ParaView's "Obscurance Volume": image volume rendering shaded by obscurance.
 *
 * The "Volume" representation of image data (vtkImageVolumeRepresentation), with
 * vtkObscuranceVolumeShading on the volume its mapper renders: the shading reads the
 * obscurance (and, when present, spectral obscurance and saliency) from point arrays of the
 * represented image, e.g. the output of the plugin's Obscurance filter with its input arrays
 * passed.  Every parameter of the shading is a property: Mode, Low, High, AmbientOnly,
 * SaliencyOpacityMode, SaliencyThreshold, SaliencyGain and the array names.
 *
 * ParaView 5.11 renders the volume of a vtkPVLODVolume through an inner vtkVolume of a
 * vtkLODProp3D, and the shader properties of the outer one never reach the mapper; this
 * representation attaches the shading to the inner volume and names the view's renderer.
 * Its mapper is a vtkSmartVolumeMapper (ParaView's default vtkMultiBlockVolumeMapper makes
 * its GPU mappers only while rendering): the representation takes vtkImageData only.
 *
 * When the shading cannot apply (a missing or mismatched array, a CPU rendering mode), the
 * volume renders as the plain "Volume" representation, and the reason is reported once
 * through ParaView's output messages and by GetShadingRefusalReason().
 *
 * The setters change the shading only: no property of it re-executes the pipeline.
 *
 * @sa vtkObscuranceVolumeShading vtkImageVolumeRepresentation
 */
#ifndef vtkObscuranceVolumeRepresentation_h
#define vtkObscuranceVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "vtkObscuranceParaViewRepresentationModule.h" // for export macro

#include "vtkNew.h" // for the shading

class vtkObscuranceVolumeShading;
class vtkRenderer;

class VTKOBSCURANCEPARAVIEWREPRESENTATION_EXPORT vtkObscuranceVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkObscuranceVolumeRepresentation* New();
  vtkTypeMacro(vtkObscuranceVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Forwarded to vtkObscuranceVolumeShading (see there for defaults and ranges).
  void SetObscuranceArrayName(const char* name);
  void SetSpectralObscuranceArrayName(const char* name);
  void SetSaliencyArrayName(const char* name);
  void SetObscuranceShading(bool enabled);
  void SetShadingMode(int mode);
  void SetLow(double low);
  void SetHigh(double high);
  void SetAmbientOnly(bool ambientOnly);
  void SetObscuranceInterpolation(int interpolation);
  void SetSaliencyOpacityMode(int mode);
  void SetSaliencyThreshold(double threshold);
  void SetSaliencyGain(double gain);
  ///@}

  /// The shading object (for tests and scripts that need more than the properties).
  vtkObscuranceVolumeShading* GetShading();

  /// True after a frame that the obscurance shaded.
  bool GetShadingActive();

  /// Why the last frame rendered without obscurance, empty when it did not.
  const char* GetShadingRefusalReason();

  int ProcessViewRequest(
    vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo) override;

protected:
  vtkObscuranceVolumeRepresentation();
  ~vtkObscuranceVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

private:
  vtkObscuranceVolumeRepresentation(const vtkObscuranceVolumeRepresentation&) = delete;
  void operator=(const vtkObscuranceVolumeRepresentation&) = delete;

  /// Points the shading at the volume the mapper renders, the view's renderer and the data.
  void AttachShading(vtkAlgorithmOutput* volumeProducer);

  vtkNew<vtkObscuranceVolumeShading> Shading;
  vtkRenderer* Renderer = nullptr; // the view's, while added to one (not reference counted)
};

#endif
