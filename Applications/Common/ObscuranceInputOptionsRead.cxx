// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// ObscuranceInputOptions' reading: kept apart from its flags, which the fuzzer of the
// obscurance program's parser compiles without Obscurance::IOVolume.
#include "ObscuranceInputOptions.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeReader.h"

namespace
{
/// Swallows the event (its text is in the reader's error message).
class QuietCommand : public vtkCommand
{
public:
  static QuietCommand* New() { return new QuietCommand; }
  void Execute(vtkObject*, unsigned long, void*) override {}
};
} // namespace

vtkSmartPointer<vtkObscuranceVolumeReader> ObscuranceInputOptions::MakeReader() const
{
  auto reader = vtkSmartPointer<vtkObscuranceVolumeReader>::New();
  // The reader's message says it all; VTK's own printout of the same error is not needed.
  vtkNew<QuietCommand> quiet;
  reader->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->SetFileName(this->Input.c_str());
  if (this->Raw)
  {
    reader->SetRawDimensions(
      this->RawDimensions[0], this->RawDimensions[1], this->RawDimensions[2]);
    reader->SetRawScalarTypeFromName(this->RawType.c_str()); // the parser checked the name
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

vtkSmartPointer<vtkImageData> ObscuranceInputOptions::Read(
  std::string& error, std::string* format) const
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
