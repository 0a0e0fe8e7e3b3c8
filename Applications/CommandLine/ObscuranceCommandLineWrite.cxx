// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The files of a run: the volume with the computed arrays (.vti, or .vdb with OpenVDB), and
// at the end the summary on stdout and the --report-json file.
#include "ObscuranceCommand.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#ifdef OBSCURANCE_CLI_HAS_VDB
#include "vtkObscuranceVDBWriter.h"
#endif
#include "vtkXMLImageDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include "obscurance/Settings.h"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
std::string JsonString(const std::string& text)
{
  std::ostringstream out;
  out << '"';
  for (unsigned char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out << '\\' << c;
    }
    else if (c < 32)
    {
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec
          << std::setfill(' ');
    }
    else
    {
      out << c;
    }
  }
  out << '"';
  return out.str();
}
} // namespace

void ObscuranceCommand::WriteOutput()
{
  const auto& o = this->Options;
  vtkNew<vtkImageData> output;
  output->CopyStructure(this->Input);
  output->GetFieldData()->ShallowCopy(this->Input->GetFieldData());
  if (!o.Phantom.empty())
  {
    vtkNew<vtkStringArray> phantom;
    phantom->SetName(PhantomField);
    phantom->InsertNextValue(o.Phantom);
    output->GetFieldData()->AddArray(phantom);
  }
  vtkPointData* points = output->GetPointData();
  points->ShallowCopy(this->Input->GetPointData());
  for (const char* name :
    { obscurance::ObscuranceArrayName, obscurance::SpectralObscuranceArrayName })
  {
    if (vtkDataArray* array = this->Obscurance->GetPointData()->GetArray(name))
    {
      points->AddArray(array);
    }
  }
  if (this->Saliency)
  {
    points->AddArray(this->Saliency->GetPointData()->GetScalars());
  }
#ifdef OBSCURANCE_CLI_HAS_VDB
  if (HasExtension(o.Output, ".vdb"))
  {
    // Every point array becomes a grid (1 component: FloatGrid, 3: Vec3SGrid).
    vtkNew<vtkObscuranceVDBWriter> vdb;
    this->Messages.Watch(vdb);
    vdb->SetInputData(output);
    vdb->SetFileName(o.Output.c_str());
    int vdbWritten = 0;
    this->Timed("write " + vtksys::SystemTools::GetFilenameName(o.Output),
      [&] { vdbWritten = vdb->Write(); });
    const std::string vdbError = this->Messages.Take();
    if (!vdbWritten || !vdbError.empty())
    {
      throw Failure{ ObscuranceExitFailure, o.Output + ": cannot write it: " + vdbError };
    }
    return;
  }
#endif
  vtkNew<vtkXMLImageDataWriter> writer;
  this->Messages.Watch(writer);
  this->Progress.Watch(writer, "write");
  writer->SetInputData(output);
  writer->SetFileName(o.Output.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  // LZ4: several times faster than VTK's default zlib on float arrays, a little larger.
  writer->SetCompressorTypeToLZ4();
  int written = 0;
  this->Timed(
    "write " + vtksys::SystemTools::GetFilenameName(o.Output), [&] { written = writer->Write(); });
  const std::string error = this->Messages.Take();
  if (!written || !error.empty())
  {
    throw Failure{ ObscuranceExitFailure, o.Output + ": cannot write it: " + error };
  }
}

void ObscuranceCommand::Report()
{
  const auto& o = this->Options;
  double total = 0.0;
  for (const auto& step : this->Steps)
  {
    total += step.second;
  }
  if (!o.Quiet)
  {
    std::ostringstream table;
    table << std::fixed << std::setprecision(3);
    const int* dims = this->Volume->GetDimensions();
    table << this->InputName << ": " << dims[0] << "x" << dims[1] << "x" << dims[2] << ", "
          << this->Scalars->GetDataTypeAsString() << ", range " << this->ScalarRange[0] << " .. "
          << this->ScalarRange[1] << "; transfer function: " << this->TransferFunctionName << "\n";
    for (const auto& step : this->Steps)
    {
      table << "  " << std::left << std::setw(44) << step.first << std::right << std::setw(9)
            << step.second << " s\n";
    }
    table << "  " << std::left << std::setw(44) << "total" << std::right << std::setw(9) << total
          << " s\n";
    for (const auto& image : this->Images)
    {
      table << "wrote " << image << "\n";
    }
    if (!o.Output.empty())
    {
      table << "wrote " << o.Output << "\n";
    }
    std::cout << table.str();
  }
  if (o.ReportJson.empty())
  {
    return;
  }
  std::ofstream json(o.ReportJson);
  const int* dims = this->Volume->GetDimensions();
  json << std::setprecision(9) << "{\n  \"input\": " << JsonString(this->InputName)
       << ",\n  \"dimensions\": [" << dims[0] << ", " << dims[1] << ", " << dims[2] << "]"
       << ",\n  \"scalar_range\": [" << this->ScalarRange[0] << ", " << this->ScalarRange[1]
       << "],\n  \"transfer_function\": " << JsonString(this->TransferFunctionName)
       << ",\n  \"obscurance\": " << (this->Obscurance ? "true" : "false")
       << ",\n  \"directions\": " << o.Directions << ",\n  \"max_distance\": " << this->MaxDistance
       << ",\n  \"rho\": " << JsonString(obscurance::DistanceFunctionOptionName(o.DistanceFunction))
       << ",\n  \"density\": " << JsonString(o.DensityMode ? "opacity" : "intensity")
       << ",\n  \"spectral\": " << (this->NeedSpectral ? "true" : "false")
       << ",\n  \"saliency\": " << (this->Saliency ? "true" : "false")
       << ",\n  \"view\": " << this->ChosenView << ",\n  \"view_direction\": ["
       << this->ChosenDirection[0] << ", " << this->ChosenDirection[1] << ", "
       << this->ChosenDirection[2] << "],\n  \"images\": [";
  for (std::size_t i = 0; i < this->Images.size(); ++i)
  {
    json << (i ? ", " : "") << JsonString(this->Images[i]);
  }
  json << "],\n  \"timings\": [";
  for (std::size_t i = 0; i < this->Steps.size(); ++i)
  {
    json << (i ? "," : "") << "\n    {\"step\": " << JsonString(this->Steps[i].first)
         << ", \"seconds\": " << this->Steps[i].second << "}";
  }
  json << "\n  ],\n  \"total_seconds\": " << total << "\n}\n";
  if (!json)
  {
    throw Failure{ ObscuranceExitFailure, o.ReportJson + ": cannot write the report" };
  }
}
