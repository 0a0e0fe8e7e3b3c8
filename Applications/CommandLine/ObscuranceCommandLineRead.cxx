// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The first step of a run: the volume, read from a file or generated (a phantom), and the
// one-component scalars that the later steps compute on and draw.
#include "ObscuranceCommand.h"

#include "ObscurancePhantomSource.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkObscuranceVolumeReader.h"
#include "vtkPointData.h"
#include "vtksys/SystemTools.hxx"

#include "obscurance/Saliency.h"
#include "obscurance/Settings.h"

#include <cmath>
#include <string>

void ObscuranceCommand::Read()
{
  const auto& o = this->Options;
  if (!o.Phantom.empty())
  {
    // The parser took only the names that ObscuranceNewPhantomSource knows.
    vtkSmartPointer<vtkImageAlgorithm> source =
      ObscuranceNewPhantomSource(o.Phantom, o.PhantomSize);
    this->Messages.Watch(source);
    this->Progress.Watch(source, "phantom " + o.Phantom);
    this->Timed("generate the " + o.Phantom + " phantom", [&] { source->Update(); });
    const std::string error = this->Messages.Take();
    if (!error.empty() || !source->GetOutput()->GetPointData()->GetScalars())
    {
      throw Failure{ ObscuranceExitFailure, "phantom " + o.Phantom + ": " + error };
    }
    this->Input = source->GetOutput();
    this->InputName = o.Phantom + " phantom (" + std::to_string(o.PhantomSize) + "^3)";
    return;
  }

  const std::string& path = o.Input;
  this->InputName = vtksys::SystemTools::GetFilenameName(path);
  // Every format, raw data and DICOM: the same reader as the viewer and the examples.
  // (Its quiet observers leave the errors to the collector and the reader's own message.)
  vtkSmartPointer<vtkObscuranceVolumeReader> reader = o.MakeReader();
  this->Messages.Watch(reader);
  this->Messages.Watch(reader->GetExecutive());
  this->Progress.Watch(reader, "read");
  std::string step = "read " + this->InputName;
  this->Timed(step, [&] { reader->Update(); });
  this->Messages.Take();
  const std::string error = reader->GetErrorMessage();
  if (!error.empty())
  {
    throw Failure{ ObscuranceExitBadInput, error };
  }
  this->Steps.back().first += std::string(" (") + reader->GetFormatName() + ")";
  this->Input = reader->GetOutput();
  if (*reader->GetDICOMSeriesDescription())
  {
    this->InputName += std::string(" (DICOM series ") + reader->GetDICOMSeriesDescription() + ")";
  }
}

void ObscuranceCommand::SelectArray()
{
  const auto& o = this->Options;
  vtkPointData* points = this->Input->GetPointData();
  vtkDataArray* array = nullptr;
  if (!o.ArrayName.empty())
  {
    array = points->GetArray(o.ArrayName.c_str());
    if (!array)
    {
      std::string names;
      for (int i = 0; i < points->GetNumberOfArrays(); ++i)
      {
        const char* name = points->GetArrayName(i);
        names += std::string(names.empty() ? "" : ", ") + (name ? name : "(unnamed)");
      }
      throw Failure{ ObscuranceExitBadInput,
        this->InputName + ": no point array '" + o.ArrayName + "' (it has: " + names + ")" };
    }
  }
  else
  {
    array = points->GetScalars();
    for (int i = 0; !array && i < points->GetNumberOfArrays(); ++i)
    {
      const char* name = points->GetArrayName(i);
      if (points->GetArray(i) &&
        (!name ||
          (std::string(name) != obscurance::ObscuranceArrayName &&
            std::string(name) != obscurance::SpectralObscuranceArrayName &&
            std::string(name) != obscurance::SaliencyArrayName)))
      {
        array = points->GetArray(i);
      }
    }
    if (!array)
    {
      throw Failure{ ObscuranceExitBadInput, this->InputName + ": no numeric point array" };
    }
  }
  if (o.Component >= array->GetNumberOfComponents())
  {
    throw Failure{ ObscuranceExitBadInput,
      "--component " + std::to_string(o.Component) + ": the array '" +
        (array->GetName() ? array->GetName() : "") + "' has " +
        std::to_string(array->GetNumberOfComponents()) + " component(s)" };
  }
  vtkSmartPointer<vtkDataArray> scalars = array;
  if (array->GetNumberOfComponents() != 1)
  {
    scalars.TakeReference(vtkDataArray::CreateDataArray(array->GetDataType()));
    scalars->SetNumberOfComponents(1);
    scalars->SetNumberOfTuples(array->GetNumberOfTuples());
    scalars->CopyComponent(0, array, o.Component);
  }
  scalars->SetName(array->GetName() ? array->GetName() : "scalars");
  this->Scalars = scalars;
  this->Volume = vtkSmartPointer<vtkImageData>::New();
  this->Volume->CopyStructure(this->Input);
  this->Volume->GetPointData()->SetScalars(scalars);
  scalars->GetRange(this->ScalarRange, 0);
  if (!std::isfinite(this->ScalarRange[0]) || !std::isfinite(this->ScalarRange[1]))
  {
    throw Failure{ ObscuranceExitBadInput, this->InputName + ": the scalars are not finite" };
  }
  const int* dims = this->Volume->GetDimensions();
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    throw Failure{ ObscuranceExitBadInput,
      this->InputName + ": a volume needs at least 2 voxels per axis, this one is " +
        std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) };
  }
}
