/**
 * @class vtkObscuranceVDBFileLayout
 * @brief Private: a bounds-checked walk over the header of a .vdb file before OpenVDB opens it.
 *
 * OpenVDB 10 trusts the counts and lengths it reads: a truncated or damaged header makes it
 * loop over billions of garbage grid descriptors, allocate strings of gigabytes, or report
 * a truncated file as one with no grids.  This walks the same layout (magic, version,
 * library version, grid-offset flag, UUID, file metadata, then each grid descriptor, which
 * OpenVDB reads at the end offset of the previous grid) with every length and offset
 * checked against the file size, so that such files are refused with a reason.  Files of
 * format versions before 222 or without grid offsets are not checked (OpenVDB alone).
 */
#ifndef vtkObscuranceVDBFileLayout_h
#define vtkObscuranceVDBFileLayout_h

#include <string>

class vtkObscuranceVDBFileLayout
{
public:
  /// False, with the reason in `error`, when the header cannot be that of a whole file.
  static bool Check(const std::string& fileName, std::string& error);
};

#endif
