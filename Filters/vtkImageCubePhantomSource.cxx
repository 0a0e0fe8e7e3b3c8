#include "vtkImageCubePhantomSource.h"

#include "vtkPhantomSourceHelpers.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkImageCubePhantomSource);

//------------------------------------------------------------------------------
vtkImageCubePhantomSource::vtkImageCubePhantomSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkImageCubePhantomSource::GetEffectiveWallThickness() const
{
  const int automatic = std::max(1, this->Size / 16);
  return std::min(this->Size, this->WallThickness > 0 ? this->WallThickness : automatic);
}

//------------------------------------------------------------------------------
int vtkImageCubePhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPhantomSourceHelpers::SetCubicInformation(
    outputVector->GetInformationObject(0), this->Size);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageCubePhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkPhantomSourceHelpers::Piece piece;
  if (!vtkPhantomSourceHelpers::AllocatePiece(outInfo, output, piece))
  {
    vtkErrorMacro("Cannot allocate the phantom's scalars");
    return 0;
  }
  if (piece.IsEmpty())
  {
    return 1;
  }

  const int t = this->GetEffectiveWallThickness();
  const int* e = piece.Extent;
  const int width = e[1] - e[0] + 1;
  // Labels depend on the global index only, so every piece matches the whole volume.
  vtkSMPTools::For(e[4], e[5] + 1, [&](int zBegin, int zEnd) {
    for (int z = zBegin; z < zEnd; ++z)
    {
      for (int y = e[2]; y <= e[3]; ++y)
      {
        unsigned char* row = piece.Row(y, z);
        if (z < t)
        {
          std::memset(row, FloorLabel, width);
          continue;
        }
        // x < t is the left wall whatever y is; beyond it the row is right wall or empty.
        const unsigned char rest = y < t ? RightWallLabel : EmptyLabel;
        const int split = std::min(std::max(t, e[0]), e[1] + 1); // first x that is not wall
        std::memset(row, LeftWallLabel, split - e[0]);
        std::memset(row + (split - e[0]), rest, e[1] + 1 - split);
      }
    }
  });
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageCubePhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "WallThickness: " << this->WallThickness
     << (this->WallThickness == 0 ? " (automatic)" : "") << "\n";
  os << indent << "EffectiveWallThickness: " << this->GetEffectiveWallThickness() << "\n";
}
