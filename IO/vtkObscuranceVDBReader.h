// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObscuranceVDBReader
 * @brief Reads named grids of an OpenVDB file into point arrays of one vtkImageData.
 *
 * Every chosen grid (AddGridName; when none was added, every FloatGrid and Vec3SGrid of the
 * file) becomes a float point array named after the grid, with 1 or 3 components.  Active
 * voxels keep their values; the others get the grid's background.  The conventions are
 * those of vtkObscuranceVDBWriter: the grid's index space is the image's structured index
 * space, and spacing, origin and direction matrix come from the grid transform, which must
 * be linear without shear and the same for all chosen grids.  The reader produces
 * sub-extents: a smaller update extent reads only the tree nodes that intersect it.
 *
 * Bad files (missing, foreign, truncated, corrupt, or not representable as an image) fail
 * RequestInformation / RequestData with an error message, and nothing is output: files of
 * vtkObscuranceVDBWriter carry a checksum that is verified first (VerifyChecksum), and every
 * file is walked before OpenVDB reads it (VerifyLayout).  After UpdateInformation(),
 * GetNumberOfFileGrids(), GetFileGridName(i) and the like describe the file's grids.
 *
 * Details (whole extent, active scalars, grid order, the checks): docs/openvdb.md
 *
 * @sa vtkObscuranceVDBWriter
 */
#ifndef vtkObscuranceVDBReader_h
#define vtkObscuranceVDBReader_h

#include "vtkImageAlgorithm.h"
#include "vtkObscuranceIOModule.h" // For export macro

#include <memory> // For the private state
#include <string> // For the grid names
#include <vector> // For the grid names

class VTKOBSCURANCEIO_EXPORT vtkObscuranceVDBReader : public vtkImageAlgorithm
{
public:
  static vtkObscuranceVDBReader* New();
  vtkTypeMacro(vtkObscuranceVDBReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .vdb file to read.  Default: none (an error).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The grids to read, by name.  Default: none added, which reads every FloatGrid and
   * Vec3SGrid of the file.
   */
  void AddGridName(const char* name);
  void ClearGridNames();
  int GetNumberOfGridNames() const;
  const char* GetGridName(int index) const;
  ///@}

  ///@{
  /**
   * The grid whose array becomes the active scalars; it is read even when not added
   * with AddGridName, and must be a FloatGrid.  Default: none (see the class comment).
   */
  vtkSetStringMacro(ScalarsGridName);
  vtkGetStringMacro(ScalarsGridName);
  ///@}

  ///@{
  /**
   * Verify the checksum of files written by vtkObscuranceVDBWriter before reading them
   * (it costs one extra pass over the file).  Files without a checksum are read
   * unverified either way.  Default: on.
   */
  vtkSetMacro(VerifyChecksum, bool);
  vtkGetMacro(VerifyChecksum, bool);
  vtkBooleanMacro(VerifyChecksum, bool);
  ///@}

  ///@{
  /**
   * Walk every grid of the file (metadata, transform, tree topology and every compressed
   * chunk of node values) with bounds checks before OpenVDB reads it, refusing with an error
   * anything OpenVDB 10 would read past its buffers or allocate without bound for (see
   * docs/openvdb.md).  It costs about one more read of the file.  Turn it off only for files
   * from a trusted source: the checksum of vtkObscuranceVDBWriter catches accidental damage
   * but is not cryptographic (a hostile file can carry a valid one), and without the walk
   * OpenVDB reads the grids unchecked.  The header walk (counts and offsets of the grid
   * descriptors) always runs.  Default: on.
   */
  vtkSetMacro(VerifyLayout, bool);
  vtkGetMacro(VerifyLayout, bool);
  vtkBooleanMacro(VerifyLayout, bool);
  ///@}

  ///@{
  /**
   * The grids of the file, known after UpdateInformation() (or Update()): their number,
   * names, OpenVDB value type names ("float", "vec3s", "int32", ...) and the number of
   * components they read as (1, 3, or 0 for a type this reader does not read).
   * Out-of-range indices give nullptr / 0.
   */
  int GetNumberOfFileGrids() const;
  const char* GetFileGridName(int index) const;
  const char* GetFileGridType(int index) const;
  int GetFileGridNumberOfComponents(int index) const;
  bool HasFileGrid(const char* name) const;
  ///@}

  /**
   * True when FileName looks like an OpenVDB file (its magic number); opens nothing else.
   */
  static bool CanReadFile(const char* fileName);

protected:
  vtkObscuranceVDBReader();
  ~vtkObscuranceVDBReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  char* ScalarsGridName = nullptr;
  bool VerifyChecksum = true;
  bool VerifyLayout = true;
  std::vector<std::string> GridNames;

private:
  vtkObscuranceVDBReader(const vtkObscuranceVDBReader&) = delete;
  void operator=(const vtkObscuranceVDBReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
