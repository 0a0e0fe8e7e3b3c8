// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The `obscurance` option parser: defaults, every option's effect, the error for each kind
// of bad input (named flag, value, range, combination), and random argument lists (never a
// crash; every error names something).
#define CATCH_CONFIG_MAIN
#include "ObscuranceArgumentParser.h"
#include "ObscuranceCommandLineOptions.h"

#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

namespace
{
ParseOutcome Parse(
  const std::vector<std::string>& arguments, ObscuranceCommandLineOptions& o, std::string& error)
{
  return ParseObscuranceCommandLine(arguments, o, error);
}

/// Parses and expects an error that contains `fragment`.
void ExpectError(const std::vector<std::string>& arguments, const std::string& fragment)
{
  ObscuranceCommandLineOptions o;
  std::string error;
  std::string joined;
  for (const auto& a : arguments)
  {
    joined += a + " ";
  }
  INFO("arguments: " << joined);
  CHECK(Parse(arguments, o, error) == ParseOutcome::Error);
  INFO("error: " << error);
  CHECK(error.find(fragment) != std::string::npos);
}
} // namespace

TEST_CASE("Options: defaults", "[cli]")
{
  ObscuranceCommandLineOptions o;
  std::string error;
  REQUIRE(Parse({ "head.vti", "--png", "out.png" }, o, error) == ParseOutcome::Run);
  CHECK(error.empty());
  CHECK(o.Input == "head.vti");
  CHECK(o.Png == "out.png");
  REQUIRE(o.Modes.size() == 1);
  CHECK(o.Modes[0] == RenderMode::Obscurance);
  CHECK(o.Directions == 42);
  CHECK(o.MaxDistance == 0.0);
  CHECK(o.DistanceFunction == 3);
  CHECK(o.DensityMode == 0);
  CHECK_FALSE(o.SpectralObscurance);
  CHECK(o.Width == 512);
  CHECK(o.Height == 512);
  CHECK(o.View == ViewChoice::Angles);
  CHECK(o.Viewpoints == 162);
  CHECK_FALSE(o.Raw);
  CHECK(o.Progress == -1);
  CHECK(Parse({ "--help" }, o, error) == ParseOutcome::Help);
  CHECK(Parse({ "x.vti", "--bogus", "-h" }, o, error) == ParseOutcome::Error); // in order
  CHECK(Parse({ "--version" }, o, error) == ParseOutcome::Version);
  CHECK(ObscuranceCommandLineHelp("obscurance").find("--best-view") != std::string::npos);
}

TEST_CASE("Options: every option reaches the struct", "[cli]")
{
  ObscuranceCommandLineOptions o;
  std::string error;
  const std::vector<std::string> arguments = { "--input", "ct.raw", "--raw-dims", "4,5,6",
    "--raw-type", "int16", "--raw-spacing", "0.5,1,2.5", "--raw-origin", "-1,0,1e2", "--raw-endian",
    "big", "--raw-header-bytes", "128", "--array", "density", "--component", "0", "--preset",
    "ct-soft-tissue", "--tf-units", "relative", "--directions", "162", "--dmax", "12.5", "--rho",
    "exponential", "--density", "opacity", "--spectral", "--ambient", "1,0.5,0", "--saliency",
    "--saliency-radius", "1", "--saliency-weight", "uniform", "--viewpoints", "42", "--output",
    "out.VTI", "--png", "img.png", "--mode", "plain,spectral", "--mode", "saliency-map", "--size",
    "320x200", "--azimuth", "-45", "--elevation", "89.5", "--roll", "180", "--zoom", "1.5",
    "--background", "0,0,0", "--low", "0.25", "--high=0.75", "--ambient-only", "--saliency-opacity",
    "multiply", "--saliency-threshold", "0.3", "--saliency-gain", "2", "--sample-distance", "0.25",
    "--report-json", "r.json", "--quiet", "--no-progress" };
  REQUIRE(Parse(arguments, o, error) == ParseOutcome::Run);
  CHECK(o.Input == "ct.raw");
  CHECK(o.Raw);
  CHECK(o.RawDimensions[0] == 4);
  CHECK(o.RawDimensions[2] == 6);
  CHECK(o.RawType == "int16");
  CHECK(o.RawSpacing[2] == 2.5);
  CHECK(o.RawOrigin[0] == -1.0);
  CHECK(o.RawOrigin[2] == 100.0);
  CHECK(o.RawBigEndian);
  CHECK(o.RawHeaderBytes == 128);
  CHECK(o.ArrayName == "density");
  CHECK(o.Preset == "ct-soft-tissue");
  CHECK(o.TransferFunctionUnits == "relative");
  CHECK(o.Directions == 162);
  CHECK(o.MaxDistance == 12.5);
  CHECK(o.DistanceFunction == 2);
  CHECK(o.DensityMode == 1);
  CHECK(o.SpectralObscurance);
  CHECK(o.AmbientColor[1] == 0.5);
  CHECK(o.ComputeSaliency);
  CHECK(o.SaliencyRadius == 1);
  CHECK(o.SaliencyWeight == 2);
  CHECK(o.Viewpoints == 42);
  CHECK(o.Output == "out.VTI");
  REQUIRE(o.Modes.size() == 3);
  CHECK(o.Modes[0] == RenderMode::Plain);
  CHECK(o.Modes[1] == RenderMode::Spectral);
  CHECK(o.Modes[2] == RenderMode::SaliencyMap);
  CHECK(o.Width == 320);
  CHECK(o.Height == 200);
  CHECK(o.Azimuth == -45.0);
  CHECK(o.Elevation == 89.5);
  CHECK(o.Roll == 180.0);
  CHECK(o.Zoom == 1.5);
  CHECK(o.Background[0] == 0.0);
  CHECK(o.Low == 0.25);
  CHECK(o.High == 0.75);
  CHECK(o.LowHighGiven);
  CHECK(o.AmbientOnly);
  CHECK(o.SaliencyOpacityMode == 1);
  CHECK(o.SaliencyThreshold == 0.3);
  CHECK(o.SaliencyGain == 2.0);
  CHECK(o.SampleDistance == 0.25);
  CHECK(o.ReportJson == "r.json");
  CHECK(o.Quiet);
  CHECK(o.Progress == 0);

  REQUIRE(Parse({ "--phantom", "cube", "--phantom-size", "32", "--output", "c.vti", "--best-view" },
            o, error) == ParseOutcome::Run);
  CHECK(o.Phantom == "cube");
  CHECK(o.PhantomSize == 32);
  CHECK(o.View == ViewChoice::Best);
  CHECK(o.Modes.empty()); // no --png: no rendering
  REQUIRE(Parse({ "in.vti", "--png=a.png", "--size", "64", "--worst-view", "--progress" }, o,
            error) == ParseOutcome::Run);
  CHECK(o.View == ViewChoice::Worst);
  CHECK(o.Width == 64);
  CHECK(o.Height == 64);
  CHECK(o.Progress == 1);
  // Each mode name round-trips.
  for (const char* name : { "plain", "obscurance", "obscurance-only", "low-high", "spectral",
         "saliency", "saliency-map" })
  {
    REQUIRE(Parse({ "in.vti", "--png", "a.png", "--mode", name }, o, error) == ParseOutcome::Run);
    CHECK(std::string(RenderModeName(o.Modes[0])) == name);
  }
}

TEST_CASE("Options: bad flags and values name what is wrong", "[cli]")
{
  const std::vector<std::string> base = { "in.vti", "--png", "a.png" };
  auto with = [&](std::vector<std::string> extra)
  {
    std::vector<std::string> all = base;
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };
  ExpectError(with({ "--frobnicate" }), "unknown option '--frobnicate'");
  ExpectError(with({ "-x" }), "unknown option '-x'");
  ExpectError(with({ "--directions" }), "--directions: missing value");
  ExpectError(with({ "--directions", "40" }), "--directions: expected 12, 42, 162");
  ExpectError(with({ "--directions", "42.0" }), "--directions");
  ExpectError(with({ "--directions", "99999999999999999999999" }), "--directions");
  ExpectError(with({ "--dmax", "nan" }), "--dmax: expected a finite number");
  ExpectError(with({ "--dmax", "inf" }), "--dmax");
  ExpectError(with({ "--dmax", "0" }), "--dmax");
  ExpectError(with({ "--dmax", "-3" }), "--dmax");
  ExpectError(with({ "--dmax", "1e400" }), "--dmax");
  ExpectError(with({ "--dmax", "" }), "--dmax");
  ExpectError(with({ "--rho", "cubic" }), "--rho: unknown value 'cubic'");
  ExpectError(with({ "--density", "mass" }), "--density");
  ExpectError(with({ "--ambient", "1,1" }), "--ambient: expected three");
  ExpectError(with({ "--ambient", "1,1,2" }), "--ambient");
  ExpectError(with({ "--ambient", "1,,1" }), "--ambient");
  ExpectError(with({ "--size", "8" }), "--size");
  ExpectError(with({ "--size", "100x" }), "--size");
  ExpectError(with({ "--size", "100x100x3" }), "--size");
  ExpectError(with({ "--size", "-100" }), "--size");
  ExpectError(with({ "--azimuth", "400" }), "--azimuth");
  ExpectError(with({ "--elevation", "NaN" }), "--elevation");
  ExpectError(with({ "--zoom", "0" }), "--zoom");
  ExpectError(with({ "--roll", "-inf" }), "--roll");
  ExpectError(with({ "--low", "0.8", "--high", "0.2" }), "--low 0.8 is above --high 0.2");
  ExpectError(with({ "--low", "1.5" }), "--low");
  ExpectError(with({ "--mode", "xray" }), "--mode: unknown mode 'xray'");
  ExpectError(with({ "--mode", "plain,plain" }), "given twice");
  ExpectError(with({ "--mode", "" }), "--mode");
  ExpectError(with({ "--viewpoints", "100" }), "--viewpoints");
  ExpectError(with({ "--saliency-radius", "3" }), "--saliency-radius");
  ExpectError(with({ "--saliency-gain", "1001" }), "--saliency-gain");
  ExpectError(with({ "--preset", "bone" }), "--preset: unknown value 'bone'");
  ExpectError(with({ "--preset", "mri", "--tf", "a.tf" }), "give one transfer function");
  ExpectError(with({ "--best-view", "--worst-view" }), "give one");
  ExpectError(with({ "--best-view", "--azimuth", "10" }), "leave out --azimuth");
  ExpectError(with({ "--quiet=1" }), "--quiet: takes no value");
  ExpectError(with({ "--zoom", "2", "--zoom", "3" }), "--zoom: given twice");
  ExpectError(with({ "other.vti" }), "only one input");
  ExpectError(with({ "--raw-type", "uint16" }), "need --raw-dims");
  ExpectError(with({ "--raw-dims", "4,4" }), "--raw-dims: expected X,Y,Z");
  ExpectError(with({ "--raw-dims", "4,0,4" }), "--raw-dims");
  ExpectError(with({ "--raw-dims", "4,4,4", "--raw-type", "complex" }), "--raw-type");
  ExpectError(with({ "--raw-dims", "4,4,4", "--raw-spacing", "1,0,1" }), "--raw-spacing");
  ExpectError(with({ "--raw-dims", "4,4,4", "--raw-endian", "middle" }), "--raw-endian");
  ExpectError(with({ "--raw-dims", "4,4,4", "--raw-header-bytes", "-1" }), "--raw-header-bytes");
  ExpectError(with({ "--phantom", "cube" }), "either an input file or --phantom");
  ExpectError({ "--phantom", "torus", "--png", "a.png" }, "--phantom: unknown value 'torus'");
  ExpectError({ "--png", "a.png" }, "no input");
  ExpectError({}, "no input");
  ExpectError({ "in.vti" }, "nothing to do");
  ExpectError({ "in.vti", "--mode", "plain" }, "--mode: needs --png");
  ExpectError({ "in.vti", "--png", "a.jpg" }, "--png: the image file must end in .png");
  ExpectError({ "in.vti", "--output", "a.vtk" }, "--output: the output must end in .vti or .vdb");
  ExpectError({ "--phantom", "cube", "--use-input-obscurance", "--png", "a.png" },
    "--use-input-obscurance: needs an input file");
  ExpectError({ "--phantom", "cube", "--raw-dims", "2,2,2", "--png", "a.png" },
    "--raw-dims: needs an input file");
  ExpectError(with({ "--view-up", "0,0,0" }), "--view-up: the up vector must not be zero");
  ExpectError(with({ "--view-up", "0,1" }), "--view-up: expected three comma-separated numbers");
  ExpectError(with({ "--view-up", "0,nan,1" }), "--view-up: expected a finite number");
  ExpectError(with({ "--dicom-series", "" }), "--dicom-series: empty series");
  ExpectError({ "--phantom", "cube", "--dicom-series", "2", "--png", "a.png" },
    "--dicom-series: needs a DICOM folder");
  ExpectError(
    with({ "--raw-dims", "2,2,2", "--dicom-series", "2" }), "--dicom-series: needs a DICOM folder");
}

TEST_CASE("Options: the view-up vector and the DICOM series", "[cli]")
{
  ObscuranceCommandLineOptions o;
  std::string error;
  REQUIRE(Parse({ "ct", "--png", "a.png" }, o, error) == ParseOutcome::Run);
  CHECK_FALSE(o.ViewUpGiven);
  CHECK(o.ViewUp[2] == 1.0);
  CHECK(o.DICOMSeries.empty());
  REQUIRE(Parse({ "ct", "--png", "a.png", "--view-up=0,-2,0.5", "--dicom-series", "1.2.3" }, o,
            error) == ParseOutcome::Run);
  CHECK(o.ViewUpGiven);
  CHECK(o.ViewUp[0] == 0.0);
  CHECK(o.ViewUp[1] == -2.0);
  CHECK(o.ViewUp[2] == 0.5);
  CHECK(o.DICOMSeries == "1.2.3");
}

TEST_CASE("Options: extreme but valid values", "[cli]")
{
  ObscuranceCommandLineOptions o;
  std::string error;
  REQUIRE(Parse({ "in.vti", "--png", "a.png", "--directions", "2562", "--dmax", "1e-300", "--size",
                  "16x8192", "--azimuth", "-360", "--elevation", "-90", "--zoom", "100", "--low",
                  "0.5", "--high", "0.5", "--saliency-gain", "0" },
            o, error) == ParseOutcome::Run);
  CHECK(o.MaxDistance == 1e-300);
  CHECK(o.Height == 8192);
  CHECK(o.Low == o.High);
}

TEST_CASE("Options: random argument lists never crash and errors name something", "[cli]")
{
  const std::vector<std::string> words = { "--png", "a.png", "--output", "o.vti", "in.vti",
    "--phantom", "cube", "--mode", "plain,obscurance", "--directions", "42", "12", "--dmax", "nan",
    "-1", "1e9", "--size", "64x64", "--best-view", "--azimuth", "--raw-dims", "2,2,2", "--tf",
    "--preset", "mri", "", "=", "--", "-", "--low=0.2", "--high", "0.1", "--quiet", "--spectral",
    "\xff\xfe", "--ambient", "1,1,1", "--use-input-obscurance" };
  std::mt19937 engine(11);
  int runs = 0;
  for (int trial = 0; trial < 5000; ++trial)
  {
    std::vector<std::string> arguments;
    const int count = std::uniform_int_distribution<int>(0, 8)(engine);
    for (int i = 0; i < count; ++i)
    {
      arguments.push_back(
        words[std::uniform_int_distribution<std::size_t>(0, words.size() - 1)(engine)]);
    }
    ObscuranceCommandLineOptions o;
    std::string error;
    const ParseOutcome outcome = Parse(arguments, o, error);
    if (outcome == ParseOutcome::Error)
    {
      REQUIRE_FALSE(error.empty());
    }
    else if (outcome == ParseOutcome::Run)
    {
      ++runs;
      REQUIRE(o.Input.empty() != o.Phantom.empty());
      REQUIRE((!o.Png.empty() || !o.Output.empty()));
      REQUIRE(o.Low <= o.High);
    }
  }
  CHECK(runs > 0);
}

TEST_CASE("ObscuranceArgumentParser: the rules every program shares", "[cli]")
{
  // A small program's parser: one switch, one option, one repeatable option, no positional.
  int count = 0;
  std::vector<std::string> names;
  bool flag = false;
  ObscuranceArgumentParser p;
  p.AddSwitch("-f,--flag", [&] { flag = true; });
  p.AddOption("--count",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, -5, 5, count); });
  p.AddOption(
    "--name",
    [&](const std::string&, const std::string& v)
    {
      names.push_back(v);
      return true;
    },
    true);
  p.AddHelp();
  std::string error;
  using R = ObscuranceArgumentParser::Result;
  CHECK(p.Parse({ "--count", "-3", "--name=a", "--name", "b", "-f" }, error) == R::Run);
  CHECK(error.empty());
  CHECK(count == -3);
  CHECK(flag);
  CHECK(names == std::vector<std::string>{ "a", "b" });
  CHECK(p.Parse({ "--count=2", "--count", "1" }, error) == R::Error);
  CHECK(error == "--count: given twice");
  CHECK(p.Parse({ "--count", "9" }, error) == R::Error);
  CHECK(error == "--count: expected an integer in -5..5, got '9'");
  CHECK(p.Parse({ "--count" }, error) == R::Error);
  CHECK(error == "--count: missing value");
  CHECK(p.Parse({ "--flag=1" }, error) == R::Error);
  CHECK(error == "--flag: takes no value");
  CHECK(p.Parse({ "plain" }, error) == R::Error);
  CHECK(error == "unexpected argument 'plain' (see --help)");
  // In order: a problem before the help flag is reported, the help flag before a problem wins.
  CHECK(p.Parse({ "--bogus=1", "--help" }, error) == R::Error);
  CHECK(error == "unknown option '--bogus' (see --help)");
  CHECK(p.Parse({ "-h", "--bogus" }, error) == R::Help);
  CHECK(p.Parse({ "-fx" }, error) == R::Error); // no bundled short flags
  CHECK(error == "unknown option '-fx' (see --help)");
}
