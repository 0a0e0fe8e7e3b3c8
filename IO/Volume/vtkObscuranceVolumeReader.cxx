// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVolumeReader.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkObscuranceDICOMSeries.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPImageDataReader.h"
#include "vtkXMLReader.h"
#include "vtksys/SystemTools.hxx"
#if VTK_MODULE_ENABLE_Obscurance_IO
#include "vtkObscuranceVDBReader.h"
#endif

#include <algorithm>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkObscuranceVolumeReader);

class vtkObscuranceVolumeReader::vtkInternals
{
public:
  vtkSmartPointer<vtkAlgorithm> Reader; // the format's own reader, once prepared
  std::string Format;
  std::string Error;
  std::string SeriesDescription;
  bool IsDICOM = false;
  bool ReadsExtents = false; // VTK XML: reads only the requested extent (pieces, streaming)
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  vtkObscuranceErrorCatcher Catcher;
};

namespace
{
std::string LowerExtension(const std::string& path)
{
  std::string extension = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// VTK's .pvti reader fills a missing or unreadable piece with whatever memory held, without
/// an error: every piece the summary names must exist and be a VTK XML image.  Returns the
/// problem, or an empty string.
std::string CheckParallelPieces(const std::string& path)
{
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  if (!parser->Parse() || !parser->GetRootElement())
  {
    return "not an XML file";
  }
  vtkXMLDataElement* image = parser->GetRootElement()->FindNestedElementWithName("PImageData");
  if (!image)
  {
    return "no PImageData element";
  }
  const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  int pieces = 0;
  for (int i = 0; i < image->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* piece = image->GetNestedElement(i);
    if (std::string(piece->GetName()) != "Piece")
    {
      continue;
    }
    ++pieces;
    const char* source = piece->GetAttribute("Source");
    if (!source || !*source)
    {
      return "piece " + std::to_string(pieces - 1) + " has no Source";
    }
    const std::string file = vtksys::SystemTools::FileIsFullPath(source)
      ? std::string(source)
      : (folder.empty() ? std::string(source) : folder + "/" + source);
    vtkNew<vtkXMLImageDataReader> reader;
    if (!vtksys::SystemTools::FileExists(file, true) || !reader->CanReadFile(file.c_str()))
    {
      return "piece " + std::to_string(pieces - 1) + " (" + std::string(source) +
        ") is missing or not a VTK XML image";
    }
  }
  return pieces > 0 ? std::string() : std::string("no pieces");
}

const char* RawTypeName(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      return "uint8";
    case VTK_SIGNED_CHAR:
      return "int8";
    case VTK_UNSIGNED_SHORT:
      return "uint16";
    case VTK_SHORT:
      return "int16";
    case VTK_UNSIGNED_INT:
      return "uint32";
    case VTK_INT:
      return "int32";
    case VTK_FLOAT:
      return "float32";
    case VTK_DOUBLE:
      return "float64";
    default:
      return nullptr;
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkObscuranceVolumeReader::vtkObscuranceVolumeReader()
  : RawScalarType(VTK_UNSIGNED_CHAR)
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkObscuranceVolumeReader::~vtkObscuranceVolumeReader()
{
  this->SetFileName(nullptr);
  this->SetDICOMSeries(nullptr);
}

//------------------------------------------------------------------------------
int vtkObscuranceVolumeReader::RawScalarTypeFromName(const char* name, int& size)
{
  static const struct
  {
    const char* Name;
    int Type, Size;
  } types[] = { { "uint8", VTK_UNSIGNED_CHAR, 1 }, { "int8", VTK_SIGNED_CHAR, 1 },
    { "uint16", VTK_UNSIGNED_SHORT, 2 }, { "int16", VTK_SHORT, 2 },
    { "uint32", VTK_UNSIGNED_INT, 4 }, { "int32", VTK_INT, 4 }, { "float32", VTK_FLOAT, 4 },
    { "float64", VTK_DOUBLE, 8 } };
  for (const auto& type : types)
  {
    if (name && std::string(name) == type.Name)
    {
      size = type.Size;
      return type.Type;
    }
  }
  size = 0;
  return VTK_VOID;
}

bool vtkObscuranceVolumeReader::SetRawScalarTypeFromName(const char* name)
{
  int size = 0;
  const int type = RawScalarTypeFromName(name, size);
  if (type == VTK_VOID)
  {
    return false;
  }
  this->SetRawScalarType(type);
  return true;
}

bool vtkObscuranceVolumeReader::CanReadOpenVDB()
{
#if VTK_MODULE_ENABLE_Obscurance_IO
  return true;
#else
  return false;
#endif
}

const char* vtkObscuranceVolumeReader::GetFormatName()
{
  return this->Internals->Format.c_str();
}

const char* vtkObscuranceVolumeReader::GetErrorMessage()
{
  return this->Internals->Error.c_str();
}

const char* vtkObscuranceVolumeReader::GetDICOMSeriesDescription()
{
  return this->Internals->SeriesDescription.c_str();
}

//------------------------------------------------------------------------------
bool vtkObscuranceVolumeReader::Fail(const std::string& message, unsigned long code)
{
  this->Internals->Error = message;
  this->Internals->Reader = nullptr;
  this->SetErrorCode(code);
  vtkErrorMacro(<< message);
  return false;
}

bool vtkObscuranceVolumeReader::PrepareRawReader(const std::string& path)
{
  int size = 0;
  const char* typeName = RawTypeName(this->RawScalarType);
  RawScalarTypeFromName(typeName, size);
  if (!typeName)
  {
    return this->Fail(path + ": unsupported raw scalar type " + std::to_string(this->RawScalarType),
      vtkErrorCode::UnrecognizedFileTypeError);
  }
  const int* dims = this->RawDimensions;
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    return this->Fail(path + ": raw dimensions must be positive", vtkErrorCode::FileFormatError);
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!(this->RawSpacing[i] > 0.0))
    {
      return this->Fail(path + ": raw spacing must be positive", vtkErrorCode::FileFormatError);
    }
  }
  const unsigned long long expected = static_cast<unsigned long long>(this->RawHeaderBytes) +
    static_cast<unsigned long long>(dims[0]) * dims[1] * dims[2] * size;
  const unsigned long long actual = vtksys::SystemTools::FileLength(path);
  if (vtksys::SystemTools::FileIsDirectory(path) || actual != expected)
  {
    std::ostringstream message;
    message << path << ": the raw file holds " << actual << " bytes, but --raw-dims " << dims[0]
            << "," << dims[1] << "," << dims[2] << " of " << typeName << " with a "
            << this->RawHeaderBytes << "-byte header need " << expected;
    return this->Fail(message.str(), vtkErrorCode::PrematureEndOfFileError);
  }
  auto raw = vtkSmartPointer<vtkImageReader2>::New();
  raw->SetFileName(path.c_str());
  raw->SetFileDimensionality(3);
  raw->SetDataScalarType(this->RawScalarType);
  raw->SetNumberOfScalarComponents(1);
  raw->SetDataExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1);
  raw->SetDataSpacing(this->RawSpacing);
  raw->SetDataOrigin(this->RawOrigin);
  raw->SetHeaderSize(static_cast<unsigned long>(this->RawHeaderBytes));
  raw->FileLowerLeftOn(); // the file's first row is y = 0, as in VTK's own images
  if (this->RawBigEndian)
  {
    raw->SetDataByteOrderToBigEndian();
  }
  else
  {
    raw->SetDataByteOrderToLittleEndian();
  }
  this->Internals->Reader = raw;
  this->Internals->Format = "raw";
  return true;
}

bool vtkObscuranceVolumeReader::PrepareReader()
{
  vtkInternals& in = *this->Internals;
  in.Reader = nullptr;
  in.Format.clear();
  in.Error.clear();
  in.SeriesDescription.clear();
  in.IsDICOM = false;
  in.ReadsExtents = false;
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    return this->Fail("no file name given", vtkErrorCode::NoFileNameError);
  }
  const std::string path = this->FileName;
  if (!vtksys::SystemTools::FileExists(path))
  {
    return this->Fail(path + ": no such file or folder", vtkErrorCode::CannotOpenFileError);
  }
  const bool raw =
    this->RawDimensions[0] != 0 || this->RawDimensions[1] != 0 || this->RawDimensions[2] != 0;
  const std::string extension = LowerExtension(path);
  if (raw)
  {
    return this->PrepareRawReader(path);
  }
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    std::vector<std::string> warnings;
    auto dicom = vtkObscuranceDICOMSeries::Open(
      path, this->DICOMSeries ? this->DICOMSeries : "", in.Error, in.SeriesDescription, warnings);
    for (const auto& warning : warnings)
    {
      vtkWarningMacro(<< warning);
    }
    in.Format = "DICOM";
    if (!dicom)
    {
      return this->Fail(in.Error, vtkErrorCode::FileFormatError);
    }
    vtkObscuranceDICOMSeries::Geometry(dicom, in.Origin, in.Direction);
    in.Reader = dicom;
    in.IsDICOM = true;
    return true;
  }
  if (extension == ".vti" || extension == ".pvti")
  {
    const bool parallel = extension == ".pvti";
    vtkSmartPointer<vtkXMLReader> xml;
    if (parallel)
    {
      xml = vtkSmartPointer<vtkXMLPImageDataReader>::New();
    }
    else
    {
      xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    }
    in.Catcher.Watch(xml);
    const bool readable = xml->CanReadFile(path.c_str()) != 0;
    in.Catcher.TakeError();
    in.Catcher.TakeWarnings();
    in.Format = parallel ? "VTK parallel XML image" : "VTK XML image";
    if (!readable)
    {
      return this->Fail(
        path + ": not a " + in.Format + " (" + extension + ") file", vtkErrorCode::FileFormatError);
    }
    const std::string pieceProblem = parallel ? CheckParallelPieces(path) : std::string();
    if (!pieceProblem.empty())
    {
      return this->Fail(path + ": " + pieceProblem, vtkErrorCode::FileFormatError);
    }
    xml->SetFileName(path.c_str());
    in.Reader = xml;
    in.ReadsExtents = true;
    return true;
  }
  if (extension == ".vdb")
  {
    in.Format = "OpenVDB";
#if VTK_MODULE_ENABLE_Obscurance_IO
    if (!vtkObscuranceVDBReader::CanReadFile(path.c_str()))
    {
      return this->Fail(path + ": not an OpenVDB (.vdb) file", vtkErrorCode::FileFormatError);
    }
    auto vdb = vtkSmartPointer<vtkObscuranceVDBReader>::New();
    vdb->SetFileName(path.c_str());
    in.Reader = vdb;
    return true;
#else
    return this->Fail(path +
        ": .vdb files need OpenVDB support, and this build has none (the Obscurance::IO "
        "module); use .vti",
      vtkErrorCode::UnrecognizedFileTypeError);
#endif
  }
  if (extension == ".mha" || extension == ".mhd")
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    in.Format = "MetaImage";
    if (!meta->CanReadFile(path.c_str()))
    {
      return this->Fail(path + ": not a MetaImage (.mha/.mhd) file", vtkErrorCode::FileFormatError);
    }
    meta->SetFileName(path.c_str());
    in.Reader = meta;
    return true;
  }
  if (extension == ".nrrd" || extension == ".nhdr")
  {
    auto nrrd = vtkSmartPointer<vtkNrrdReader>::New();
    in.Format = "NRRD";
    if (!nrrd->CanReadFile(path.c_str()))
    {
      return this->Fail(path + ": not a NRRD (.nrrd/.nhdr) file", vtkErrorCode::FileFormatError);
    }
    nrrd->SetFileName(path.c_str());
    in.Reader = nrrd;
    return true;
  }
  return this->Fail(path + ": unknown file type '" +
      vtksys::SystemTools::GetFilenameLastExtension(path) +
      "' (expected .vti, .mha, .mhd, .nrrd, .nhdr or .vdb, a DICOM folder, or raw data with "
      "--raw-dims)",
    vtkErrorCode::UnrecognizedFileTypeError);
}

//------------------------------------------------------------------------------
int vtkObscuranceVolumeReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->PrepareReader())
  {
    return 0;
  }
  vtkInternals& in = *this->Internals;
  in.Catcher.Watch(in.Reader);
  in.Catcher.Watch(in.Reader->GetExecutive());
  in.Reader->UpdateInformation();
  const std::string error = in.Catcher.TakeError();
  for (const auto& warning : in.Catcher.TakeWarnings())
  {
    vtkWarningMacro(<< this->FileName << ": " << warning);
  }
  if (!error.empty())
  {
    return this->Fail(
      std::string(this->FileName) + ": cannot read it as " + in.Format + ": " + error,
      vtkErrorCode::FileFormatError);
  }
  vtkInformation* inner = in.Reader->GetOutputInformation(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->CopyEntry(inner, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  outInfo->CopyEntry(inner, vtkDataObject::SPACING());
  outInfo->CopyEntry(inner, vtkDataObject::ORIGIN());
  outInfo->CopyEntry(inner, vtkDataObject::DIRECTION());
  outInfo->CopyEntry(inner, vtkDataObject::POINT_DATA_VECTOR());
  if (in.IsDICOM)
  {
    outInfo->Set(vtkDataObject::ORIGIN(), in.Origin, 3);
    outInfo->Set(vtkDataObject::DIRECTION(), in.Direction, 9);
  }
  return 1;
}

int vtkObscuranceVolumeReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInternals& in = *this->Internals;
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!in.Reader)
  {
    return 0; // RequestInformation failed and said why
  }
  if (in.ReadsExtents)
  {
    // Only the extent downstream asks for: a piece per MPI rank, or a streamed block.
    int extent[6];
    vtkStreamingDemandDrivenPipeline::GetUpdateExtent(
      outputVector->GetInformationObject(0), extent);
    in.Reader->UpdateExtent(extent);
  }
  else
  {
    in.Reader->Update();
  }
  const std::string error = in.Catcher.TakeError();
  for (const auto& warning : in.Catcher.TakeWarnings())
  {
    vtkWarningMacro(<< this->FileName << ": " << warning);
  }
  vtkImageData* image = vtkImageData::SafeDownCast(in.Reader->GetOutputDataObject(0));
  if (!error.empty() || !image || image->GetNumberOfPoints() == 0 ||
    image->GetPointData()->GetNumberOfArrays() == 0)
  {
    output->Initialize();
    return this->Fail(std::string(this->FileName) + ": cannot read it as " + in.Format +
        (error.empty() ? ": no voxels" : ": " + error),
      vtkErrorCode::FileFormatError);
  }
  output->ShallowCopy(image);
  if (in.IsDICOM)
  {
    output->SetOrigin(in.Origin);
    output->SetDirectionMatrix(in.Direction);
    if (vtkDataArray* scalars = output->GetPointData()->GetScalars())
    {
      if (!scalars->GetName())
      {
        scalars->SetName("scalars");
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "RawDimensions: " << this->RawDimensions[0] << ", " << this->RawDimensions[1]
     << ", " << this->RawDimensions[2] << "\n";
  os << indent << "RawScalarType: " << this->RawScalarType << "\n";
  os << indent << "RawSpacing: " << this->RawSpacing[0] << ", " << this->RawSpacing[1] << ", "
     << this->RawSpacing[2] << "\n";
  os << indent << "RawOrigin: " << this->RawOrigin[0] << ", " << this->RawOrigin[1] << ", "
     << this->RawOrigin[2] << "\n";
  os << indent << "RawBigEndian: " << this->RawBigEndian << "\n";
  os << indent << "RawHeaderBytes: " << this->RawHeaderBytes << "\n";
  os << indent << "DICOMSeries: " << (this->DICOMSeries ? this->DICOMSeries : "(none)") << "\n";
  os << indent << "Format: " << this->Internals->Format << "\n";
  os << indent << "ErrorMessage: " << this->Internals->Error << "\n";
}
