// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The input flags of the obscurance program, in one place for every program: --input FILE
// and the DICOM and raw options, read into vtkObscuranceVolumeReader, so that the viewer and
// the examples read what the program reads, with the same flags and the same messages.
//
//   ObscuranceInputOptions input;
//   ObscuranceArgumentParser parser;  // the project's one parser
//   input.AddTo(parser);               // its flags, next to the program's own
//   vtkSmartPointer<vtkImageData> volume = input.Read(error);  // null: error says why
//
// The flags (ObscuranceInputOptions.cxx) need no VTK module beyond CommonCore, so that the
// fuzzer of the obscurance program's parser compiles them alone; the reading is in
// ObscuranceInputOptionsRead.cxx.
#ifndef ObscuranceInputOptions_h
#define ObscuranceInputOptions_h

#include "ObscuranceArgumentParser.h" // AddTo()
#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;
class vtkObscuranceVolumeReader;

struct ObscuranceInputOptions
{
  std::string Input;       ///< a file or DICOM folder; empty: none given
  std::string DICOMSeries; ///< a DICOM folder's series: its number or UID; empty: the only one

  // Raw input (given by --raw-dims).
  bool Raw = false;
  int RawDimensions[3] = { 0, 0, 0 };
  std::string RawType = "uint8";
  double RawSpacing[3] = { 1.0, 1.0, 1.0 };
  double RawOrigin[3] = { 0.0, 0.0, 0.0 };
  bool RawBigEndian = false;
  long long RawHeaderBytes = 0;
  /// The last of --raw-type, -spacing, -origin, -endian, -header-bytes given (empty: none),
  /// for the obscurance program's message when --raw-dims is missing.
  std::string RawDetailFlag;

  /**
   * Registers the input flags on the project's parser: --input FILE, --dicom-series S and
   * --raw-dims/-type/-spacing/-origin/-endian/-header-bytes, checked as the obscurance
   * program checks them.  A plain argument is the input too (once).  `parser` must outlive
   * its Parse().
   */
  void AddTo(ObscuranceArgumentParser& parser);

  /// The usage lines of these flags, for the examples' and the viewer's --help.
  static const char* Help();

  /// A reader configured from the flags, not yet updated, for a pipeline that updates it
  /// piece by piece (the MPI example); its errors go to GetErrorMessage() only.
  vtkSmartPointer<vtkObscuranceVolumeReader> MakeReader() const;

  /// Reads Input; null with `error` set (one line naming the file) when it cannot.
  /// `format`, when given, gets the reader's format name ("DICOM", "VTK XML image", ...).
  vtkSmartPointer<vtkImageData> Read(std::string& error, std::string* format = nullptr) const;
};

#endif
