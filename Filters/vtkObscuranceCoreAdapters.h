// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscuranceCoreAdapters.h
 * @brief  Private: what the VTK filters hand to the core (Core/), and how.
 *
 * The core knows no VTK type: a filter gives it a view of its input array, a copy of its
 * opacity function's nodes, its colour function as a callable, its progress and abort as a
 * callback, and vtkSMPTools' thread count.
 */
#ifndef vtkObscuranceCoreAdapters_h
#define vtkObscuranceCoreAdapters_h

#include "obscurance/Obscurance.h"
#include "obscurance/PiecewiseFunction.h"

#include "vtkAlgorithm.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"
#include "vtkSetGet.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <type_traits>
#include <vector>

namespace vtkObscuranceCoreAdapters
{
/// The core's type for a VTK scalar type, by size and sign; false for the others.
inline bool ScalarTypeOf(int vtkType, obscurance::ScalarType& type)
{
  using T = obscurance::ScalarType;
  switch (vtkType)
  {
    case VTK_FLOAT:
      type = T::Float32;
      return true;
    case VTK_DOUBLE:
      type = T::Float64;
      return true;
    case VTK_CHAR:
      type = std::is_signed<char>::value ? T::Int8 : T::UInt8;
      return true;
    case VTK_SIGNED_CHAR:
      type = T::Int8;
      return true;
    case VTK_UNSIGNED_CHAR:
      type = T::UInt8;
      return true;
    case VTK_SHORT:
      type = T::Int16;
      return true;
    case VTK_UNSIGNED_SHORT:
      type = T::UInt16;
      return true;
    case VTK_INT:
      type = T::Int32;
      return true;
    case VTK_UNSIGNED_INT:
      type = T::UInt32;
      return true;
    case VTK_LONG:
      type = sizeof(long) == 8 ? T::Int64 : T::Int32;
      return true;
    case VTK_UNSIGNED_LONG:
      type = sizeof(unsigned long) == 8 ? T::UInt64 : T::UInt32;
      return true;
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      type = T::Int64;
      return true;
    case VTK_UNSIGNED_LONG_LONG:
      type = T::UInt64;
      return true;
    default:
      return false;
  }
}

/// The view of component `component` of `scalars` (one tuple per voxel of `input`).
inline bool ViewOf(vtkAlgorithm* self, vtkImageData* input, vtkDataArray* scalars, int component,
  obscurance::ImageView& view)
{
  if (!ScalarTypeOf(scalars->GetDataType(), view.Type))
  {
    vtkErrorWithObjectMacro(self, "Unsupported scalar type " << scalars->GetDataTypeAsString());
    return false;
  }
  view.Scalars = static_cast<const char*>(scalars->GetVoidPointer(0)) +
    static_cast<std::size_t>(component) * scalars->GetDataTypeSize();
  view.Stride = scalars->GetNumberOfComponents();
  input->GetExtent(view.Extent);
  input->GetSpacing(view.Spacing);
  return true;
}

/// The nodes, clamping and log scale of a VTK opacity function, in its own order.
inline void CopyFunction(vtkPiecewiseFunction* from, obscurance::PiecewiseFunction& to)
{
  std::vector<obscurance::PiecewiseFunction::Node> nodes(static_cast<std::size_t>(from->GetSize()));
  for (int i = 0; i < from->GetSize(); ++i)
  {
    double node[4];
    from->GetNodeValue(i, node);
    nodes[static_cast<std::size_t>(i)] = { node[0], node[1], node[2], node[3] };
  }
  to.SetNodes(std::move(nodes));
  to.Clamping = from->GetClamping() != 0;
  to.UseLogScale = from->GetUseLogScale();
}

/// A VTK colour function as the core calls it (GetColor only reads the nodes, so several
/// threads may call it at once).
inline std::function<void(double, double*)> ColourOf(vtkColorTransferFunction* colour)
{
  return [colour](double value, double* rgb) { colour->GetColor(value, rgb); };
}

/// The filter's progress, and its AbortExecute as the core's stop.
inline std::function<bool(double)> ProgressOf(vtkAlgorithm* self)
{
  return [self](double fraction)
  {
    self->UpdateProgress(fraction);
    return !self->GetAbortExecute();
  };
}

/// The core's loops on as many threads as vtkSMPTools would use (set before each call).
inline void UseSMPToolsThreads()
{
  obscurance::SetNumberOfThreads(vtkSMPTools::GetEstimatedNumberOfThreads());
}

/// The core's obscurance on as many threads as vtkSMPTools would use.
inline obscurance::ObscuranceResult Compute(const obscurance::ImageView& view,
  const int outExtent[6], const obscurance::ObscuranceOptions& options)
{
  UseSMPToolsThreads();
  return obscurance::ComputeObscurance(view, outExtent, options);
}

/**
 * `array` itself when the core has a view of its type; otherwise (vtkBitArray and the
 * like, which the saliency filters always read through the vtkDataArray API) a double
 * copy held by `keep`: every value converts exactly, so the results stay the same.
 */
inline vtkDataArray* Readable(vtkDataArray* array, vtkSmartPointer<vtkDataArray>& keep)
{
  obscurance::ScalarType type;
  if (ScalarTypeOf(array->GetDataType(), type))
  {
    return array;
  }
  keep = vtkSmartPointer<vtkDoubleArray>::New();
  keep->DeepCopy(array);
  return keep;
}

/// A float buffer of the core as a named VTK array of `tuples` tuples, adopted (no copy).
inline vtkSmartPointer<vtkFloatArray> AdoptFloats(
  obscurance::FloatBuffer buffer, vtkIdType tuples, int components, const char* name)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetArray(buffer.release(), components * tuples, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return array;
}
}

#endif
