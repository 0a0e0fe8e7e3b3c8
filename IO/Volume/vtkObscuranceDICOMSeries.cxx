// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceDICOMSeries.h"

#include "vtkCommand.h"
#include "vtkDICOMDictHash.h"
#include "vtkDICOMDirectory.h"
#include "vtkDICOMItem.h"
#include "vtkDICOMMetaData.h"
#include "vtkDICOMParser.h"
#include "vtkDICOMReader.h"
#include "vtkDICOMSliceSorter.h"
#include "vtkDICOMValue.h"
#include "vtkExecutive.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkStringArray.h"
#include "vtksys/Directory.hxx"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

//------------------------------------------------------------------------------
vtkObscuranceErrorCatcher::vtkObscuranceErrorCatcher()
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(
    [](vtkObject*, unsigned long event, void* self, void* data)
    {
      auto catcher = static_cast<vtkObscuranceErrorCatcher*>(self);
      std::string text = data ? static_cast<const char*>(data) : "";
      // "ERROR: In file, line N\nvtkClass (0x...): message": keep the message.
      const auto at = text.rfind("): ");
      if (at != std::string::npos)
      {
        text = text.substr(at + 3);
      }
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      if (event == vtkCommand::ErrorEvent)
      {
        if (catcher->Error.empty())
        {
          catcher->Error = text.empty() ? "unknown error" : text;
        }
      }
      else
      {
        catcher->Warnings.push_back(text);
      }
    });
}

void vtkObscuranceErrorCatcher::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  object->AddObserver(vtkCommand::WarningEvent, this->Callback);
}

std::string vtkObscuranceErrorCatcher::TakeError()
{
  std::string first;
  std::swap(first, this->Error);
  return first;
}

std::vector<std::string> vtkObscuranceErrorCatcher::TakeWarnings()
{
  std::vector<std::string> warnings;
  std::swap(warnings, this->Warnings);
  return warnings;
}

namespace
{
std::string BaseName(const std::string& path)
{
  return vtksys::SystemTools::GetFilenameName(path);
}

std::string JoinNames(const std::vector<std::string>& names, std::size_t most = 5)
{
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < most; ++i)
  {
    list += (i ? ", " : "") + names[i];
  }
  if (names.size() > most)
  {
    list += " and " + std::to_string(names.size() - most) + " more";
  }
  return list;
}

/// "2: CT, 12 slices, 'first series', UID 1.2.3" for the error listing and the report.
std::string DescribeSeries(vtkDICOMDirectory* directory, int series)
{
  const vtkDICOMItem& record = directory->GetSeriesRecord(series);
  vtkDICOMMetaData* meta = directory->GetMetaDataForSeries(series);
  std::ostringstream text;
  text << series + 1 << ": ";
  const std::string modality = meta ? meta->Get(DC::Modality).AsString() : std::string();
  text << (modality.empty() ? "?" : modality) << ", "
       << directory->GetFileNamesForSeries(series)->GetNumberOfValues() << " files";
  const std::string what = record.Get(DC::SeriesDescription).AsUTF8String();
  if (!what.empty())
  {
    text << ", '" << what << "'";
  }
  const vtkDICOMValue& number = record.Get(DC::SeriesNumber);
  if (number.IsValid())
  {
    text << ", series number " << number.AsInt();
  }
  text << ", UID " << record.Get(DC::SeriesInstanceUID).AsString();
  return text.str();
}

/// The plain files of a folder (no subfolders), by name.
std::vector<std::string> FolderFiles(const std::string& folder)
{
  std::vector<std::string> files;
  vtksys::Directory listing;
  if (listing.Load(folder))
  {
    for (unsigned long i = 0; i < listing.GetNumberOfFiles(); ++i)
    {
      const std::string name = listing.GetFile(i);
      if (name != "." && name != ".." && !vtksys::SystemTools::FileIsDirectory(folder + "/" + name))
      {
        files.push_back(name);
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The first file of `files` that vtkDICOMParser cannot read to its end, with the reason.
bool FindUnreadableFile(vtkStringArray* files, std::string& name, std::string& reason)
{
  for (vtkIdType i = 0; i < files->GetNumberOfValues(); ++i)
  {
    vtkObscuranceErrorCatcher catcher;
    vtkNew<vtkDICOMParser> parser;
    vtkNew<vtkDICOMMetaData> meta;
    catcher.Watch(parser);
    parser->SetMetaData(meta);
    parser->SetFileName(files->GetValue(i).c_str());
    parser->Update();
    const std::string error = catcher.TakeError();
    if (parser->GetErrorCode() != 0 || !error.empty())
    {
      name = BaseName(files->GetValue(i));
      reason = error.empty() ? "parse error" : error;
      return true;
    }
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageReader2> vtkObscuranceDICOMSeries::Open(const std::string& folder,
  const std::string& choice, std::string& error, std::string& description,
  std::vector<std::string>& warnings)
{
  const std::vector<std::string> files = FolderFiles(folder);
  if (files.empty())
  {
    // Only the folder's own files are read: a parent of series folders is not searched.
    vtksys::Directory listing;
    const bool subfolders = listing.Load(folder) && listing.GetNumberOfFiles() > 2;
    error = folder + ": cannot read it as DICOM: the folder holds no files" +
      (subfolders ? " (only folders: give the folder of one series)" : "");
    return nullptr;
  }

  vtkObscuranceErrorCatcher catcher;
  vtkNew<vtkDICOMDirectory> directory;
  catcher.Watch(directory);
  directory->SetDirectoryName(folder.c_str());
  directory->SetScanDepth(1); // the folder's own files, as the other formats read one file
  directory->RequirePixelDataOn();
  directory->IgnoreDicomdirOn(); // the files themselves, not an index that may be stale
  directory->Update();
  const std::string scanError = catcher.TakeError();
  const int seriesCount = directory->GetNumberOfSeries();
  if (seriesCount == 0)
  {
    error = folder + ": cannot read it as DICOM: none of its " + std::to_string(files.size()) +
      " files is a DICOM image" + (scanError.empty() ? "" : " (" + scanError + ")");
    return nullptr;
  }

  int series = -1;
  if (choice.empty())
  {
    if (seriesCount > 1)
    {
      std::string list;
      for (int s = 0; s < seriesCount; ++s)
      {
        list += "; " + DescribeSeries(directory, s);
      }
      error = folder + ": holds " + std::to_string(seriesCount) +
        " DICOM series, choose one with --dicom-series N or UID" + list;
      return nullptr;
    }
    series = 0;
  }
  else
  {
    for (int s = 0; s < seriesCount && series < 0; ++s)
    {
      if (directory->GetSeriesRecord(s).Get(DC::SeriesInstanceUID).AsString() == choice ||
        std::to_string(s + 1) == choice)
      {
        series = s;
      }
    }
    if (series < 0)
    {
      std::string list;
      for (int s = 0; s < seriesCount; ++s)
      {
        list += "; " + DescribeSeries(directory, s);
      }
      error = folder + ": no DICOM series '" + choice + "' (it holds " +
        std::to_string(seriesCount) + ": give a number or a UID)" + list;
      return nullptr;
    }
  }
  description = DescribeSeries(directory, series);
  vtkStringArray* seriesFiles = directory->GetFileNamesForSeries(series);

  // Files of the folder that are in no series: not DICOM, damaged, or without pixels.
  std::set<std::string> inSeries;
  for (int s = 0; s < seriesCount; ++s)
  {
    vtkStringArray* names = directory->GetFileNamesForSeries(s);
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
    {
      inSeries.insert(BaseName(names->GetValue(i)));
    }
  }
  std::vector<std::string> strays;
  for (const auto& name : files)
  {
    if (!inSeries.count(name))
    {
      strays.push_back(name);
    }
  }

  auto reader = vtkSmartPointer<vtkDICOMReader>::New();
  catcher.Watch(reader);
  catcher.Watch(reader->GetExecutive()); // "returned failure for request"
  catcher.Watch(reader->GetSorter());    // its gap warning; ours below names the slices
  reader->SetFileNames(seriesFiles);
  // Rows in the files' order: index j is the DICOM row, and the patient matrix maps the
  // indices to patient coordinates without a flip.
  reader->SetMemoryRowOrderToFileNative();
  reader->AutoRescaleOn();
  reader->TimeAsVectorOff();
  reader->UpdateInformation();
  std::string readError = catcher.TakeError();
  if (!readError.empty() || reader->GetErrorCode() != 0)
  {
    std::string name, reason;
    if (FindUnreadableFile(seriesFiles, name, reason))
    {
      error = folder + ": slice " + name + " cannot be read: " + reason;
    }
    else
    {
      error =
        folder + ": cannot read it as DICOM: " + (readError.empty() ? "read error" : readError);
    }
    return nullptr;
  }
  if (reader->GetTimeDimension() > 1)
  {
    warnings.push_back(folder + ": the series has " + std::to_string(reader->GetTimeDimension()) +
      " time points; reading the first");
    reader->SetDesiredTimeIndex(0);
    reader->UpdateInformation();
  }
  for (const auto& warning : catcher.TakeWarnings())
  {
    // vtk-dicom reports gaps itself ("Series has 1 gaps"); ours below names the slices.
    if (warning.find("gap") == std::string::npos)
    {
      warnings.push_back(folder + ": " + warning);
    }
  }

  // The slices' positions along the normal must be evenly spaced: a larger step is a slice
  // that is missing or could not be read (vtk-dicom would close the gap silently).
  vtkDICOMMetaData* meta = reader->GetMetaData();
  vtkIntArray* fileIndex = reader->GetFileIndexArray();
  vtkIntArray* frameIndex = reader->GetFrameIndexArray();
  vtkMatrix4x4* matrix = reader->GetPatientMatrix();
  const double normal[3] = { matrix->GetElement(0, 2), matrix->GetElement(1, 2),
    matrix->GetElement(2, 2) };
  std::vector<double> along;
  std::vector<std::string> names;
  bool positioned = true;
  for (vtkIdType k = 0; k < fileIndex->GetNumberOfTuples() && positioned; ++k)
  {
    const int file = static_cast<int>(fileIndex->GetComponent(k, 0));
    const int frame = static_cast<int>(frameIndex->GetComponent(k, 0));
    const vtkDICOMValue& position = meta->Get(file, frame, DC::ImagePositionPatient);
    positioned = position.GetNumberOfValues() == 3;
    if (positioned)
    {
      along.push_back(position.GetDouble(0) * normal[0] + position.GetDouble(1) * normal[1] +
        position.GetDouble(2) * normal[2]);
      names.push_back(BaseName(seriesFiles->GetValue(file)));
    }
  }
  if (!positioned)
  {
    warnings.push_back(folder +
      ": slices without ImagePositionPatient: their order and "
      "spacing cannot be checked");
  }
  else if (along.size() >= 3)
  {
    std::vector<double> steps;
    for (std::size_t k = 1; k < along.size(); ++k)
    {
      steps.push_back(along[k] - along[k - 1]);
    }
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double usual = sorted[sorted.size() / 2];
    for (std::size_t k = 0; k < steps.size(); ++k)
    {
      // 5%: positions are written with a few digits; a missing slice doubles the step.
      if (!(usual > 0.0) || std::abs(steps[k] - usual) > 0.05 * usual)
      {
        std::ostringstream message;
        message << folder << ": the slices " << names[k] << " and " << names[k + 1] << " are "
                << steps[k] << " apart where the others are " << usual << ": ";
        if (!strays.empty())
        {
          message << "a slice is missing there, and " << JoinNames(strays)
                  << (strays.size() == 1 ? " is" : " are")
                  << " not a readable DICOM image of the series";
        }
        else if (usual > 0.0 && steps[k] > 1.5 * usual)
        {
          message << std::lround(steps[k] / usual) - 1 << " slice(s) missing";
        }
        else
        {
          message << "uneven slice spacing";
        }
        error = message.str();
        return nullptr;
      }
    }
  }
  if (!strays.empty())
  {
    warnings.push_back(folder + ": ignored " + std::to_string(strays.size()) +
      " file(s) that are not DICOM images of a series: " + JoinNames(strays));
  }
  return reader;
}

//------------------------------------------------------------------------------
void vtkObscuranceDICOMSeries::Geometry(
  vtkImageReader2* reader, double origin[3], double direction[9])
{
  // vtkDICOMReader gives origin 0 and puts ImagePositionPatient and the orientation in the
  // patient matrix: world = M * (ijk * spacing + readerOrigin).
  auto dicom = vtkDICOMReader::SafeDownCast(reader);
  vtkMatrix4x4* m = dicom->GetPatientMatrix();
  const double* o = reader->GetDataOrigin();
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = m->GetElement(r, 3);
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * r + c] = m->GetElement(r, c);
      origin[r] += m->GetElement(r, c) * o[c];
    }
  }
}
