// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The input flags of the obscurance program, for the C++ examples: --input FILE and the
// DICOM and raw options, read into vtkObscuranceVolumeReader, so that every example reads
// what the program reads, with the same flags and the same messages.
//
//   ObscuranceInputOptions input;
//   ObscuranceArgumentParser parser;  // the project's one parser
//   input.AddTo(parser);               // its flags, next to the program's own
//   vtkSmartPointer<vtkImageData> volume = input.Read(error);  // null: error says why
#ifndef ObscuranceInputOptions_h
#define ObscuranceInputOptions_h

#include "ObscuranceArgumentParser.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeReader.h"
#include "vtkSmartPointer.h"

#include <string>

struct ObscuranceInputOptions
{
  std::string Input; ///< a file or DICOM folder; empty: none given
  std::string DICOMSeries;
  int RawDimensions[3] = { 0, 0, 0 };
  std::string RawType = "uint8";
  double RawSpacing[3] = { 1.0, 1.0, 1.0 };
  double RawOrigin[3] = { 0.0, 0.0, 0.0 };
  bool RawBigEndian = false;
  long long RawHeaderBytes = 0;

  /**
   * Registers the input flags on the project's parser: --input FILE, --dicom-series S and
   * --raw-dims/-type/-spacing/-origin/-endian/-header-bytes, checked as the obscurance
   * program checks them.  A plain argument is the input too (once).
   */
  void AddTo(ObscuranceArgumentParser& parser)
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
        return true;
      });
    parser.AddOption("--raw-type",
      [this, &parser](const std::string& f, const std::string& v)
      {
        int index = 0;
        if (!parser.Choice(f, v,
              { "uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64" },
              index))
        {
          return false;
        }
        this->RawType = v;
        return true;
      });
    parser.AddOption("--raw-spacing",
      [this, &parser](const std::string& f, const std::string& v)
      { return parser.Triple(f, v, 0.0, 1e30, this->RawSpacing, true); });
    parser.AddOption("--raw-origin",
      [this, &parser](const std::string& f, const std::string& v)
      { return parser.Triple(f, v, -1e30, 1e30, this->RawOrigin); });
    parser.AddOption("--raw-endian",
      [this, &parser](const std::string& f, const std::string& v)
      {
        int index = 0;
        if (!parser.Choice(f, v, { "little", "big" }, index))
        {
          return false;
        }
        this->RawBigEndian = index == 1;
        return true;
      });
    parser.AddOption("--raw-header-bytes",
      [this, &parser](const std::string& f, const std::string& v)
      { return parser.Integer(f, v, 0, 1LL << 40, this->RawHeaderBytes); });
  }

  /// The usage lines of these flags.
  static const char* Help()
  {
    return "  --input FILE         a volume: .vti, .pvti, .mha/.mhd, .nrrd/.nhdr, .vdb, a DICOM\n"
           "                       folder, or raw data with --raw-dims\n"
           "  --dicom-series S     a DICOM folder's series: its number or SeriesInstanceUID\n"
           "  --raw-dims X,Y,Z, --raw-type T (uint8 ... float64), --raw-spacing X,Y,Z,\n"
           "  --raw-origin X,Y,Z, --raw-endian little|big, --raw-header-bytes N\n"
           "                       raw input, as in the obscurance program\n";
  }

  /// A reader configured from the flags, not yet updated, for a pipeline that updates it
  /// piece by piece (the MPI example); its errors go to GetErrorMessage() only.
  vtkSmartPointer<vtkObscuranceVolumeReader> MakeReader() const
  {
    auto reader = vtkSmartPointer<vtkObscuranceVolumeReader>::New();
    // The reader's message says it all; VTK's own printout of the same error is not needed.
    vtkNew<vtkCallbackCommandQuiet> quiet;
    reader->AddObserver(vtkCommand::ErrorEvent, quiet);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    reader->SetFileName(this->Input.c_str());
    if (this->RawDimensions[0] || this->RawDimensions[1] || this->RawDimensions[2])
    {
      reader->SetRawDimensions(
        this->RawDimensions[0], this->RawDimensions[1], this->RawDimensions[2]);
      reader->SetRawScalarTypeFromName(this->RawType.c_str());
      reader->SetRawSpacing(this->RawSpacing[0], this->RawSpacing[1], this->RawSpacing[2]);
      reader->SetRawOrigin(this->RawOrigin[0], this->RawOrigin[1], this->RawOrigin[2]);
      reader->SetRawBigEndian(this->RawBigEndian);
      reader->SetRawHeaderBytes(this->RawHeaderBytes);
    }
    if (!this->DICOMSeries.empty())
    {
      reader->SetDICOMSeries(this->DICOMSeries.c_str());
    }
    return reader;
  }

  /// Reads Input; null with `error` set (one line naming the file) when it cannot.
  /// `format`, when given, gets the reader's format name ("DICOM", "VTK XML image", ...).
  vtkSmartPointer<vtkImageData> Read(std::string& error, std::string* format = nullptr) const
  {
    vtkSmartPointer<vtkObscuranceVolumeReader> reader = this->MakeReader();
    reader->Update();
    error = reader->GetErrorMessage();
    if (format)
    {
      *format = reader->GetFormatName();
    }
    if (!error.empty())
    {
      return nullptr;
    }
    return reader->GetOutput();
  }

private:
  /// Swallows the event (its text is in the reader's error message).
  class vtkCallbackCommandQuiet : public vtkCommand
  {
  public:
    static vtkCallbackCommandQuiet* New() { return new vtkCallbackCommandQuiet; }
    void Execute(vtkObject*, unsigned long, void*) override {}
  };
};

#endif
