// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObscuranceVolumeReader
 * @brief Reads a volume from any format the project's programs accept, into vtkImageData.
 *
 * One reader for the `obscurance` program, the viewer and the examples, so that every one of
 * them reads the same formats the same way: `.vti`, `.pvti`, `.mha`/`.mhd`, `.nrrd`/`.nhdr`
 * and `.vdb` (in builds with the Obscurance::IO module), chosen by the file's extension; raw
 * voxels when RawDimensions is set; a DICOM folder through vtk-dicom, its patient geometry
 * carried as the image's origin and direction matrix, refused when a slice is damaged or
 * missing.  On failure the output is empty, the algorithm's ErrorCode is set and
 * GetErrorMessage() gives one line that starts with the file or folder name:
 * @code
 * vtkNew<vtkObscuranceVolumeReader> reader;
 * reader->SetFileName("ct-folder");
 * reader->Update();
 * if (reader->GetErrorMessage()[0]) { std::cerr << reader->GetErrorMessage() << "\n"; }
 * @endcode
 *
 * Details (each format, DICOM series and geometry, errors): docs/dicom.md
 *
 * @sa vtkDICOMReader, vtkDICOMDirectory, vtkXMLImageDataReader, vtkImageReader2
 */
#ifndef vtkObscuranceVolumeReader_h
#define vtkObscuranceVolumeReader_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceIOVolumeModule.h" // For export macro

#include <memory> // For std::unique_ptr
#include <string> // For the private helpers

class VTKOBSCURANCEIOVOLUME_EXPORT vtkObscuranceVolumeReader : public vtkImageAlgorithm
{
public:
  static vtkObscuranceVolumeReader* New();
  vtkTypeMacro(vtkObscuranceVolumeReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file, or the DICOM folder, to read. Default: none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Raw input: voxels per axis, each at least 1. Default 0,0,0: the file is not raw (its
   * format comes from its extension, or it is a DICOM folder).
   */
  vtkSetVector3Macro(RawDimensions, int);
  vtkGetVector3Macro(RawDimensions, int);
  ///@}

  ///@{
  /**
   * Raw input: the voxel type, one of VTK_UNSIGNED_CHAR (default), VTK_SIGNED_CHAR,
   * VTK_UNSIGNED_SHORT, VTK_SHORT, VTK_UNSIGNED_INT, VTK_INT, VTK_FLOAT, VTK_DOUBLE.
   * SetRawScalarTypeFromName takes uint8, int8, uint16, int16, uint32, int32, float32 or
   * float64 and returns false (changing nothing) for any other name.
   */
  vtkSetMacro(RawScalarType, int);
  vtkGetMacro(RawScalarType, int);
  bool SetRawScalarTypeFromName(const char* name);
  ///@}

  ///@{
  /**
   * Raw input: voxel size (default 1,1,1, positive) and origin (default 0,0,0).
   */
  vtkSetVector3Macro(RawSpacing, double);
  vtkGetVector3Macro(RawSpacing, double);
  vtkSetVector3Macro(RawOrigin, double);
  vtkGetVector3Macro(RawOrigin, double);
  ///@}

  ///@{
  /**
   * Raw input: big-endian voxels (default false: little endian) and the number of bytes to
   * skip at the start of the file (default 0, at least 0). The file's first row is y = 0.
   */
  vtkSetMacro(RawBigEndian, bool);
  vtkGetMacro(RawBigEndian, bool);
  vtkBooleanMacro(RawBigEndian, bool);
  vtkSetClampMacro(RawHeaderBytes, vtkTypeInt64, 0, VTK_TYPE_INT64_MAX);
  vtkGetMacro(RawHeaderBytes, vtkTypeInt64);
  ///@}

  ///@{
  /**
   * DICOM: which series of a folder to read, by its number in the list the error message
   * gives (1, 2, ...) or by its SeriesInstanceUID. Default: none, which reads the folder's
   * only series and refuses a folder that holds several (the message lists them).
   */
  vtkSetStringMacro(DICOMSeries);
  vtkGetStringMacro(DICOMSeries);
  ///@}

  /**
   * After an update: what was read ("VTK XML image", "MetaImage", "NRRD", "OpenVDB",
   * "DICOM", "raw"), empty before a format was recognised.
   */
  const char* GetFormatName();

  /**
   * After an update: why it failed, in one line starting with the file name; empty when the
   * last update succeeded.
   */
  const char* GetErrorMessage();

  /**
   * After an update of a DICOM folder: a one-line description of the series read (number,
   * modality, slices, description, UID); empty for other formats.
   */
  const char* GetDICOMSeriesDescription();

  /**
   * Whether .vdb files can be read (the build has the Obscurance::IO module).
   */
  static bool CanReadOpenVDB();

  /**
   * The scalar type of a raw type name (uint8 ... float64, see SetRawScalarTypeFromName),
   * or VTK_VOID for an unknown name; `size` gets its bytes per voxel (0 when unknown).
   */
  static int RawScalarTypeFromName(const char* name, int& size);

protected:
  vtkObscuranceVolumeReader();
  ~vtkObscuranceVolumeReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int RawDimensions[3] = { 0, 0, 0 };
  int RawScalarType;
  double RawSpacing[3] = { 1.0, 1.0, 1.0 };
  double RawOrigin[3] = { 0.0, 0.0, 0.0 };
  bool RawBigEndian = false;
  vtkTypeInt64 RawHeaderBytes = 0;
  char* DICOMSeries = nullptr;

private:
  vtkObscuranceVolumeReader(const vtkObscuranceVolumeReader&) = delete;
  void operator=(const vtkObscuranceVolumeReader&) = delete;

  /// Builds the reader of the current file (after checking it); false after Fail().
  bool PrepareReader();
  bool PrepareRawReader(const std::string& path);
  /// Records the error, raises it as a VTK error and returns false.
  bool Fail(const std::string& message, unsigned long code);

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
