// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The transfer-function file parser (vtkObscuranceTransferFunctionReader::Parse, and Read()
// from a string with relative units) and the preset names.  Accepted files must give
// functions that follow the format's rules (positions strictly increasing, values in
// [0, 1]); rejected ones leave the functions empty and name a line and a column.
#include "ObscuranceFuzzTarget.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObscuranceTransferFunctionPresets.h"
#include "vtkObscuranceTransferFunctionReader.h"
#include "vtkPiecewiseFunction.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
void Require(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "fuzz: %s\n", what);
    std::abort();
  }
}

void CheckPiecewise(vtkPiecewiseFunction* f)
{
  double previous = -INFINITY;
  for (int i = 0; i < f->GetSize(); ++i)
  {
    double node[4];
    f->GetNodeValue(i, node);
    Require(std::isfinite(node[0]) && node[0] > previous, "positions strictly increase");
    Require(node[1] >= 0 && node[1] <= 1, "opacity in [0, 1]");
    previous = node[0];
  }
}
}

OBSCURANCE_FUZZ_TARGET(TransferFunction)(const std::uint8_t* data, std::size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  const char* text = reinterpret_cast<const char*>(data);
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> colour;
  vtkNew<vtkPiecewiseFunction> gradient;
  const auto result =
    vtkObscuranceTransferFunctionReader::Parse(text, size, opacity, colour, gradient);
  if (!result.Success)
  {
    Require(!result.Message.empty() && result.Line >= 1 && result.Column >= 1, "error position");
    Require(opacity->GetSize() == 0 && colour->GetSize() == 0 && gradient->GetSize() == 0,
      "functions left empty on error");
  }
  else
  {
    Require(opacity->GetSize() >= 1 && colour->GetSize() >= 1, "at least one point of each");
    CheckPiecewise(opacity);
    CheckPiecewise(gradient);
    double previous = -INFINITY;
    for (int i = 0; i < colour->GetSize(); ++i)
    {
      double node[6];
      colour->GetNodeValue(i, node);
      Require(node[0] > previous, "colour positions strictly increase");
      for (int c = 1; c <= 3; ++c)
      {
        Require(node[c] >= 0 && node[c] <= 1, "colour in [0, 1]");
      }
      previous = node[0];
    }
    Require(!result.Relative || (opacity->GetRange()[0] >= 0 && opacity->GetRange()[1] <= 1),
      "relative positions in [0, 1]");
  }

  // Read() through the string path, mapping relative positions onto a scalar range.
  vtkNew<vtkObscuranceTransferFunctionReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(std::string(text, size).c_str()); // up to the first NUL
  reader->SetScalarRange(-1024, 3071);
  reader->Read();

  // The same bytes as a preset name.
  const std::string name(text, size);
  const int preset = vtkObscuranceTransferFunctionPresets::GetPresetFromName(name.c_str());
  Require(preset < 0 || vtkObscuranceTransferFunctionPresets::GetPresetName(preset) != nullptr,
    "preset name");
  return 0;
}
