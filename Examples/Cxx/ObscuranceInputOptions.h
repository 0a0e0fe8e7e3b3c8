// The input flags of the obscurance program, for the C++ examples: --input FILE and the
// DICOM and raw options, read into vtkObscuranceVolumeReader, so that every example reads
// what the program reads, with the same flags and the same messages.
//
//   ObscuranceInputOptions input;
//   for (...) { switch (input.Parse(argc, argv, i)) { ... } }   // per argument
//   vtkSmartPointer<vtkImageData> volume = input.Read(error);  // null: error says why
#ifndef ObscuranceInputOptions_h
#define ObscuranceInputOptions_h

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeReader.h"
#include "vtkSmartPointer.h"

#include <cstdio>
#include <sstream>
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

  enum class Result
  {
    NotMine, ///< not an input flag: the caller handles argv[i]
    Taken,   ///< consumed (i was advanced past its value)
    Bad      ///< an input flag with a bad or missing value; Error says why
  };
  std::string Error;

  /// Reads argv[i] (and its value) when it is an input flag.
  Result Parse(int argc, char* argv[], int& i)
  {
    const std::string flag = argv[i];
    const bool hasValue = i + 1 < argc;
    if (flag != "--input" && flag != "--dicom-series" && flag.compare(0, 6, "--raw-") != 0)
    {
      return Result::NotMine;
    }
    if (!hasValue)
    {
      this->Error = flag + ": missing value";
      return Result::Bad;
    }
    const std::string value = argv[++i];
    bool ok = true;
    if (flag == "--input")
    {
      this->Input = value;
    }
    else if (flag == "--dicom-series")
    {
      this->DICOMSeries = value;
    }
    else if (flag == "--raw-dims")
    {
      ok = Triple(value, this->RawDimensions) && this->RawDimensions[0] > 0 &&
        this->RawDimensions[1] > 0 && this->RawDimensions[2] > 0;
    }
    else if (flag == "--raw-type")
    {
      int size = 0;
      this->RawType = value;
      ok = vtkObscuranceVolumeReader::RawScalarTypeFromName(value.c_str(), size) != VTK_VOID;
    }
    else if (flag == "--raw-spacing")
    {
      ok = Triple(value, this->RawSpacing);
    }
    else if (flag == "--raw-origin")
    {
      ok = Triple(value, this->RawOrigin);
    }
    else if (flag == "--raw-endian")
    {
      ok = value == "little" || value == "big";
      this->RawBigEndian = value == "big";
    }
    else if (flag == "--raw-header-bytes")
    {
      std::istringstream in(value);
      ok = (in >> this->RawHeaderBytes) && in.peek() == EOF && this->RawHeaderBytes >= 0;
    }
    else
    {
      this->Error = "unknown option '" + flag + "'";
      return Result::Bad;
    }
    if (!ok)
    {
      this->Error = flag + ": bad value '" + value + "'";
      return Result::Bad;
    }
    return Result::Taken;
  }

  /// The usage lines of these flags.
  static const char* Help()
  {
    return "  --input FILE         a volume: .vti, .mha/.mhd, .nrrd/.nhdr, .vdb, a DICOM folder,\n"
           "                       or raw data with --raw-dims\n"
           "  --dicom-series S     a DICOM folder's series: its number or SeriesInstanceUID\n"
           "  --raw-dims X,Y,Z, --raw-type T (uint8 ... float64), --raw-spacing X,Y,Z,\n"
           "  --raw-origin X,Y,Z, --raw-endian little|big, --raw-header-bytes N\n"
           "                       raw input, as in the obscurance program\n";
  }

  /// Reads Input; null with `error` set (one line naming the file) when it cannot.
  /// `format`, when given, gets the reader's format name ("DICOM", "VTK XML image", ...).
  vtkSmartPointer<vtkImageData> Read(std::string& error, std::string* format = nullptr) const
  {
    vtkNew<vtkObscuranceVolumeReader> reader;
    // The reader's message says it all; VTK's own printout of the same error is not needed.
    vtkNew<vtkCallbackCommandQuiet> quiet;
    reader->AddObserver(vtkCommand::ErrorEvent, quiet);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    reader->SetFileName(this->Input.c_str());
    if (this->RawDimensions[0] || this->RawDimensions[1] || this->RawDimensions[2])
    {
      reader->SetRawDimensions(this->RawDimensions[0], this->RawDimensions[1],
        this->RawDimensions[2]);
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

  template <typename T>
  static bool Triple(const std::string& text, T value[3])
  {
    std::istringstream in(text);
    char comma1 = 0, comma2 = 0;
    in >> value[0] >> comma1 >> value[1] >> comma2 >> value[2];
    return in && comma1 == ',' && comma2 == ',' && in.peek() == EOF;
  }
};

#endif
