#include "vtkImageConcentricSpheresSource.h"

#include "vtkPhantomSourceHelpers.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <sstream>
#include <string>

vtkStandardNewMacro(vtkImageConcentricSpheresSource);

namespace
{
/// Why the radii and densities are unusable, or an empty string when they are fine.
std::string ParameterProblem(const double radii[3], const int densities[3])
{
  std::ostringstream problem;
  // Written as negations so that NaN radii fail too.
  if (!(radii[0] <= 1.0 && radii[0] > radii[1] && radii[1] > radii[2] && radii[2] > 0.0))
  {
    problem << "Radii must be strictly decreasing and in (0, 1], got (" << radii[0] << ", "
            << radii[1] << ", " << radii[2] << ")";
  }
  else if (!(densities[0] >= 0 && densities[0] < densities[1] && densities[1] < densities[2] &&
             densities[2] <= 255))
  {
    problem << "Densities must be strictly increasing and in [0, 255], got (" << densities[0]
            << ", " << densities[1] << ", " << densities[2] << ")";
  }
  return problem.str();
}
} // namespace

//------------------------------------------------------------------------------
vtkImageConcentricSpheresSource::vtkImageConcentricSpheresSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
bool vtkImageConcentricSpheresSource::HasValidParameters() const
{
  return ParameterProblem(this->Radii, this->Densities).empty();
}

//------------------------------------------------------------------------------
int vtkImageConcentricSpheresSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPhantomSourceHelpers::SetCubicInformation(
    outputVector->GetInformationObject(0), this->Size);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageConcentricSpheresSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const std::string problem = ParameterProblem(this->Radii, this->Densities);
  if (!problem.empty())
  {
    output->Initialize();
    vtkErrorMacro(<< problem);
    return 0;
  }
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

  // Squared distances in doubles are exact for these grids, so the shells do not depend on
  // the piece nor on the thread.
  const double centre = 0.5 * (this->Size - 1);
  double limit[3];
  unsigned char value[3];
  for (int s = 0; s < 3; ++s)
  {
    limit[s] = this->Radii[s] * centre * this->Radii[s] * centre;
    value[s] = static_cast<unsigned char>(this->Densities[s]);
  }
  const int* e = piece.Extent;
  vtkSMPTools::For(e[4], e[5] + 1, [&](int zBegin, int zEnd) {
    for (int z = zBegin; z < zEnd; ++z)
    {
      const double dz = z - centre;
      for (int y = e[2]; y <= e[3]; ++y)
      {
        const double dy = y - centre;
        unsigned char* row = piece.Row(y, z);
        for (int x = e[0]; x <= e[1]; ++x)
        {
          const double dx = x - centre;
          const double r2 = dx * dx + dy * dy + dz * dz;
          unsigned char v = 0;
          if (r2 <= limit[2])
          {
            v = value[2];
          }
          else if (r2 <= limit[1])
          {
            v = value[1];
          }
          else if (r2 <= limit[0])
          {
            v = value[0];
          }
          row[x - e[0]] = v;
        }
      }
    }
  });
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageConcentricSpheresSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Radii: (" << this->Radii[0] << ", " << this->Radii[1] << ", "
     << this->Radii[2] << ")\n";
  os << indent << "Densities: (" << this->Densities[0] << ", " << this->Densities[1] << ", "
     << this->Densities[2] << ")\n";
}
