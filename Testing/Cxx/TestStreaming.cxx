// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Streaming: the saliency's fixed [0, 1] scale (ScaleMaximum), obscurance and saliency chained
// under vtkImageDataStreamer, and the input extent each piece asks of the source (what bounds
// the memory of a piece).
#include "ObscuranceTestSkip.h"
#include "ObscuranceTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageDataStreamer.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTrivialProducer.h"
#include "vtkXMLImageDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using ObscuranceTest::MakeImage;

namespace
{
/// An image with a point array "Obscurance": a smooth field plus hash noise in [0, 1].
vtkSmartPointer<vtkImageData> NoisyObscurance(const int extent[6], const double spacing[3])
{
  auto image = MakeImage(
    extent, VTK_FLOAT,
    [](int x, int y, int z, int)
    {
      const double noise =
        std::fmod(std::abs(std::sin(1.9898 * x + 7.233 * y + 3.719 * z)) * 437.5453, 1.0);
      return 0.5 + 0.3 * std::sin(0.3 * x + 0.2 * y) * std::cos(0.25 * z) + 0.2 * (noise - 0.5);
    },
    1, spacing);
  image->GetPointData()->GetScalars()->SetName("Obscurance");
  return image;
}

/// The largest |a - b| over the point array `name` of two images of the same extent (the
/// active scalars of `a` when it has no such array: vtkImageDataStreamer's output).
double MaxDifference(vtkImageData* a, vtkImageData* b, const char* name)
{
  REQUIRE(std::equal(a->GetExtent(), a->GetExtent() + 6, b->GetExtent()));
  vtkDataArray* x = a->GetPointData()->GetArray(name) ? a->GetPointData()->GetArray(name)
                                                      : a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetArray(name);
  REQUIRE(x);
  REQUIRE(y);
  REQUIRE(x->GetNumberOfTuples() == y->GetNumberOfTuples());
  double worst = 0.0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    const double d = std::abs(x->GetTuple1(i) - y->GetTuple1(i));
    worst = std::max(worst, std::isfinite(d) ? d : 1e300);
  }
  return worst;
}

/// `extent` grown by `halo` voxels per axis, clamped to `whole`.
void Grow(const int extent[6], const int halo[3], const int whole[6], int grown[6])
{
  for (int j = 0; j < 3; ++j)
  {
    grown[2 * j] = std::max(whole[2 * j], extent[2 * j] - halo[j]);
    grown[2 * j + 1] = std::min(whole[2 * j + 1], extent[2 * j + 1] + halo[j]);
  }
}

vtkSmartPointer<vtkImageSaliency> Saliency(vtkAlgorithmOutput* input, double scaleMaximum)
{
  auto saliency = vtkSmartPointer<vtkImageSaliency>::New();
  saliency->SetInputConnection(input);
  saliency->SetScaleMaximum(scaleMaximum);
  return saliency;
}
}

TEST_CASE("saliency with a fixed ScaleMaximum streams and equals the whole volume")
{
  const int extent[6] = { 0, 22, 0, 17, 0, 19 };
  const double spacing[3] = { 1.0, 1.3, 0.8 };
  auto image = NoisyObscurance(extent, spacing);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(image);

  // The whole volume's unscaled maximum, as a first pass would find it.
  vtkNew<vtkImageSaliency> unscaled;
  unscaled->SetInputConnection(producer->GetOutputPort());
  unscaled->ScaleToUnitRangeOff();
  unscaled->Update();
  const double maximum = unscaled->GetSaliencyMaximum();
  REQUIRE(maximum > 0.0);

  vtkNew<vtkImageSaliency> defaultScale;
  defaultScale->SetInputConnection(producer->GetOutputPort());
  defaultScale->Update();
  REQUIRE(defaultScale->GetSaliencyMaximum() == maximum);

  SECTION("ScaleMaximum = the whole maximum gives the default [0, 1] scale, streamed")
  {
    auto whole = Saliency(producer->GetOutputPort(), maximum);
    whole->Update();
    CHECK(MaxDifference(whole->GetOutput(), defaultScale->GetOutput(), "Saliency") <= 1e-6);
    vtkDataArray* factor = whole->GetOutput()->GetFieldData()->GetArray("SaliencyMaximum");
    REQUIRE(factor);
    CHECK(factor->GetTuple1(0) == maximum);

    for (int pieces : { 1, 5, 16 })
    {
      INFO(pieces << " pieces");
      auto piecewise = Saliency(producer->GetOutputPort(), maximum);
      vtkNew<vtkImageDataStreamer> streamer;
      streamer->SetInputConnection(piecewise->GetOutputPort());
      streamer->SetNumberOfStreamDivisions(pieces);
      streamer->Update();
      CHECK(MaxDifference(streamer->GetOutput(), whole->GetOutput(), "Saliency") <= 1e-6);
      CHECK(MaxDifference(streamer->GetOutput(), defaultScale->GetOutput(), "Saliency") <= 1e-6);
    }
  }

  SECTION("each piece asks for its extent and a halo of R, nothing more")
  {
    for (int radius : { 1, 2 })
    {
      INFO("radius " << radius);
      auto piecewise = Saliency(producer->GetOutputPort(), maximum);
      piecewise->SetNeighborhoodRadius(radius);
      auto reference = Saliency(producer->GetOutputPort(), maximum);
      reference->SetNeighborhoodRadius(radius);
      reference->Update();
      const int halo[3] = { radius, radius, radius };
      for (int z0 = 0; z0 <= 19; z0 += 7)
      {
        const int piece[6] = { 3, 15, 0, 17, z0, std::min(19, z0 + 6) };
        piecewise->UpdateExtent(piece);
        int requested[6], expected[6];
        piecewise->GetInputInformation()->Get(
          vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
        Grow(piece, halo, extent, expected);
        CHECK(std::equal(expected, expected + 6, requested));
        vtkImageData* out = piecewise->GetOutput();
        REQUIRE(std::equal(piece, piece + 6, out->GetExtent()));
        vtkDataArray* a = out->GetPointData()->GetArray("Saliency");
        vtkDataArray* b = reference->GetOutput()->GetPointData()->GetArray("Saliency");
        double worst = 0.0;
        for (int z = piece[4]; z <= piece[5]; ++z)
          for (int y = piece[2]; y <= piece[3]; ++y)
            for (int x = piece[0]; x <= piece[1]; ++x)
            {
              int ijk[3] = { x, y, z };
              worst = std::max(worst,
                std::abs(a->GetTuple1(out->ComputePointId(ijk)) -
                  b->GetTuple1(reference->GetOutput()->ComputePointId(ijk))));
            }
        CHECK(worst <= 1e-6);
      }
    }
  }

  SECTION("a ScaleMaximum below the maximum clamps to 1; above it leaves values below 1")
  {
    for (double factor : { 0.5, 2.0, 1e-30, 1e30 })
    {
      INFO("ScaleMaximum = " << factor << " x maximum");
      auto scaled = Saliency(producer->GetOutputPort(), factor * maximum);
      scaled->Update();
      vtkDataArray* s = scaled->GetOutput()->GetPointData()->GetArray("Saliency");
      vtkDataArray* u = unscaled->GetOutput()->GetPointData()->GetArray("Saliency");
      const float m = static_cast<float>(factor * maximum);
      double worst = 0.0;
      for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
      {
        const double value = s->GetTuple1(i);
        REQUIRE(value >= 0.0);
        REQUIRE(value <= 1.0);
        const float expected = std::min(1.0f, static_cast<float>(u->GetTuple1(i)) / m);
        worst = std::max(worst, std::abs(value - expected));
      }
      CHECK(worst <= 1e-6);
    }
  }

  SECTION("ScaleMaximum is ignored without ScaleToUnitRange; negative values clamp to 0")
  {
    auto off = Saliency(producer->GetOutputPort(), 0.25 * maximum);
    off->ScaleToUnitRangeOff();
    off->Update();
    CHECK(MaxDifference(off->GetOutput(), unscaled->GetOutput(), "Saliency") == 0.0);

    vtkNew<vtkImageSaliency> negative;
    negative->SetScaleMaximum(-3.0);
    CHECK(negative->GetScaleMaximum() == 0.0);
  }
}

TEST_CASE("obscurance and saliency chained under vtkImageDataStreamer equal the whole")
{
  // A dense, noisy vessel phantom: the source produces only the extent asked of it.
  vtkNew<vtkImageVesselTreeSource> source;
  source->SetSize(40);
  source->SetBackgroundNoise(20);
  source->SetSeed(3);

  const auto chain = [&](double scaleMaximum)
  {
    auto obscurance = vtkSmartPointer<vtkImageObscurance>::New();
    obscurance->SetInputConnection(source->GetOutputPort());
    obscurance->SetNumberOfDirections(12);
    obscurance->SetMaxDistance(5.0);
    auto saliency = Saliency(obscurance->GetOutputPort(), scaleMaximum);
    saliency->OutputGradientOn();
    return std::make_pair(obscurance, saliency);
  };

  // Pass 1 (whole volume, unscaled) gives the maximum that pass 2 streams with.
  auto whole = chain(0.0);
  whole.second->ScaleToUnitRangeOff();
  whole.second->Update();
  const double maximum = whole.second->GetSaliencyMaximum();
  REQUIRE(maximum > 0.0);
  vtkNew<vtkImageData> wholeUnscaled;
  wholeUnscaled->DeepCopy(whole.second->GetOutput());
  whole.second->ScaleToUnitRangeOn();
  whole.second->Update();
  vtkImageData* reference = whole.second->GetOutput();

  SECTION("the streamed chain equals the whole chain")
  {
    for (int pieces : { 3, 8 })
    {
      INFO(pieces << " pieces");
      for (double scaleMaximum : { 0.0, maximum })
      {
        INFO("ScaleMaximum " << scaleMaximum);
        auto piecewise = chain(scaleMaximum);
        vtkNew<vtkImageDataStreamer> streamer;
        streamer->SetInputConnection(piecewise.second->GetOutputPort());
        streamer->SetNumberOfStreamDivisions(pieces);
        streamer->Update();
        // vtkImageDataStreamer carries the active scalars only: the gradient is checked
        // piece by piece below.
        CHECK(MaxDifference(streamer->GetOutput(), reference, "Saliency") <= 1e-6);
      }
    }
  }

  SECTION("unscaled pieces: their maximum over pieces is the whole maximum")
  {
    auto piecewise = chain(0.0);
    piecewise.second->ScaleToUnitRangeOff();
    double largest = 0.0;
    for (int z0 = 0; z0 < 40; z0 += 10)
    {
      const int piece[6] = { 0, 39, 0, 39, z0, z0 + 9 };
      piecewise.second->UpdateExtent(piece);
      largest = std::max(largest, piecewise.second->GetSaliencyMaximum());
      vtkImageData* out = piecewise.second->GetOutput();
      for (const char* name : { "Saliency", "ObscuranceGradient" })
      {
        INFO(name);
        vtkDataArray* a = out->GetPointData()->GetArray(name);
        vtkDataArray* b = wholeUnscaled->GetPointData()->GetArray(name);
        REQUIRE(a);
        REQUIRE(b);
        double worst = 0.0;
        for (int z = piece[4]; z <= piece[5]; ++z)
          for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x)
            {
              int ijk[3] = { x, y, z };
              const vtkIdType i = out->ComputePointId(ijk);
              const vtkIdType j = wholeUnscaled->ComputePointId(ijk);
              for (int c = 0; c < a->GetNumberOfComponents(); ++c)
                worst = std::max(worst, std::abs(a->GetComponent(i, c) - b->GetComponent(j, c)));
            }
        CHECK(worst <= 1e-6);
      }
    }
    CHECK(largest == maximum);
  }

  SECTION("each piece's source extent is its extent plus the saliency and obscurance halos")
  {
    // A source of its own: the shared one holds the whole volume from the runs above, and
    // the executive does not re-execute a source whose data already covers the request.
    vtkNew<vtkImageVesselTreeSource> pieceSource;
    pieceSource->SetSize(40);
    pieceSource->SetBackgroundNoise(20);
    pieceSource->SetSeed(3);
    auto piecewise = chain(maximum);
    piecewise.first->SetInputConnection(pieceSource->GetOutputPort());
    const int whole[6] = { 0, 39, 0, 39, 0, 39 };
    const int saliencyHalo[3] = { 2, 2, 2 };
    const int obscuranceHalo[3] = { 5, 5, 5 }; // ceil(MaxDistance / spacing)
    for (int z0 = 0; z0 < 40; z0 += 8)
    {
      const int piece[6] = { 4, 30, 0, 39, z0, z0 + 7 };
      piecewise.second->UpdateExtent(piece);
      int grown[6], expected[6], requested[6];
      Grow(piece, saliencyHalo, whole, grown);
      Grow(grown, obscuranceHalo, whole, expected);
      piecewise.first->GetInputInformation()->Get(
        vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
      CHECK(std::equal(expected, expected + 6, requested));
      // What the source holds, and so what the piece costs, is that extent only.
      const int* produced = pieceSource->GetOutput()->GetExtent();
      INFO("expected " << expected[0] << " " << expected[1] << " " << expected[2] << " "
                       << expected[3] << " " << expected[4] << " " << expected[5] << ", produced "
                       << produced[0] << " " << produced[1] << " " << produced[2] << " "
                       << produced[3] << " " << produced[4] << " " << produced[5]);
      CHECK(std::equal(expected, expected + 6, produced));
      const int* obscured = piecewise.first->GetOutput()->GetExtent();
      CHECK(std::equal(grown, grown + 6, obscured));
    }
  }
}

TEST_CASE("streamed obscurance and saliency of a real CT equal the whole volume")
{
  const std::string path = ObscuranceTest::DataFile("headsq_quarter_ct.vti");
  if (!vtksys::SystemTools::FileExists(path))
  {
    OBSCURANCE_SKIP(path << " not found (the real volumes are optional; set OBSCURANCE_DATA_DIR)");
  }
  // int16, 64 x 64 x 93, anisotropic spacing 3.2 x 3.2 x 1.5: halos differ per axis.
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  const auto chain = [&](double scaleMaximum)
  {
    auto obscurance = vtkSmartPointer<vtkImageObscurance>::New();
    obscurance->SetInputConnection(reader->GetOutputPort());
    obscurance->SetNumberOfDirections(12);
    obscurance->SetMaxDistance(12.0);
    auto saliency = Saliency(obscurance->GetOutputPort(), scaleMaximum);
    return std::make_pair(obscurance, saliency);
  };
  auto whole = chain(0.0);
  whole.second->Update();
  const double maximum = whole.second->GetSaliencyMaximum();
  REQUIRE(maximum > 0.0);

  auto piecewise = chain(maximum);
  vtkNew<vtkImageDataStreamer> streamer;
  streamer->SetInputConnection(piecewise.second->GetOutputPort());
  streamer->SetNumberOfStreamDivisions(6);
  streamer->Update();
  CHECK(MaxDifference(streamer->GetOutput(), whole.second->GetOutput(), "Saliency") <= 1e-6);
}

TEST_CASE("piece requests by number (the distributed pipeline's) give the executive's blocks")
{
  // The source produces only what is asked of it, so its extent shows what a rank reads.
  vtkNew<vtkImageVesselTreeSource> source;
  source->SetSize(30);
  source->SetBackgroundNoise(20);
  source->SetSeed(5);
  vtkNew<vtkImageObscurance> wholeObscurance;
  wholeObscurance->SetInputConnection(source->GetOutputPort());
  wholeObscurance->SetNumberOfDirections(12);
  wholeObscurance->SetMaxDistance(4.0);
  vtkNew<vtkImageSaliency> wholeSaliency;
  wholeSaliency->SetInputConnection(wholeObscurance->GetOutputPort());
  wholeSaliency->ScaleToUnitRangeOff();
  wholeSaliency->Update();
  vtkNew<vtkImageData> reference;
  reference->DeepCopy(wholeSaliency->GetOutput());
  const int whole[6] = { 0, 29, 0, 29, 0, 29 };

  for (int pieces : { 2, 3, 5 })
    for (int ghosts : { 0, 1 })
    {
      INFO(pieces << " pieces, " << ghosts << " ghost levels");
      vtkNew<vtkImageVesselTreeSource> pieceSource;
      pieceSource->SetSize(30);
      pieceSource->SetBackgroundNoise(20);
      pieceSource->SetSeed(5);
      vtkNew<vtkImageObscurance> obscurance;
      obscurance->SetInputConnection(pieceSource->GetOutputPort());
      obscurance->SetNumberOfDirections(12);
      obscurance->SetMaxDistance(4.0);
      vtkNew<vtkImageSaliency> saliency;
      saliency->SetInputConnection(obscurance->GetOutputPort());
      saliency->ScaleToUnitRangeOff();
      std::vector<unsigned char> covered(27000, 0);
      for (int piece = 0; piece < pieces; ++piece)
      {
        REQUIRE(saliency->UpdatePiece(piece, pieces, ghosts) == 1);
        int block[6];
        vtkNew<vtkExtentTranslator> translator;
        int wholeCopy[6] = { 0, 29, 0, 29, 0, 29 };
        translator->PieceToExtentThreadSafe(
          piece, pieces, ghosts, wholeCopy, block, vtkExtentTranslator::BLOCK_MODE, 0);
        vtkImageData* out = saliency->GetOutput();
        CHECK(std::equal(block, block + 6, out->GetExtent()));
        // Upstream: the block grown by the saliency's R = 2, then by ceil(dmax) = 4.
        const int saliencyHalo[3] = { 2, 2, 2 }, obscuranceHalo[3] = { 4, 4, 4 };
        int grown[6], read[6];
        Grow(block, saliencyHalo, whole, grown);
        Grow(grown, obscuranceHalo, whole, read);
        CHECK(std::equal(grown, grown + 6, obscurance->GetOutput()->GetExtent()));
        CHECK(std::equal(read, read + 6, pieceSource->GetOutput()->GetExtent()));
        vtkDataArray* a = out->GetPointData()->GetArray("Saliency");
        vtkDataArray* b = reference->GetPointData()->GetArray("Saliency");
        REQUIRE(a);
        double worst = 0.0;
        const int* e = out->GetExtent();
        for (int z = e[4]; z <= e[5]; ++z)
          for (int y = e[2]; y <= e[3]; ++y)
            for (int x = e[0]; x <= e[1]; ++x)
            {
              int ijk[3] = { x, y, z };
              const vtkIdType j = reference->ComputePointId(ijk);
              covered[j] = 1;
              worst =
                std::max(worst, std::abs(a->GetTuple1(out->ComputePointId(ijk)) - b->GetTuple1(j)));
            }
        CHECK(worst <= 1e-6);
      }
      CHECK(std::all_of(covered.begin(), covered.end(), [](unsigned char c) { return c; }));
    }

  SECTION("the default [0, 1] scale asks for the whole input, by extent, whatever the piece")
  {
    vtkNew<vtkImageSaliency> scaled;
    scaled->SetInputConnection(wholeObscurance->GetOutputPort());
    REQUIRE(scaled->UpdatePiece(1, 4, 0) == 1);
    int requested[6];
    scaled->GetInputInformation()->Get(
      vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
    CHECK(std::equal(whole, whole + 6, requested));
    CHECK(scaled->GetInputInformation()->Get(
            vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) == 1);
  }
}
