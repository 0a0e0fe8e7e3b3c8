// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSparseObscuranceVDB.h"

namespace
{
vtkSparseObscuranceVDB::WriteFunction& RegisteredWriter()
{
  static vtkSparseObscuranceVDB::WriteFunction write = nullptr;
  return write;
}
}

//------------------------------------------------------------------------------
void vtkSparseObscuranceVDB::RegisterWriter(WriteFunction write)
{
  RegisteredWriter() = write;
}

//------------------------------------------------------------------------------
bool vtkSparseObscuranceVDB::IsAvailable()
{
  return RegisteredWriter() != nullptr;
}

//------------------------------------------------------------------------------
bool vtkSparseObscuranceVDB::Write(const char* fileName, const Grid& grid, std::string& error)
{
  if (!RegisteredWriter())
  {
    error = std::string("cannot write ") + fileName +
      ": OpenVDB files need Obscurance::IO (link it, or import vtkobscurance in Python), "
      "which is built only with OpenVDB (OBSCURANCE_USE_OPENVDB)";
    return false;
  }
  return RegisteredWriter()(fileName, grid, error);
}
