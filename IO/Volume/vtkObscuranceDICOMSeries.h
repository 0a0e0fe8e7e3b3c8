// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkObscuranceVolumeReader's DICOM half (private): finds one series in a folder with
// vtkDICOMDirectory, checks it slice by slice and opens it with vtkDICOMReader.  Also the
// small error catcher that both halves use to turn VTK's error events into one line.
#ifndef vtkObscuranceDICOMSeries_h
#define vtkObscuranceDICOMSeries_h

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageReader2;
class vtkObject;

/// Keeps the first error (and every warning) raised by the objects it watches, without the
/// "ERROR: In file, line N / vtkClass (0x...):" prefix, so that VTK prints nothing itself.
class vtkObscuranceErrorCatcher
{
public:
  vtkObscuranceErrorCatcher();
  void Watch(vtkObject* object);
  /// The first error since the last call (then forgotten); empty when none.
  std::string TakeError();
  /// Every warning since the last call (then forgotten).
  std::vector<std::string> TakeWarnings();

private:
  vtkNew<vtkCallbackCommand> Callback;
  std::string Error;
  std::vector<std::string> Warnings;
};

class vtkObscuranceDICOMSeries
{
public:
  /**
   * Opens one series of `folder`: `choice` is empty (the folder must hold one series), a
   * 1-based number or a SeriesInstanceUID.  Every file of the series is parsed, the slices
   * are sorted by position and their spacing checked (a gap is a missing or unreadable
   * slice), and the returned vtkDICOMReader has its information up to date, rows in the
   * files' order (top-down, so that index (i, j, k) is column i, row j of slice k).
   * On failure returns null and sets `error`, a line starting with the folder's name.
   */
  static vtkSmartPointer<vtkImageReader2> Open(const std::string& folder, const std::string& choice,
    std::string& error, std::string& description, std::vector<std::string>& warnings);

  /**
   * The patient geometry of an opened reader: world = origin + direction * (ijk * spacing),
   * in DICOM patient coordinates (LPS, millimetres); direction is row-major.
   */
  static void Geometry(vtkImageReader2* reader, double origin[3], double direction[9]);
};

#endif
