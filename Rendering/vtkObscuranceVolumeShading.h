// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkObscuranceVolumeShading
 * @brief   Obscurance shading for a vtkVolume drawn by vtkGPUVolumeRayCastMapper.
 *
 * Applies the obscurance-based illumination of Ruiz et al., "Obscurance-based Volume
 * Rendering Framework" (2008), section 5.1, to an existing VTK volume rendering, without a
 * forked mapper: the object uploads the obscurance (and, when present, the spectral
 * obscurance and the saliency) as 3D textures and installs vtkShaderProperty replacements
 * on the volume.  Set Volume (its mapper a vtkGPUVolumeRayCastMapper, or a
 * vtkSmartVolumeMapper that renders in GPU mode) and ObscuranceImage or ObscuranceConnection
 * (a one-component "Obscurance" array with the mapper input's dimensions, or on a coarser
 * grid that covers it); it installs itself on the next render.  Mode, Low, High, SaliencyThreshold
 * and SaliencyGain are uniforms: no shader rebuild.  Turning Enabled off, or clearing Volume or
 * ObscuranceImage, removes every replacement and uniform it added.  A set-up it cannot shade
 * (another mapper, mismatched grids, a missing array, a mapper that splits the volume into blocks)
 * is reported once with vtkErrorMacro, and the volume renders without obscurance until the
 * set-up is fixed (IsActive(), GetRefusalReason()).
 *
 * Details (the shading, rebuilds, requirements, limitations): Rendering/README.md
 *
 * @sa vtkImageObscurance vtkGPUVolumeRayCastMapper vtkShaderProperty
 */
#ifndef vtkObscuranceVolumeShading_h
#define vtkObscuranceVolumeShading_h

#include "vtkObject.h"
#include "vtkObscuranceRenderingModule.h" // for export macro
#include "vtkSystemIncludes.h"            // for VTK_LINEAR_INTERPOLATION

#include <string> // for std::string members

class vtkAlgorithmOutput;
class vtkImageData;
class vtkRenderer;
class vtkVolume;
class vtkWindow;

class VTKOBSCURANCERENDERING_EXPORT vtkObscuranceVolumeShading : public vtkObject
{
public:
  static vtkObscuranceVolumeShading* New();
  vtkTypeMacro(vtkObscuranceVolumeShading, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the obscurance changes a sample's colour.
  enum ShadingModes
  {
    Modulate = 0,      ///< shaded colour x O (eq. 5)
    Spectral = 1,      ///< shaded colour x RGB spectral obscurance (colour bleeding)
    ObscuranceOnly = 2 ///< the grey obscurance itself, with the volume's opacity (Fig. 5)
  };

  /**
   * How the saliency changes a sample's opacity (Multiply and ThresholdGain as in the CPU
   * saliency filter).  The off state is NoSaliency, not None: X11's headers define a None
   * macro, and None is a Python keyword.
   */
  enum SaliencyOpacityModes
  {
    NoSaliency = 0,   ///< saliency not used
    Multiply = 1,     ///< opacity x S
    ThresholdGain = 2 ///< 0 where S < threshold, min(1, opacity x gain) elsewhere
  };

  ///@{
  /**
   * The volume to shade.  Its mapper must be a vtkGPUVolumeRayCastMapper or a
   * vtkSmartVolumeMapper (its GPU mapper is used); a mapper set later is picked up.
   * Default none.
   */
  virtual void SetVolume(vtkVolume* volume);
  vtkGetObjectMacro(Volume, vtkVolume);
  ///@}

  ///@{
  /**
   * The obscurance image, e.g. vtkImageObscurance's output: a point array
   * ObscuranceArrayName (one component, in [0, 1]) with the dimensions of the mapper's input
   * (or on a grid that covers it, see the requirements above), and optionally
   * SpectralObscuranceArrayName (three components) and SaliencyArrayName. The image is read when it
   * (or its arrays) changed, at the start of the next frame: update the filter that produces it
   * first.  Default none.
   */
  virtual void SetObscuranceImage(vtkImageData* image);
  vtkGetObjectMacro(ObscuranceImage, vtkImageData);
  ///@}

  ///@{
  /**
   * The obscurance image as a pipeline connection, e.g.
   * `shading->SetObscuranceConnection(obscurance->GetOutputPort())`: the producer is updated
   * at the start of every frame, so the shading follows an upstream change without a manual
   * Update().  When set, it is used instead of ObscuranceImage; its output must be a
   * vtkImageData (a failed update, or another type, is refused).  Default none.
   */
  virtual void SetObscuranceConnection(vtkAlgorithmOutput* output);
  vtkAlgorithmOutput* GetObscuranceConnection();
  ///@}

  ///@{
  /**
   * An image holding the saliency (point array SaliencyArrayName, one component in [0, 1],
   * the volume's dimensions), e.g. the saliency filter's output.  When not set, the
   * SaliencyArrayName array of ObscuranceImage is used if it has one.  Default none.
   */
  virtual void SetSaliencyImage(vtkImageData* image);
  vtkGetObjectMacro(SaliencyImage, vtkImageData);
  ///@}

  ///@{
  /// The saliency image as a pipeline connection, updated before each frame (see
  /// SetObscuranceConnection).  When set, it is used instead of SaliencyImage.  Default none.
  virtual void SetSaliencyConnection(vtkAlgorithmOutput* output);
  vtkAlgorithmOutput* GetSaliencyConnection();
  ///@}

  ///@{
  /**
   * The renderer that draws Volume.  Needed only when the volume is drawn inside another
   * prop (a vtkLODProp3D, ParaView's vtkPVLODVolume) rather than added to a renderer itself;
   * by default (none) the renderer among the volume's consumers whose window is current.
   */
  virtual void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();
  ///@}

  ///@{
  /// Array names.  Defaults "Obscurance", "SpectralObscurance" and "Saliency".
  vtkSetStdStringFromCharMacro(ObscuranceArrayName);
  vtkGetCharFromStdStringMacro(ObscuranceArrayName);
  vtkSetStdStringFromCharMacro(SpectralObscuranceArrayName);
  vtkGetCharFromStdStringMacro(SpectralObscuranceArrayName);
  vtkSetStdStringFromCharMacro(SaliencyArrayName);
  vtkGetCharFromStdStringMacro(SaliencyArrayName);
  ///@}

  ///@{
  /**
   * How the obscurance textures are sampled: VTK_LINEAR_INTERPOLATION (the default) or
   * VTK_NEAREST_INTERPOLATION.  Independent of the volume property's interpolation: a label
   * volume drawn with nearest interpolation still gets a smooth obscurance, and its surface
   * samples blend the obscurance of the voxels on both sides of the boundary.
   */
  vtkSetClampMacro(InterpolationType, int, VTK_NEAREST_INTERPOLATION, VTK_LINEAR_INTERPOLATION);
  vtkGetMacro(InterpolationType, int);
  void SetInterpolationTypeToNearest() { this->SetInterpolationType(VTK_NEAREST_INTERPOLATION); }
  void SetInterpolationTypeToLinear() { this->SetInterpolationType(VTK_LINEAR_INTERPOLATION); }
  ///@}

  ///@{
  /**
   * On (the default): shade the volume with obscurance.  Off: every shader replacement and
   * uniform this object added is removed and the volume renders as without it.
   */
  vtkSetMacro(Enabled, bool);
  vtkGetMacro(Enabled, bool);
  vtkBooleanMacro(Enabled, bool);
  ///@}

  ///@{
  /// The shading mode.  Default Modulate.  A uniform: switching needs no shader rebuild.
  vtkSetClampMacro(Mode, int, Modulate, ObscuranceOnly);
  vtkGetMacro(Mode, int);
  void SetModeToModulate() { this->SetMode(Modulate); }
  void SetModeToSpectral() { this->SetMode(Spectral); }
  void SetModeToObscuranceOnly() { this->SetMode(ObscuranceOnly); }
  const char* GetModeAsString();
  ///@}

  ///@{
  /**
   * Off (the default): the whole shaded colour is multiplied by the obscurance (eq. 5).
   * On: only VTK's ambient term is (see the class description).  Changing it rebuilds the
   * shader once.
   */
  vtkSetMacro(AmbientOnly, bool);
  vtkGetMacro(AmbientOnly, bool);
  vtkBooleanMacro(AmbientOnly, bool);
  ///@}

  ///@{
  /**
   * Low and High thresholds of section 5.1, in [0, 1] with Low <= High.  Defaults 0 and 1
   * (obscurance unchanged).  Each setter clamps its value to [0, 1] and to the other
   * threshold (SetLow never moves High, SetHigh never moves Low); SetLowHigh sets both
   * (High clamped to [0, 1] first, then Low to [0, High]).  A NaN is ignored (with a
   * warning).  Uniforms: no shader rebuild.
   */
  virtual void SetLow(double low);
  vtkGetMacro(Low, double);
  virtual void SetHigh(double high);
  vtkGetMacro(High, double);
  void SetLowHigh(double low, double high);
  ///@}

  ///@{
  /**
   * How the saliency scales the opacity.  Default NoSaliency.  Multiply and ThresholdGain need a
   * saliency array (SaliencyImage, or ObscuranceImage's SaliencyArrayName array); without
   * one they have no effect (with a warning).  Leaving or entering NoSaliency rebuilds the
   * shader; Multiply <-> ThresholdGain does not.
   */
  vtkSetClampMacro(SaliencyOpacityMode, int, NoSaliency, ThresholdGain);
  vtkGetMacro(SaliencyOpacityMode, int);
  void SetSaliencyOpacityModeToNone() { this->SetSaliencyOpacityMode(NoSaliency); }
  void SetSaliencyOpacityModeToMultiply() { this->SetSaliencyOpacityMode(Multiply); }
  void SetSaliencyOpacityModeToThresholdGain() { this->SetSaliencyOpacityMode(ThresholdGain); }
  const char* GetSaliencyOpacityModeAsString();
  ///@}

  ///@{
  /// ThresholdGain: samples with saliency below it become transparent.  Default 0.2, [0, 1].
  vtkSetClampMacro(SaliencyThreshold, double, 0.0, 1.0);
  vtkGetMacro(SaliencyThreshold, double);
  ///@}

  ///@{
  /// ThresholdGain: opacity factor of the other samples.  Default 1, clamped to [0, 1000].
  vtkSetClampMacro(SaliencyGain, double, 0.0, 1000.0);
  vtkGetMacro(SaliencyGain, double);
  ///@}

  /**
   * True while the obscurance is applied: after a frame in which every requirement held
   * and the replacements were installed.  False before the first frame, when disabled, or
   * after a refusal (see the class description).
   */
  bool IsActive() const;

  /// The reason of the last refusal, empty when none.
  const char* GetRefusalReason() const;

  /// Release the textures (called by VTK when the window goes away; safe to call anytime).
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkObscuranceVolumeShading();
  ~vtkObscuranceVolumeShading() override;

  vtkVolume* Volume = nullptr;
  vtkImageData* ObscuranceImage = nullptr;
  vtkImageData* SaliencyImage = nullptr;
  // The filters' names (vtkImageObscurance, vtkImageSaliency), set by the constructor.
  std::string ObscuranceArrayName;
  std::string SpectralObscuranceArrayName;
  std::string SaliencyArrayName;
  int InterpolationType = VTK_LINEAR_INTERPOLATION;
  bool Enabled = true;
  int Mode = Modulate;
  bool AmbientOnly = false;
  double Low = 0.0;
  double High = 1.0;
  int SaliencyOpacityMode = NoSaliency;
  double SaliencyThreshold = 0.2;
  double SaliencyGain = 1.0;

private:
  vtkObscuranceVolumeShading(const vtkObscuranceVolumeShading&) = delete;
  void operator=(const vtkObscuranceVolumeShading&) = delete;

  void OnVolumeModified(vtkObject*, unsigned long, void*);
  void OnRenderStart(vtkObject*, unsigned long, void*);
  void OnRenderEnd(vtkObject*, unsigned long, void*);
  /// The images of this frame: from the connections when set (updated), else as given.
  bool UpdateImages(vtkImageData*& obscurance, vtkImageData*& saliency);
  /// The mode and thresholds, and the texture units, as custom uniforms of this frame.
  void SetFrameUniforms(bool spectral, bool saliency);
  void UpdateObservers();
  /// Removes every replacement and uniform this object added.
  void Uninstall();
  /// Reports `why` (once per reason) and renders without obscurance.
  void Refuse(const std::string& why);

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
