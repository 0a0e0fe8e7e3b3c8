// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef ObscuranceViewerScene_h
#define ObscuranceViewerScene_h

#include "vtkSmartPointer.h"

#include <string>

struct ObscuranceViewerOptions;
class vtkColorTransferFunction;
class vtkImageData;
class vtkPiecewiseFunction;

/**
 * @brief What the viewer shows: the volume's range and its transfer-function defaults.
 *
 * The opacity is the sliders' form: 0 up to the threshold, a linear ramp over the window,
 * then MaxOpacity; the colours are a preset's or a phantom's own.
 */
struct ObscuranceViewerScene
{
  std::string Preset; // cube, spheres, vessels (the phantoms' own) or a preset's name
  double Range[2] = { 0.0, 255.0 };
  double Threshold = 40.0;
  double Window = 60.0;
  double MaxOpacity = 0.8;
  bool PatientAxes = false; // a DICOM series: z is the patient's head, -y the front

  /**
   * Reads the input (or generates the phantom) of `options` and sets the scene's defaults
   * for it; false, with a message on stderr, when there is nothing to render.
   */
  bool Load(const ObscuranceViewerOptions& options, vtkSmartPointer<vtkImageData>& volume);

  void FillColours(vtkColorTransferFunction* colour) const;

  /**
   * Opacity: 0 up to the threshold, a linear ramp over the window, then MaxOpacity.  Every
   * node lies within the scalar range and no two are closer than 1e-3 of it: VTK sizes the
   * opacity lookup texture by the smallest node spacing, and a node at Range[1] + 1e-6 (a
   * threshold plus window beyond the data's maximum) asked for 268,435,456 texels.
   */
  void FillOpacity(double threshold, double window, vtkPiecewiseFunction* opacity) const;

private:
  void RampFromPreset();
};

#endif
