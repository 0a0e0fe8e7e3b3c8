// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceInputOptions.h"

#include "ObscuranceArgumentParser.h"

void ObscuranceInputOptions::AddTo(ObscuranceArgumentParser& parser)
{
  auto input = [this, &parser](const std::string& flag, const std::string& value)
  {
    if (!this->Input.empty())
    {
      return parser.Fail(flag + ": only one input (already '" + this->Input + "')");
    }
    if (value.empty())
    {
      return parser.Fail(flag + ": empty file name");
    }
    this->Input = value;
    return true;
  };
  // Repeatable, so that a second input is "only one input", not "given twice".
  parser.AddOption("--input", input, true);
  parser.SetPositional("input", input);
  parser.AddOption("--dicom-series",
    [this, &parser](const std::string& f, const std::string& v)
    {
      if (v.empty())
      {
        return parser.Fail(f + ": empty series (give its number or its SeriesInstanceUID)");
      }
      this->DICOMSeries = v;
      return true;
    });
  parser.AddOption("--raw-dims",
    [this, &parser](const std::string& f, const std::string& v)
    {
      const auto parts = ObscuranceArgumentParser::Split(v, ',');
      if (parts.size() != 3)
      {
        return parser.Fail(f + ": expected X,Y,Z (three positive integers), got '" + v + "'");
      }
      for (int i = 0; i < 3; ++i)
      {
        if (!parser.Int(f, parts[i], 1, 1 << 20, this->RawDimensions[i]))
        {
          return false;
        }
      }
      this->Raw = true;
      return true;
    });
  // The details of raw data: each remembers that it was given (before its value is checked).
  parser.AddOption("--raw-type",
    [this, &parser](const std::string& f, const std::string& v)
    {
      int index = 0;
      this->RawDetailFlag = f;
      if (!parser.Choice(f, v,
            { "uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64" }, index))
      {
        return false;
      }
      this->RawType = v;
      return true;
    });
  parser.AddOption("--raw-spacing",
    [this, &parser](const std::string& f, const std::string& v)
    {
      this->RawDetailFlag = f;
      return parser.Triple(f, v, 0.0, 1e30, this->RawSpacing, true);
    });
  parser.AddOption("--raw-origin",
    [this, &parser](const std::string& f, const std::string& v)
    {
      this->RawDetailFlag = f;
      return parser.Triple(f, v, -1e30, 1e30, this->RawOrigin);
    });
  parser.AddOption("--raw-endian",
    [this, &parser](const std::string& f, const std::string& v)
    {
      int index = 0;
      this->RawDetailFlag = f;
      if (!parser.Choice(f, v, { "little", "big" }, index))
      {
        return false;
      }
      this->RawBigEndian = index == 1;
      return true;
    });
  parser.AddOption("--raw-header-bytes",
    [this, &parser](const std::string& f, const std::string& v)
    {
      this->RawDetailFlag = f;
      return parser.Integer(f, v, 0, 1LL << 40, this->RawHeaderBytes);
    });
}

const char* ObscuranceInputOptions::Help()
{
  return "  --input FILE         a volume: .vti, .pvti, .mha/.mhd, .nrrd/.nhdr, .vdb, a DICOM\n"
         "                       folder, or raw data with --raw-dims\n"
         "  --dicom-series S     a DICOM folder's series: its number or SeriesInstanceUID\n"
         "  --raw-dims X,Y,Z, --raw-type T (uint8 ... float64), --raw-spacing X,Y,Z,\n"
         "  --raw-origin X,Y,Z, --raw-endian little|big, --raw-header-bytes N\n"
         "                       raw input, as in the obscurance program\n";
}
