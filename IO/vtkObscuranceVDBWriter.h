// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObscuranceVDBWriter
 * @brief Writes point arrays of a vtkImageData as named sparse grids of one OpenVDB file.
 *
 * Each chosen point array (AddArrayName; when none was added, every point array with 1 or 3
 * components) becomes one grid named after the array: a 1-component array an
 * `openvdb::FloatGrid`, a 3-component array an `openvdb::Vec3SGrid` (spectral obscurance).
 * A voxel is *inactive* (not stored) when its value lies within Tolerance of
 * BackgroundValue, for a 3-component array in every component.  Every other voxel is active
 * and keeps its value exactly (NaN included), so that vtkObscuranceVDBReader gives back the
 * active voxels bit for bit and BackgroundValue for the others.  Other types than float are
 * converted to float; the grid keeps the image's index space, extent and index-to-world
 * transform, and the file carries a checksum that the reader verifies.
 *
 * Write() returns 0 and ErrorCode is set on every error (for example a chosen array that is
 * missing or has another number of components).
 *
 * Details (conventions, types, metadata, the checksum): docs/openvdb.md
 *
 * @sa vtkObscuranceVDBReader
 */
#ifndef vtkObscuranceVDBWriter_h
#define vtkObscuranceVDBWriter_h

#include "vtkObscuranceIOModule.h" // For export macro
#include "vtkWriter.h"

#include <string> // For the array names
#include <vector> // For the array names

class vtkImageData;

class VTKOBSCURANCEIO_EXPORT vtkObscuranceVDBWriter : public vtkWriter
{
public:
  static vtkObscuranceVDBWriter* New();
  vtkTypeMacro(vtkObscuranceVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .vdb file to write.  Default: none (an error at Write()).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The point arrays to write, by name, in file order.  Default: none added, which
   * writes every point array with 1 or 3 components.
   */
  void AddArrayName(const char* name);
  void ClearArrayNames();
  int GetNumberOfArrayNames() const;
  const char* GetArrayName(int index) const;
  ///@}

  ///@{
  /**
   * The background of every grid: the value of inactive voxels (all three components for
   * a 3-component array).  Any finite number.  Default: 0.
   */
  vtkSetMacro(BackgroundValue, double);
  vtkGetMacro(BackgroundValue, double);
  ///@}

  ///@{
  /**
   * Voxels with |value - BackgroundValue| <= Tolerance (in every component) become
   * inactive and read back as BackgroundValue.  0 (the default) keeps every voxel that
   * differs from the background; larger values make sparser files of noisy scans.
   * Range [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(Tolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Tolerance, double);
  ///@}

  /**
   * Writes the file.  Returns 1 on success, 0 on any error (reported with vtkErrorMacro
   * and in ErrorCode), also when the input is not a vtkImageData.
   */
  int Write() override;

  vtkImageData* GetInput();

protected:
  vtkObscuranceVDBWriter();
  ~vtkObscuranceVDBWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  double BackgroundValue = 0.0;
  double Tolerance = 0.0;
  std::vector<std::string> ArrayNames;

private:
  vtkObscuranceVDBWriter(const vtkObscuranceVDBWriter&) = delete;
  void operator=(const vtkObscuranceVDBWriter&) = delete;

  bool WriteSucceeded = false;
};

#endif
