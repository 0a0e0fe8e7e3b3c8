// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Differential fuzzing of vtkImageObscurance: the bytes choose a small volume (dimensions,
// offset extent, scalar type, spacing, voxel values including NaN, infinities and type
// limits) and the parameters (directions, MaxDistance, rho, density mode, colours); the
// filter must then either refuse with an error or give finite values in [0, 1] equal to the
// brute-force definition (Testing/Reference).  Anything else aborts.
#include "ObscuranceFuzzTarget.h"
#include "ObscuranceReference.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace
{
/// Reads the input front to back; zeros once it is exhausted.
class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  template <typename T>
  T Take()
  {
    T value{};
    const std::size_t n = std::min(sizeof(T), this->Size - this->Offset);
    std::memcpy(&value, this->Data + this->Offset, n);
    this->Offset += n;
    return value;
  }
  std::uint8_t Byte() { return this->Take<std::uint8_t>(); }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Offset = 0;
};

/// A value for a voxel of type T: mostly small levels (ties), sometimes raw bits.
template <typename T>
T Voxel(Bytes& in)
{
  const std::uint8_t selector = in.Byte();
  if (selector < 200)
  {
    return static_cast<T>(selector % 5);
  }
  return in.Take<T>(); // any bit pattern: limits, NaN, infinities, denormals
}

template <typename T>
void Fill(vtkImageData* image, Bytes& in)
{
  T* values = static_cast<T*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    values[i] = Voxel<T>(in);
  }
}

[[noreturn]] void Fail(const char* what, double a, double b)
{
  std::fprintf(stderr, "fuzz: %s (%.17g vs %.17g)\n", what, a, b);
  std::abort();
}

double Spacing(std::uint8_t code)
{
  static const double choices[] = { 1.0, 0.5, 2.0, 1e-9, 1e9, 1000.0, 1e-3, 0.7 };
  return choices[code % 8];
}
}

OBSCURANCE_FUZZ_TARGET(ObscuranceFilter)(const std::uint8_t* data, std::size_t size)
{
  // One thread: the volumes are tiny, and a thread pool per run only adds noise to the
  // fuzzer's measurements on a shared machine.
  static const bool once = (vtkSMPTools::Initialize(1), vtkObject::GlobalWarningDisplayOff(), true);
  (void)once;
  Bytes in(data, size);
  const int nx = 1 + in.Byte() % 7, ny = 1 + in.Byte() % 6, nz = 1 + in.Byte() % 5;
  const int x0 = static_cast<std::int8_t>(in.Byte()), y0 = static_cast<std::int8_t>(in.Byte());
  static const int types[] = { VTK_UNSIGNED_CHAR, VTK_SIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT,
    VTK_INT, VTK_UNSIGNED_INT, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG, VTK_FLOAT, VTK_DOUBLE };
  const int type = types[in.Byte() % 10];
  vtkNew<vtkImageData> image;
  image->SetExtent(x0, x0 + nx - 1, y0, y0 + ny - 1, 0, nz - 1);
  image->SetSpacing(Spacing(in.Byte()), Spacing(in.Byte()), Spacing(in.Byte()));
  image->AllocateScalars(type, 1);
  switch (type)
  {
    vtkTemplateMacro(Fill<VTK_TT>(image, in));
  }

  const int directions = in.Byte() % 4 == 0 ? 12 : 42;
  const double* spacing = image->GetSpacing();
  const double unit = std::min({ spacing[0], spacing[1], spacing[2] });
  const double dmax = unit * std::ldexp(1.0 + in.Byte() / 64.0, in.Byte() % 24 - 8);
  const int function = in.Byte() % 4;
  const std::uint8_t mode = in.Byte();
  const bool opacityMode = mode & 1;
  const bool colourOn = mode & 2;
  const double lo = static_cast<std::int8_t>(in.Byte()), hi = lo + 1 + in.Byte();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, in.Byte() / 255.0);
  opacity->AddPoint(hi, in.Byte() / 255.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(lo, in.Byte() / 255.0, in.Byte() / 255.0, in.Byte() / 255.0);
  colour->AddRGBPoint(hi, in.Byte() / 255.0, in.Byte() / 255.0, in.Byte() / 255.0);

  vtkNew<vtkImageObscurance> filter;
  filter->SetInputData(image);
  filter->SetNumberOfDirections(directions);
  filter->SetMaxDistance(dmax);
  filter->SetDistanceFunction(function);
  if (opacityMode)
  {
    filter->SetDensityModeToOpacity();
    filter->SetOpacityTransferFunction(opacity);
  }
  if (colourOn)
  {
    filter->SetColorTransferFunction(colour);
  }
  filter->Update();
  vtkDataArray* o = filter->GetOutput()->GetPointData()->GetArray("Obscurance");
  if (!o)
  {
    Fail("no output for a valid input", dmax, 0);
  }

  ObscuranceReference::Parameters p;
  p.NumberOfDirections = directions;
  p.MaxDistance = dmax;
  p.DistanceFunction = function;
  p.OpacityMode = opacityMode;
  p.Opacity = opacity;
  p.Colour = colourOn ? colour.Get() : nullptr;
  const auto reference = ObscuranceReference::Compute(image, p);
  for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
  {
    const double v = o->GetTuple1(i);
    if (!(v >= 0.0 && v <= 1.0))
    {
      Fail("obscurance outside [0, 1]", v, reference.Obscurance[i]);
    }
    if (!(std::abs(v - reference.Obscurance[i]) <= 1e-5))
    {
      Fail("obscurance differs from the definition", v, reference.Obscurance[i]);
    }
  }
  if (colourOn)
  {
    vtkDataArray* w = filter->GetOutput()->GetPointData()->GetArray("SpectralObscurance");
    if (!w)
    {
      Fail("no spectral output", 0, 0);
    }
    for (vtkIdType i = 0; i < w->GetNumberOfTuples(); ++i)
      for (int c = 0; c < 3; ++c)
      {
        const double v = w->GetComponent(i, c);
        const double r = reference.SpectralObscurance[3 * i + c];
        if (!(std::abs(v - r) <= 1e-5))
        {
          Fail("spectral obscurance differs from the definition", v, r);
        }
      }
  }
  return 0;
}
