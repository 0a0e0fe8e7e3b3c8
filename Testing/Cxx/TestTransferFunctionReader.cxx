// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkObscuranceTransferFunctionReader: what a valid file gives (against the points written
// in the test), each error with its line and column, relative units, files, and random and
// mutated buffers (never a crash; every failure has a position).
#include "ObscuranceTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObscuranceTransferFunctionReader.h"
#include "vtkPiecewiseFunction.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

using Reader = vtkObscuranceTransferFunctionReader;

namespace
{
Reader::ParseResult ParseText(const std::string& text, vtkPiecewiseFunction* opacity = nullptr,
  vtkColorTransferFunction* color = nullptr, vtkPiecewiseFunction* gradient = nullptr)
{
  return Reader::Parse(text.data(), text.size(), opacity, color, gradient);
}

const char* const ValidFile = "# a comment line\n"
                              "obscurance-transfer-function 1   # header\n"
                              "\n"
                              "opacity 0 0\n"
                              "opacity\t80\t0.25\r\n"
                              "opacity 255 1e0\n"
                              "color 80 0.6 0.1 0.1\n"
                              "colour 255 1 .9 0.8\n"
                              "gradient-opacity 0 0\n"
                              "gradient-opacity 20.5 1\n";
} // namespace

TEST_CASE("Transfer-function file: a valid file gives exactly its points", "[tf-file]")
{
  vtkNew<vtkPiecewiseFunction> opacity, gradient;
  vtkNew<vtkColorTransferFunction> color;
  const auto result = ParseText(ValidFile, opacity, color, gradient);
  REQUIRE(result.Success);
  CHECK(result.Message.empty());
  CHECK_FALSE(result.Relative);
  CHECK(result.HasGradientOpacity);
  REQUIRE(opacity->GetSize() == 3);
  const double opacities[3][2] = { { 0, 0 }, { 80, 0.25 }, { 255, 1 } };
  for (int i = 0; i < 3; ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    CHECK(node[0] == opacities[i][0]);
    CHECK(node[1] == opacities[i][1]);
  }
  REQUIRE(color->GetSize() == 2);
  double node[6];
  color->GetNodeValue(1, node);
  CHECK(node[0] == 255);
  CHECK(node[1] == 1);
  CHECK(node[2] == 0.9);
  CHECK(node[3] == 0.8);
  REQUIRE(gradient->GetSize() == 2);
  gradient->GetNodeValue(1, node);
  CHECK(node[0] == 20.5);
  CHECK(node[1] == 1);
  // Null functions are skipped.
  CHECK(ParseText(ValidFile).Success);
}

TEST_CASE("Transfer-function file: errors name the line and the column", "[tf-file]")
{
  const std::string header = "obscurance-transfer-function 1\n";
  const std::string points = "opacity 0 0\ncolor 0 1 1 1\n";
  struct Case
  {
    std::string Text;
    int Line, Column;
    const char* Message;
  };
  const Case cases[] = {
    { "", 1, 1, "empty file" },
    { "# only a comment\n\n", 3, 1, "empty file" },
    { "opacity 0 0\n", 1, 1, "not a transfer-function file" },
    { "obscurance-transfer-function 2\n", 1, 30, "unsupported format version" },
    { "obscurance-transfer-function\n", 1, 29, "missing field" },
    { header + "opacity 0 0\n", 3, 1, "no color point" },
    { header + "color 0 1 1 1\n", 3, 1, "no opacity point" },
    { header + points + "alpha 3 4\n", 4, 1, "unknown statement 'alpha'" },
    { header + "opacity 0\n" + points, 2, 10, "missing field" },
    { header + "opacity 0 0 0\n" + points, 2, 13, "too many fields" },
    { header + "  opacity nan 0\n" + points, 2, 11, "expected a number" },
    { header + "opacity inf 0\n" + points, 2, 9, "expected a number" },
    { header + "opacity 1e999 0\n" + points, 2, 9, "number out of range" },
    { header + "opacity 0x10 0\n" + points, 2, 9, "expected a number" },
    { header + "opacity 1.2.3 0\n" + points, 2, 9, "expected a number" },
    { header + "opacity 0 1.5\n" + points, 2, 11, "must lie in [0, 1]" },
    { header + "color 0 1 -0.1 1\n" + points, 2, 11, "must lie in [0, 1]" },
    { header + points + "opacity 0 1\n", 4, 9, "positions must increase" },
    { header + "opacity 5 0\nopacity 4 1\n" + points, 3, 9, "positions must increase" },
    { header + points + "units data\n", 4, 1, "'units' must come once" },
    { header + "units metres\n" + points, 2, 7, "units must be 'data' or 'relative'" },
    { header + "units relative\nopacity 1.5 0\n" + points, 3, 9, "with 'units relative'" },
    { header + "gradient-opacity -1 0\n" + points, 2, 18, "cannot be negative" },
    { header + "opacity 0\x01 0\n" + points, 2, 10, "control character" },
    { header + std::string("opacity 0 0\0\n", 13) + points, 2, 12, "control character" },
  };
  for (const Case& c : cases)
  {
    INFO("text: " << c.Text);
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkNew<vtkColorTransferFunction> color;
    opacity->AddPoint(1, 1);
    const auto result = ParseText(c.Text, opacity, color);
    CHECK_FALSE(result.Success);
    CHECK(result.Message.find(c.Message) != std::string::npos);
    CHECK(result.Line == c.Line);
    CHECK(result.Column == c.Column);
    CHECK(opacity->GetSize() == 0); // left empty on error
  }
}

TEST_CASE("Transfer-function file: relative units and Read()", "[tf-file]")
{
  const std::string text = "obscurance-transfer-function 1\nunits relative\n"
                           "opacity 0 0\nopacity 0.5 0.4\nopacity 1 1\ncolor 0.25 1 0 0\n";
  vtkNew<vtkPiecewiseFunction> opacity;
  const auto parsed = ParseText(text, opacity);
  REQUIRE(parsed.Success);
  CHECK(parsed.Relative);
  CHECK(opacity->GetValue(0.5) == Approx(0.4)); // Parse keeps the fractions

  vtkNew<Reader> reader;
  ObscuranceTest::EventCounter events(reader);
  reader->SetInputString(text.c_str());
  reader->ReadFromInputStringOn();
  CHECK_FALSE(reader->Read()); // no scalar range
  CHECK(events.Errors == 1);
  CHECK(std::string(reader->GetErrorMessage()).find("scalar range") != std::string::npos);
  reader->SetScalarRange(100, 300);
  REQUIRE(reader->Read());
  CHECK(std::string(reader->GetErrorMessage()).empty());
  CHECK(reader->GetScalarOpacity()->GetValue(200) == Approx(0.4));
  CHECK(reader->GetScalarOpacity()->GetValue(300) == Approx(1.0));
  double rgb[3];
  reader->GetColor()->GetColor(150, rgb);
  CHECK(rgb[0] == Approx(1.0));
  double range[2];
  reader->GetColor()->GetRange(range);
  CHECK(range[0] == Approx(150));
  CHECK(reader->GetGradientOpacity() == nullptr);

  // A bad string: the message carries the position.
  reader->SetInputString("obscurance-transfer-function 1\nopacity 0 zero\n");
  CHECK_FALSE(reader->Read());
  CHECK(reader->GetErrorLine() == 2);
  CHECK(reader->GetErrorColumn() == 11);
  CHECK(events.LastError.find("(input string):2:11: expected a number") != std::string::npos);
  CHECK(reader->GetScalarOpacity()->GetSize() == 0);
}

TEST_CASE("Transfer-function file: files", "[tf-file]")
{
  const std::string path = "TestTransferFunctionReader.tf";
  std::ofstream(path, std::ios::binary) << ValidFile;
  vtkNew<Reader> reader;
  ObscuranceTest::EventCounter events(reader);
  reader->SetFileName(path.c_str());
  REQUIRE(reader->Read());
  CHECK(reader->GetScalarOpacity()->GetSize() == 3);
  REQUIRE(reader->GetGradientOpacity() != nullptr);
  CHECK(reader->GetGradientOpacity()->GetSize() == 2);
  std::remove(path.c_str());
  CHECK_FALSE(reader->Read());
  CHECK(events.LastError.find("cannot open") != std::string::npos);
  CHECK(reader->GetGradientOpacity() == nullptr);
  reader->SetFileName("");
  CHECK_FALSE(reader->Read());
  CHECK(events.Errors == 2);
}

TEST_CASE("Transfer-function file: random and mutated buffers", "[tf-file]")
{
  std::mt19937 engine(7);
  const std::string valid = ValidFile;
  const std::string alphabet = "obscurance-transfer-function opacity color units relative "
                               "gradient 0123456789.+-eE#\n\t\r ";
  int successes = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    std::string text;
    if (trial % 2 == 0)
    {
      // Mutations of a valid file: replace, insert or delete a few bytes.
      text = valid;
      const int edits = 1 + trial % 4;
      for (int e = 0; e < edits; ++e)
      {
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size())(engine);
        const char c = trial % 8 == 0
          ? static_cast<char>(std::uniform_int_distribution<int>(0, 255)(engine))
          : alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(engine)];
        switch (e % 3)
        {
          case 0:
            text.insert(text.begin() + at, c);
            break;
          case 1:
            if (at < text.size())
              text[at] = c;
            break;
          default:
            if (at < text.size())
              text.erase(at, 1);
        }
      }
    }
    else
    {
      const std::size_t length = std::uniform_int_distribution<std::size_t>(0, 200)(engine);
      for (std::size_t i = 0; i < length; ++i)
      {
        text +=
          alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(engine)];
      }
      text = "obscurance-transfer-function 1\n" + text;
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkNew<vtkColorTransferFunction> color;
    const auto result = ParseText(text, opacity, color);
    if (result.Success)
    {
      ++successes;
      REQUIRE(opacity->GetSize() >= 1);
      REQUIRE(color->GetSize() >= 1);
    }
    else
    {
      REQUIRE_FALSE(result.Message.empty());
      REQUIRE(result.Line >= 1);
      REQUIRE(result.Column >= 1);
      REQUIRE(opacity->GetSize() == 0);
    }
  }
  CHECK(successes > 0); // some mutations keep the file valid
  // A null buffer is an empty file.
  CHECK_FALSE(Reader::Parse(nullptr, 0, nullptr, nullptr, nullptr).Success);
}
