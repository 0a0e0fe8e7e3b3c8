#include "vtkViewpointSaliency.h"

#include "vtkObscuranceDirections.h"
#include "vtkObscuranceLineGeometry.h"

#include "vtkAlgorithmOutput.h"
#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <thread>
#include <type_traits>

vtkStandardNewMacro(vtkViewpointSaliency);
vtkCxxSetObjectMacro(vtkViewpointSaliency, OpacityTransferFunction, vtkPiecewiseFunction);

namespace
{
/// Views that share a pass over the data (bounded so that their rays stay cache-sized).
constexpr std::size_t ViewsPerBatch = 8;

// The row sweep is most of the work; on x86-64 it gets an AVX2 clone, picked at run time,
// besides the baseline (SSE2) one.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define VIEWPOINT_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VIEWPOINT_CLONES
#endif

/// Fills the opacities from the volume's scalars (a table for 8/16-bit types).
struct OpacityWorker
{
  template <typename ArrayT>
  void operator()(
    ArrayT* array, vtkPiecewiseFunction* function, int component, std::vector<float>& alpha) const
  {
    using T = vtk::GetAPIType<ArrayT>;
    const auto tuples = vtk::DataArrayTupleRange(array);
    const vtkIdType n = static_cast<vtkIdType>(alpha.size());
    auto opacity = [function](double value) {
      if (std::isnan(value))
      {
        return 0.0f;
      }
      return static_cast<float>(std::min(1.0, std::max(0.0, function->GetValue(value))));
    };
    function->GetValue(0.0); // builds the function's internal state before the threads read it
    if constexpr (std::is_integral<T>::value && sizeof(T) <= 2)
    {
      const long lowest = static_cast<long>(std::numeric_limits<T>::lowest());
      const long count = static_cast<long>(std::numeric_limits<T>::max()) - lowest + 1;
      std::vector<float> table(static_cast<std::size_t>(count));
      for (long v = 0; v < count; ++v)
      {
        table[v] = opacity(static_cast<double>(v + lowest));
      }
      vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          alpha[i] = table[static_cast<long>(tuples[i][component]) - lowest];
        }
      });
    }
    else
    {
      vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          alpha[i] = opacity(static_cast<double>(tuples[i][component]));
        }
      });
    }
  }
};

/// Fills alpha S from the saliency array (NaN and negative saliencies count as 0).
struct SaliencyWorker
{
  template <typename ArrayT>
  void operator()(
    ArrayT* array, const std::vector<float>& alpha, std::vector<float>& weighted) const
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    vtkSMPTools::For(0, static_cast<vtkIdType>(alpha.size()), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double s = static_cast<double>(values[i]);
        weighted[i] = s > 0.0 ? alpha[i] * static_cast<float>(s) : 0.0f;
      }
    });
  }
};

/**
 * The volume in one memory layout, with axis Axes[0] fastest.  Every view sweeps a layout
 * whose fastest axis is its first minor axis, so that the voxels of a row belong to
 * consecutive rays.
 */
struct Layout
{
  int Axes[3];
  int Size[3];                  // voxels along Axes[0], Axes[1], Axes[2]
  std::vector<float> Alpha;     // alpha, Axes[0] fastest
  std::vector<float> Weighted;  // alpha S, same layout
  std::vector<int> First, Last; // per row (Axes[1], Axes[2]): the range with opacity > 0
};

/// One view's geometry: rays, key tables and sweep directions.
struct View
{
  double U[3];
  const Layout* Data = nullptr;
  int Width[2] = { 0, 0 };                      // keys along the minor axes a, b
  bool Descending[3] = { false, false, false }; // per layout axis: start from the high end
  std::vector<vtkIdType> Key[3];                // per layout axis 1, 2: key contributions
  vtkIdType Base = 0;
  double PixelArea = 0.0;
  int Group = 0; // layout and sweep directions: views of a group share a pass
};

/**
 * Composites voxels lo..hi of a row into their rays (t[i] is voxel i's ray) and returns
 * sum alpha S T.  Transmittances are floats: they are read and written once per voxel and
 * view, and halving them halves the memory traffic that bounds the sweep.  Eight partial
 * sums keep the additions independent, so that they pipeline and vectorise.
 */
VIEWPOINT_CLONES double SweepRow(
  const float* alpha, const float* weighted, float* t, int lo, int hi)
{
  float partial[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  double sum = 0.0;
  int i = lo;
  while (i + 7 <= hi)
  {
    // Flush the float partial sums to double every 64 voxels to bound their rounding.
    const int stop = std::min(hi - 7, i + 64);
    for (; i <= stop; i += 8)
    {
      for (int l = 0; l < 8; ++l)
      {
        const float before = t[i + l];
        partial[l] += weighted[i + l] * before;
        t[i + l] = before - before * alpha[i + l];
      }
    }
    for (float& p : partial)
    {
      sum += p;
      p = 0.0f;
    }
  }
  for (; i <= hi; ++i)
  {
    const float before = t[i];
    sum += static_cast<double>(weighted[i]) * before;
    t[i] = before - before * alpha[i];
  }
  return sum;
}

/// Accumulates a batch of views of the same group in one sweep of their layout.
void SweepBatch(const std::vector<View*>& batch, double threshold, std::vector<double>& saliency,
  std::vector<double>& area, const std::vector<std::size_t>& index, const std::atomic<bool>& abort)
{
  const Layout& layout = *batch[0]->Data;
  const View& lead = *batch[0]; // the sweep order, shared by the batch
  std::vector<std::vector<float>> transmittance(batch.size());
  std::vector<double> sums(batch.size(), 0.0);
  for (std::size_t v = 0; v < batch.size(); ++v)
  {
    transmittance[v].assign(
      static_cast<std::size_t>(batch[v]->Width[0]) * batch[v]->Width[1], 1.0f);
  }
  const int n1 = layout.Size[1];
  const int n2 = layout.Size[2];
  for (int s2 = 0; s2 < n2; ++s2)
  {
    if (abort)
    {
      return;
    }
    const int k = lead.Descending[2] ? n2 - 1 - s2 : s2;
    for (int s1 = 0; s1 < n1; ++s1)
    {
      const int j = lead.Descending[1] ? n1 - 1 - s1 : s1;
      const std::size_t row = static_cast<std::size_t>(j) + static_cast<std::size_t>(n1) * k;
      const int lo = layout.First[row];
      const int hi = layout.Last[row];
      if (lo > hi)
      {
        continue;
      }
      // Along the fastest axis every voxel is on its own ray: any order is front to back.
      const std::size_t start = row * layout.Size[0];
      const float* alpha = layout.Alpha.data() + start;
      const float* weighted = layout.Weighted.data() + start;
      for (std::size_t v = 0; v < batch.size(); ++v)
      {
        const View& view = *batch[v];
        float* t = transmittance[v].data() + view.Base + view.Key[1][j] + view.Key[2][k];
        sums[v] += SweepRow(alpha, weighted, t, lo, hi);
      }
    }
  }
  for (std::size_t v = 0; v < batch.size(); ++v)
  {
    vtkIdType covered = 0;
    for (float t : transmittance[v])
    {
      covered += (1.0 - static_cast<double>(t) > threshold) ? 1 : 0;
    }
    saliency[index[v]] = sums[v];
    area[index[v]] = static_cast<double>(covered) * batch[v]->PixelArea;
  }
}

/// The range of each row's voxels with opacity > 0 (empty rows: First > Last).
void FindRowRanges(Layout& layout)
{
  const std::size_t rows = static_cast<std::size_t>(layout.Size[1]) * layout.Size[2];
  layout.First.resize(rows);
  layout.Last.resize(rows);
  vtkSMPTools::For(0, static_cast<vtkIdType>(rows), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType row = begin; row < end; ++row)
    {
      const float* alpha = layout.Alpha.data() + row * layout.Size[0];
      int lo = 0;
      int hi = layout.Size[0] - 1;
      while (lo <= hi && !(alpha[lo] > 0.0f))
      {
        ++lo;
      }
      while (hi >= lo && !(alpha[hi] > 0.0f))
      {
        --hi;
      }
      layout.First[row] = lo;
      layout.Last[row] = hi;
    }
  });
}

/// The y-fastest layout (y, x, z) from the x-fastest one, slice by slice.
void Transpose(const Layout& in, Layout& out)
{
  const int nx = in.Size[0];
  const int ny = in.Size[1];
  const int nz = in.Size[2];
  const int axes[3] = { 1, 0, 2 };
  std::copy(axes, axes + 3, out.Axes);
  out.Size[0] = ny;
  out.Size[1] = nx;
  out.Size[2] = nz;
  out.Alpha.resize(in.Alpha.size());
  out.Weighted.resize(in.Weighted.size());
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  vtkSMPTools::For(0, nz, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType z = begin; z < end; ++z)
    {
      for (const auto& arrays :
        { std::make_pair(&in.Alpha, &out.Alpha), std::make_pair(&in.Weighted, &out.Weighted) })
      {
        const float* source = arrays.first->data() + z * plane;
        float* destination = arrays.second->data() + z * plane;
        for (int x = 0; x < nx; ++x)
        {
          for (int y = 0; y < ny; ++y)
          {
            destination[static_cast<std::size_t>(x) * ny + y] =
              source[static_cast<std::size_t>(y) * nx + x];
          }
        }
      }
    }
  });
}

/// Rays, key tables and sweep order of one view.
void SetUpView(const glm::dvec3& u, const int extent[6], const double spacing[3],
  const Layout* layouts[3], View& view)
{
  const glm::dvec3 s(spacing[0], spacing[1], spacing[2]);
  vtkObscuranceLineGeometry line;
  const int m = vtkObscuranceLineGeometry::MajorAxis(u / s);
  line.Build(u, s, extent[2 * m], extent[2 * m + 1]);
  const int a = line.Minor[0];
  const int b = line.Minor[1];
  for (int j = 0; j < 3; ++j)
  {
    view.U[j] = u[j];
  }
  view.Data = layouts[a];
  const Layout& layout = *view.Data;

  // Keys o_j = i_j - Off_j(i_m) over the extent, shifted to start at 0.
  int minOff[2], maxOff[2], lo[2];
  for (int c = 0; c < 2; ++c)
  {
    line.OffsetRange(c, extent[2 * m], extent[2 * m + 1], minOff[c], maxOff[c]);
    const int axis = line.Minor[c];
    lo[c] = extent[2 * axis] - maxOff[c];
    view.Width[c] = extent[2 * axis + 1] - minOff[c] - lo[c] + 1;
  }
  const vtkIdType wa = view.Width[0];
  // Layout axis 0 is a: its local index i adds i to the key.
  view.Base = extent[2 * a] - lo[0] - wa * lo[1];
  for (int l = 1; l < 3; ++l)
  {
    const int axis = layout.Axes[l];
    const int n = layout.Size[l];
    view.Key[l].resize(n);
    for (int i = 0; i < n; ++i)
    {
      const int g = extent[2 * axis] + i;
      view.Key[l][i] = axis == m
        ? -static_cast<vtkIdType>(line.OffsetAt(0, g)) - wa * line.OffsetAt(1, g)
        : wa * g;
    }
  }
  // Towards the viewer, coordinate j moves with the sign of v_j: sweep from that side.
  const glm::dvec3 v = u / s;
  for (int l = 0; l < 3; ++l)
  {
    view.Descending[l] = v[layout.Axes[l]] > 0.0;
  }
  view.PixelArea = spacing[a] * spacing[b] * std::abs(u[m]);
  view.Group = 8 * a + 4 * (view.Descending[2] ? 1 : 0) + 2 * (view.Descending[1] ? 1 : 0);
}
} // namespace

//------------------------------------------------------------------------------
vtkViewpointSaliency::vtkViewpointSaliency()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetInputArrayToProcess(1, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Saliency");
}

//------------------------------------------------------------------------------
vtkViewpointSaliency::~vtkViewpointSaliency()
{
  this->SetOpacityTransferFunction(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkViewpointSaliency::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->OpacityTransferFunction)
  {
    time = std::max(time, this->OpacityTransferFunction->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
void vtkViewpointSaliency::SetSaliencyInputConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkViewpointSaliency::SetSaliencyInputData(vtkDataObject* data)
{
  this->SetInputData(1, data);
}

//------------------------------------------------------------------------------
int vtkViewpointSaliency::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkViewpointSaliency::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

//------------------------------------------------------------------------------
int vtkViewpointSaliency::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every view needs every voxel.
  for (int port = 0; port < 2; ++port)
  {
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
    {
      vtkInformation* inInfo = inputVector[port]->GetInformationObject(c);
      if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        int whole[6];
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
        inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkViewpointSaliency::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->MostSalientView = this->LeastSalientView = this->MostSalientPerUnitAreaView = -1;
  this->Directions.clear();
  vtkTable* output = vtkTable::GetData(outputVector);
  vtkImageData* volume = vtkImageData::GetData(inputVector[0]);
  vtkImageData* saliencyImage = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkImageData::GetData(inputVector[1])
    : volume;
  if (!output || !volume || !saliencyImage)
  {
    vtkErrorMacro("The inputs must be vtkImageData (the volume, and optionally the saliency)");
    return 0;
  }
  output->Initialize();

  if (!vtkObscuranceDirections::IsValidCount(this->NumberOfViewpoints))
  {
    vtkErrorMacro(
      "NumberOfViewpoints must be 12, 42, 162, 642 or 2562, not " << this->NumberOfViewpoints);
    return 0;
  }
  if (!this->OpacityTransferFunction)
  {
    vtkErrorMacro("No OpacityTransferFunction: visibility needs the rendering's opacity");
    return 0;
  }
  int extent[6];
  volume->GetExtent(extent);
  for (int j = 0; j < 3; ++j)
  {
    if (extent[2 * j] > extent[2 * j + 1])
    {
      vtkErrorMacro("The volume has no voxels (zero-length axis " << j << ")");
      return 0;
    }
  }
  if (!std::equal(extent, extent + 6, saliencyImage->GetExtent()))
  {
    vtkErrorMacro("The saliency image's extent differs from the volume's");
    return 0;
  }
  double spacing[3];
  volume->GetSpacing(spacing);
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !std::isfinite(spacing[j]))
    {
      vtkErrorMacro("Volume spacing must be positive and finite, got ("
        << spacing[0] << ", " << spacing[1] << ", " << spacing[2] << ")");
      return 0;
    }
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars)
  {
    vtkErrorMacro("No volume scalars (set point scalars or SetInputArrayToProcess(0, ...))");
    return 0;
  }
  if (this->InputComponent >= scalars->GetNumberOfComponents())
  {
    vtkErrorMacro("InputComponent " << this->InputComponent << " does not exist: the array has "
                                    << scalars->GetNumberOfComponents() << " components");
    return 0;
  }
  vtkDataArray* saliency = this->GetInputArrayToProcess(1, saliencyImage);
  if (!saliency)
  {
    const char* name = this->GetInputArrayInformation(1)->Get(vtkDataObject::FIELD_NAME());
    vtkErrorMacro("No saliency array '" << (name ? name : "")
                                        << "' (connect vtkImageSaliency's output with "
                                           "SetSaliencyInputConnection)");
    return 0;
  }
  if (saliency->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(
      "The saliency array must have 1 component, not " << saliency->GetNumberOfComponents());
    return 0;
  }
  const vtkIdType n = volume->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() != n || saliency->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The scalars and the saliency must have one tuple per voxel");
    return 0;
  }

  // Per voxel: opacity and opacity x saliency, x fastest; a y-fastest copy for the views
  // whose first minor axis is y (major axis x).
  const int dims[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 };
  Layout layoutX, layoutY;
  const int xFirst[3] = { 0, 1, 2 };
  std::copy(xFirst, xFirst + 3, layoutX.Axes);
  std::copy(dims, dims + 3, layoutX.Size);
  layoutX.Alpha.resize(static_cast<std::size_t>(n));
  layoutX.Weighted.resize(static_cast<std::size_t>(n));
  OpacityWorker opacityWorker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, opacityWorker, this->OpacityTransferFunction, this->InputComponent, layoutX.Alpha))
  {
    opacityWorker(scalars, this->OpacityTransferFunction, this->InputComponent, layoutX.Alpha);
  }
  SaliencyWorker saliencyWorker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        saliency, saliencyWorker, layoutX.Alpha, layoutX.Weighted))
  {
    saliencyWorker(saliency, layoutX.Alpha, layoutX.Weighted);
  }
  const std::vector<glm::dvec3> directions =
    vtkObscuranceDirections::Generate(this->NumberOfViewpoints);
  const glm::dvec3 s(spacing[0], spacing[1], spacing[2]);
  bool majorX = false;
  for (const auto& u : directions)
  {
    majorX = majorX || vtkObscuranceLineGeometry::MajorAxis(u / s) == 0;
  }
  if (majorX)
  {
    Transpose(layoutX, layoutY);
    FindRowRanges(layoutY);
  }
  FindRowRanges(layoutX);
  const Layout* layouts[3] = { &layoutX, &layoutY, nullptr };

  std::vector<View> views(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i)
  {
    SetUpView(directions[i], extent, spacing, layouts, views[i]);
  }
  std::map<int, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < views.size(); ++i)
  {
    groups[views[i].Group].push_back(i);
  }
  std::vector<std::vector<std::size_t>> batches;
  for (const auto& group : groups)
  {
    for (std::size_t begin = 0; begin < group.second.size(); begin += ViewsPerBatch)
    {
      const std::size_t end = std::min(group.second.size(), begin + ViewsPerBatch);
      batches.emplace_back(group.second.begin() + begin, group.second.begin() + end);
    }
  }
  this->UpdateProgress(0.1);

  std::vector<double> viewSaliency(views.size(), 0.0);
  std::vector<double> viewArea(views.size(), 0.0);
  std::atomic<int> done(0);
  std::atomic<bool> abort(false);
  const std::thread::id mainThread = std::this_thread::get_id();
  const double threshold = this->AreaOpacityThreshold;
  vtkSMPTools::For(
    0, static_cast<vtkIdType>(batches.size()), 1, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType b = begin; b < end && !abort; ++b)
      {
        std::vector<View*> batch;
        for (std::size_t i : batches[b])
        {
          batch.push_back(&views[i]);
        }
        SweepBatch(batch, threshold, viewSaliency, viewArea, batches[b], abort);
        done += static_cast<int>(batch.size());
        if (std::this_thread::get_id() == mainThread)
        {
          this->UpdateProgress(0.1 + 0.9 * done / static_cast<double>(views.size()));
          if (this->GetAbortExecute())
          {
            abort = true;
          }
        }
      }
    });
  if (abort || this->GetAbortExecute())
  {
    output->Initialize();
    return 1; // aborted: no result, no error
  }

  vtkNew<vtkDoubleArray> directionColumn;
  directionColumn->SetName("ViewpointDirection");
  directionColumn->SetNumberOfComponents(3);
  directionColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> saliencyColumn;
  saliencyColumn->SetName("Saliency");
  saliencyColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> voxelColumn;
  voxelColumn->SetName("VoxelSaliency");
  voxelColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> areaColumn;
  areaColumn->SetName("ProjectedArea");
  areaColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> densityColumn;
  densityColumn->SetName("SaliencyPerUnitArea");
  densityColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  double best = -1.0, worst = 0.0, bestDensity = -1.0;
  for (std::size_t i = 0; i < views.size(); ++i)
  {
    const auto id = static_cast<vtkIdType>(i);
    const double image = viewSaliency[i] * views[i].PixelArea;
    const double density = viewArea[i] > 0.0 ? image / viewArea[i] : 0.0;
    directionColumn->SetTuple(id, views[i].U);
    saliencyColumn->SetValue(id, image);
    voxelColumn->SetValue(id, viewSaliency[i]);
    areaColumn->SetValue(id, viewArea[i]);
    densityColumn->SetValue(id, density);
    for (int j = 0; j < 3; ++j)
    {
      this->Directions.push_back(views[i].U[j]);
    }
    if (image > best)
    {
      best = image;
      this->MostSalientView = static_cast<int>(i);
    }
    if (i == 0 || image < worst)
    {
      worst = image;
      this->LeastSalientView = static_cast<int>(i);
    }
    if (density > bestDensity)
    {
      bestDensity = density;
      this->MostSalientPerUnitAreaView = static_cast<int>(i);
    }
  }
  output->AddColumn(directionColumn);
  output->AddColumn(saliencyColumn);
  output->AddColumn(voxelColumn);
  output->AddColumn(areaColumn);
  output->AddColumn(densityColumn);

  // Camera placement: the centre and bounding radius in world space.
  const double centreIndex[3] = { 0.5 * (extent[0] + extent[1]), 0.5 * (extent[2] + extent[3]),
    0.5 * (extent[4] + extent[5]) };
  volume->TransformContinuousIndexToPhysicalPoint(centreIndex, this->Center);
  double diagonal = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    const double length = (extent[2 * j + 1] - extent[2 * j]) * spacing[j];
    diagonal += length * length;
  }
  this->Radius =
    std::max(0.5 * std::sqrt(diagonal), 0.5 * std::min({ spacing[0], spacing[1], spacing[2] }));
  std::copy(volume->GetDirectionMatrix()->GetData(), volume->GetDirectionMatrix()->GetData() + 9,
    this->DirectionMatrix);
  this->AddCameraColumns(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkViewpointSaliency::AddCameraColumns(vtkTable* output) const
{
  // PlaceCamera's result for each view, so that a client that holds only the table (a
  // ParaView client, a script reading a file) can put its camera on any view.
  const vtkIdType views = this->GetNumberOfViews();
  vtkNew<vtkDoubleArray> position, focalPoint, viewUp, parallelScale;
  position->SetName("CameraPosition");
  focalPoint->SetName("CameraFocalPoint");
  viewUp->SetName("CameraViewUp");
  parallelScale->SetName("CameraParallelScale");
  for (vtkDoubleArray* column : { position.Get(), focalPoint.Get(), viewUp.Get() })
  {
    column->SetNumberOfComponents(3);
    column->SetNumberOfTuples(views);
  }
  parallelScale->SetNumberOfTuples(views);
  vtkNew<vtkCamera> camera;
  for (vtkIdType v = 0; v < views; ++v)
  {
    this->PlaceCamera(camera, static_cast<int>(v));
    position->SetTuple(v, camera->GetPosition());
    focalPoint->SetTuple(v, camera->GetFocalPoint());
    viewUp->SetTuple(v, camera->GetViewUp());
    parallelScale->SetValue(v, camera->GetParallelScale());
  }
  for (vtkDoubleArray* column :
    { position.Get(), focalPoint.Get(), viewUp.Get(), parallelScale.Get() })
  {
    output->AddColumn(column);
  }
  // The best views' rows, as field data of the table.
  for (const auto& named : { std::make_pair("MostSalientView", this->MostSalientView),
         std::make_pair("LeastSalientView", this->LeastSalientView),
         std::make_pair("MostSalientPerUnitAreaView", this->MostSalientPerUnitAreaView) })
  {
    vtkNew<vtkIntArray> index;
    index->SetName(named.first);
    index->InsertNextValue(named.second);
    output->GetFieldData()->AddArray(index);
  }
}

//------------------------------------------------------------------------------
bool vtkViewpointSaliency::GetViewpointDirection(int view, double direction[3]) const
{
  if (view < 0 || view >= this->GetNumberOfViews())
  {
    return false;
  }
  std::copy(
    this->Directions.begin() + 3 * view, this->Directions.begin() + 3 * view + 3, direction);
  return true;
}

//------------------------------------------------------------------------------
bool vtkViewpointSaliency::PlaceCamera(vtkCamera* camera, int view) const
{
  double u[3];
  if (!camera || !this->GetViewpointDirection(view, u))
  {
    return false;
  }
  double w[3];
  const double* d = this->DirectionMatrix;
  for (int i = 0; i < 3; ++i)
  {
    w[i] = d[3 * i] * u[0] + d[3 * i + 1] * u[1] + d[3 * i + 2] * u[2];
  }
  const double norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  for (double& c : w)
  {
    c /= norm;
  }
  // View up: the world axis least aligned with the view direction, made orthogonal to it.
  int axis = 0;
  for (int j = 1; j < 3; ++j)
  {
    if (std::abs(w[j]) < std::abs(w[axis]))
    {
      axis = j;
    }
  }
  double up[3] = { 0, 0, 0 };
  up[axis] = 1.0;
  const double along = up[axis] * w[axis];
  double upNorm = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    up[j] -= along * w[j];
    upNorm += up[j] * up[j];
  }
  upNorm = std::sqrt(upNorm);
  const double distance = 3.0 * this->Radius;
  camera->SetFocalPoint(this->Center);
  camera->SetPosition(this->Center[0] + distance * w[0], this->Center[1] + distance * w[1],
    this->Center[2] + distance * w[2]);
  camera->SetViewUp(up[0] / upNorm, up[1] / upNorm, up[2] / upNorm);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(this->Radius);
  camera->SetClippingRange(distance - 1.01 * this->Radius, distance + 1.01 * this->Radius);
  return true;
}

//------------------------------------------------------------------------------
void vtkViewpointSaliency::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfViewpoints: " << this->NumberOfViewpoints << "\n";
  os << indent << "OpacityTransferFunction: " << this->OpacityTransferFunction << "\n";
  os << indent << "InputComponent: " << this->InputComponent << "\n";
  os << indent << "AreaOpacityThreshold: " << this->AreaOpacityThreshold << "\n";
  os << indent << "MostSalientView: " << this->MostSalientView << "\n";
  os << indent << "LeastSalientView: " << this->LeastSalientView << "\n";
  os << indent << "MostSalientPerUnitAreaView: " << this->MostSalientPerUnitAreaView << "\n";
  os << indent << "NumberOfViews: " << this->GetNumberOfViews() << "\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << ")\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "DirectionMatrix: (" << this->DirectionMatrix[0];
  for (int i = 1; i < 9; ++i)
  {
    os << ", " << this->DirectionMatrix[i];
  }
  os << ")\n";
}
