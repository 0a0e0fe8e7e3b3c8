// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Small helpers shared by the unit tests: synthetic images and an error-event catcher.
#ifndef ObscuranceTestUtilities_h
#define ObscuranceTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>

namespace ObscuranceTest
{
/// An image of the given extent whose scalars (type `type`, `components` components) are
/// value(x, y, z, component), in global structured indices.
inline vtkSmartPointer<vtkImageData> MakeImage(const int extent[6], int type,
  const std::function<double(int, int, int, int)>& value, int components = 1,
  const double spacing[3] = nullptr, const double origin[3] = nullptr)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  if (spacing)
  {
    image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  }
  if (origin)
  {
    image->SetOrigin(origin[0], origin[1], origin[2]);
  }
  image->AllocateScalars(type, components);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("scalars");
  vtkIdType id = 0;
  for (int z = extent[4]; z <= extent[5]; ++z)
    for (int y = extent[2]; y <= extent[3]; ++y)
      for (int x = extent[0]; x <= extent[1]; ++x, ++id)
        for (int c = 0; c < components; ++c)
          scalars->SetComponent(id, c, value(x, y, z, c));
  return image;
}

/// Random small integers (many ties), as doubles in [0, levels).
inline std::function<double(int, int, int, int)> RandomLevels(unsigned seed, int levels)
{
  auto engine = std::make_shared<std::mt19937>(seed);
  return [engine, levels](int, int, int, int)
  { return static_cast<double>(std::uniform_int_distribution<int>(0, levels - 1)(*engine)); };
}

/// Counts error (and warning) events of an object.
class EventCounter
{
public:
  explicit EventCounter(vtkObject* object)
  {
    this->Callback = vtkSmartPointer<vtkCallbackCommand>::New();
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* data)
      {
        auto counter = static_cast<EventCounter*>(self);
        const std::string text = data ? static_cast<const char*>(data) : "";
        if (event == vtkCommand::ErrorEvent)
        {
          ++counter->Errors;
          counter->LastError = text;
        }
        else
        {
          ++counter->Warnings;
          counter->LastWarning = text;
        }
      });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  int Errors = 0;
  int Warnings = 0;
  std::string LastError;
  std::string LastWarning;

private:
  vtkSmartPointer<vtkCallbackCommand> Callback;
};

inline double MaxAbsDifference(
  vtkDataArray* array, const std::vector<double>& reference, int components = 1)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    for (int c = 0; c < components; ++c)
    {
      const double d = std::abs(array->GetComponent(i, c) - reference[components * i + c]);
      worst = std::max(worst, std::isnan(d) ? 1e300 : d);
    }
  return worst;
}
}

#endif
