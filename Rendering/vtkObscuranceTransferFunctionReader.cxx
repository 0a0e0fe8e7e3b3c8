// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceTransferFunctionReader.h"

#include "vtkColorTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkObscuranceTransferFunctionReader);

namespace
{
const char* const Magic = "obscurance-transfer-function";
// Far more points than any real transfer function, small enough to bound the work.
const int MaximumPoints = 100000;

struct Token
{
  std::string Text;
  int Column; // 1-based
};

/// A parse failure at a line and column.
struct Failure
{
  std::string Message;
  int Line;
  int Column;
};

/// Splits a line at spaces and tabs, stopping at '#'.  Other control characters are errors.
bool Tokenize(
  const char* begin, const char* end, int line, std::vector<Token>& tokens, Failure& failure)
{
  tokens.clear();
  for (const char* p = begin; p < end;)
  {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '#')
    {
      break;
    }
    if (c == ' ' || c == '\t' || c == '\r')
    {
      ++p;
      continue;
    }
    if (c < 32 || c == 127)
    {
      failure = { "unexpected control character (code " + std::to_string(c) + ")", line,
        static_cast<int>(p - begin) + 1 };
      return false;
    }
    const char* start = p;
    while (p < end && *p != ' ' && *p != '\t' && *p != '\r' && *p != '#' &&
      static_cast<unsigned char>(*p) >= 32 && *p != 127)
    {
      ++p;
    }
    tokens.push_back({ std::string(start, p), static_cast<int>(start - begin) + 1 });
  }
  return true;
}

/// A finite decimal number: digits, sign, point and exponent only (no nan, inf, hex).
bool ParseNumber(const Token& token, int line, double& value, Failure& failure)
{
  const std::string& text = token.Text;
  bool digits = false;
  for (char c : text)
  {
    if (c >= '0' && c <= '9')
    {
      digits = true;
    }
    else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E')
    {
      digits = false;
      break;
    }
  }
  char* end = nullptr;
  value = digits ? std::strtod(text.c_str(), &end) : 0.0;
  if (!digits || end != text.c_str() + text.size())
  {
    failure = { "expected a number, found '" + text + "'", line, token.Column };
    return false;
  }
  if (!std::isfinite(value))
  {
    failure = { "number out of range: '" + text + "'", line, token.Column };
    return false;
  }
  return true;
}

bool ParseUnit(const Token& token, int line, double& value, const char* what, Failure& failure)
{
  if (!ParseNumber(token, line, value, failure))
  {
    return false;
  }
  if (value < 0.0 || value > 1.0)
  {
    failure = { std::string(what) + " must lie in [0, 1], found " + token.Text, line,
      token.Column };
    return false;
  }
  return true;
}

struct Points
{
  std::vector<double> Values; // stride 2 (opacity, gradient) or 4 (colour)
  double Last = 0.0;
  bool Any = false;
};

/// Checks that the position increases; records it.
bool Advance(Points& points, const Token& token, int line, double x, Failure& failure)
{
  if (points.Any && !(x > points.Last))
  {
    std::ostringstream message;
    message << "positions must increase: " << token.Text << " follows " << points.Last;
    failure = { message.str(), line, token.Column };
    return false;
  }
  points.Any = true;
  points.Last = x;
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkObscuranceTransferFunctionReader::vtkObscuranceTransferFunctionReader()
  : ScalarOpacity(vtkPiecewiseFunction::New())
  , Color(vtkColorTransferFunction::New())
  , GradientOpacity(vtkPiecewiseFunction::New())
{
}

//------------------------------------------------------------------------------
vtkObscuranceTransferFunctionReader::~vtkObscuranceTransferFunctionReader()
{
  this->ScalarOpacity->Delete();
  this->Color->Delete();
  this->GradientOpacity->Delete();
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* vtkObscuranceTransferFunctionReader::GetGradientOpacity()
{
  return this->HasGradientOpacity ? this->GradientOpacity : nullptr;
}

//------------------------------------------------------------------------------
vtkObscuranceTransferFunctionReader::ParseResult vtkObscuranceTransferFunctionReader::Parse(
  const char* buffer, std::size_t length, vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* gradientOpacity)
{
  ParseResult result;
  Points opacityPoints, colorPoints, gradientPoints;
  bool header = false, unitsSeen = false;
  int line = 0, total = 0;
  Failure failure{ "", 0, 0 };
  std::vector<Token> tokens;

  auto parseLine = [&](const char* begin, const char* end) -> bool
  {
    if (!Tokenize(begin, end, line, tokens, failure))
    {
      return false;
    }
    if (tokens.empty())
    {
      return true;
    }
    const Token& keyword = tokens[0];
    auto arity = [&](std::size_t fields, const char* form)
    {
      if (tokens.size() == fields)
      {
        return true;
      }
      const int column =
        tokens.size() > fields ? tokens[fields].Column : static_cast<int>(end - begin) + 1;
      failure = { std::string(tokens.size() > fields ? "too many fields" : "missing field") +
          ": expected '" + form + "'",
        line, column };
      return false;
    };
    if (!header)
    {
      if (keyword.Text != Magic)
      {
        failure = { std::string("not a transfer-function file: the first statement must be '") +
            Magic + " 1', found '" + keyword.Text + "'",
          line, keyword.Column };
        return false;
      }
      if (!arity(2, "obscurance-transfer-function 1"))
      {
        return false;
      }
      if (tokens[1].Text != "1")
      {
        failure = { "unsupported format version '" + tokens[1].Text + "' (this reader reads 1)",
          line, tokens[1].Column };
        return false;
      }
      header = true;
      return true;
    }
    if (keyword.Text == "units")
    {
      if (!arity(2, "units data|relative"))
      {
        return false;
      }
      if (unitsSeen || opacityPoints.Any || colorPoints.Any || gradientPoints.Any)
      {
        failure = { "'units' must come once, before the first point", line, keyword.Column };
        return false;
      }
      if (tokens[1].Text != "data" && tokens[1].Text != "relative")
      {
        failure = { "units must be 'data' or 'relative', found '" + tokens[1].Text + "'", line,
          tokens[1].Column };
        return false;
      }
      unitsSeen = true;
      result.Relative = tokens[1].Text == "relative";
      return true;
    }
    const bool isOpacity = keyword.Text == "opacity";
    const bool isGradient = keyword.Text == "gradient-opacity";
    const bool isColor = keyword.Text == "color" || keyword.Text == "colour";
    if (!isOpacity && !isGradient && !isColor)
    {
      failure = { "unknown statement '" + keyword.Text +
          "' (expected opacity, color, gradient-opacity or units)",
        line, keyword.Column };
      return false;
    }
    if (++total > MaximumPoints)
    {
      failure = { "more than " + std::to_string(MaximumPoints) + " points", line, keyword.Column };
      return false;
    }
    if (!arity(isColor ? 5 : 3,
          isColor       ? "color X R G B"
            : isOpacity ? "opacity X A"
                        : "gradient-opacity G A"))
    {
      return false;
    }
    double x = 0.0;
    if (!ParseNumber(tokens[1], line, x, failure))
    {
      return false;
    }
    if (result.Relative && !isGradient && (x < 0.0 || x > 1.0))
    {
      failure = { "with 'units relative' positions must lie in [0, 1], found " + tokens[1].Text,
        line, tokens[1].Column };
      return false;
    }
    if (isGradient && x < 0.0)
    {
      failure = { "gradient magnitudes cannot be negative, found " + tokens[1].Text, line,
        tokens[1].Column };
      return false;
    }
    Points& points = isColor ? colorPoints : isOpacity ? opacityPoints : gradientPoints;
    if (!Advance(points, tokens[1], line, x, failure))
    {
      return false;
    }
    points.Values.push_back(x);
    for (std::size_t i = 2; i < tokens.size(); ++i)
    {
      double value = 0.0;
      if (!ParseUnit(tokens[i], line, value, isColor ? "colour components" : "opacities", failure))
      {
        return false;
      }
      points.Values.push_back(value);
    }
    return true;
  };

  const char* end = buffer ? buffer + length : buffer;
  const char* p = buffer;
  bool ok = true;
  while (ok && p < end)
  {
    ++line;
    const char* eol = p;
    while (eol < end && *eol != '\n')
    {
      ++eol;
    }
    ok = parseLine(p, eol);
    p = eol < end ? eol + 1 : eol;
  }
  if (ok)
  {
    // A missing part is reported after the last line.
    const int after = line + 1;
    if (!header)
    {
      failure = { std::string("empty file: expected '") + Magic + " 1'", after, 1 };
      ok = false;
    }
    else if (!opacityPoints.Any)
    {
      failure = { "no opacity point ('opacity X A')", after, 1 };
      ok = false;
    }
    else if (!colorPoints.Any)
    {
      failure = { "no color point ('color X R G B')", after, 1 };
      ok = false;
    }
  }

  if (opacity)
  {
    opacity->RemoveAllPoints();
  }
  if (color)
  {
    color->RemoveAllPoints();
  }
  if (gradientOpacity)
  {
    gradientOpacity->RemoveAllPoints();
  }
  if (!ok)
  {
    result.Message = failure.Message;
    result.Line = failure.Line;
    result.Column = failure.Column;
    result.Relative = false;
    return result;
  }
  for (std::size_t i = 0; opacity && i < opacityPoints.Values.size(); i += 2)
  {
    opacity->AddPoint(opacityPoints.Values[i], opacityPoints.Values[i + 1]);
  }
  for (std::size_t i = 0; color && i < colorPoints.Values.size(); i += 4)
  {
    const double* v = &colorPoints.Values[i];
    color->AddRGBPoint(v[0], v[1], v[2], v[3]);
  }
  for (std::size_t i = 0; gradientOpacity && i < gradientPoints.Values.size(); i += 2)
  {
    gradientOpacity->AddPoint(gradientPoints.Values[i], gradientPoints.Values[i + 1]);
  }
  result.HasGradientOpacity = gradientPoints.Any;
  result.Success = true;
  return result;
}

//------------------------------------------------------------------------------
bool vtkObscuranceTransferFunctionReader::Read()
{
  this->HasGradientOpacity = false;
  this->ErrorMessage.clear();
  this->ErrorLine = this->ErrorColumn = 0;
  const std::string source = this->ReadFromInputString ? "(input string)" : this->FileName;
  auto fail = [&](const std::string& message, int line, int column)
  {
    this->ErrorMessage = message;
    this->ErrorLine = line;
    this->ErrorColumn = column;
    this->ScalarOpacity->RemoveAllPoints();
    this->Color->RemoveAllPoints();
    this->GradientOpacity->RemoveAllPoints();
    if (line > 0)
    {
      vtkErrorMacro(<< source << ":" << line << ":" << column << ": " << message);
    }
    else
    {
      vtkErrorMacro(<< source << ": " << message);
    }
    return false;
  };

  std::string text;
  if (this->ReadFromInputString)
  {
    text = this->InputString;
  }
  else
  {
    if (this->FileName.empty())
    {
      return fail("no FileName", 0, 0);
    }
    std::ifstream file(this->FileName, std::ios::binary);
    if (!file)
    {
      return fail("cannot open the file", 0, 0);
    }
    std::ostringstream contents;
    contents << file.rdbuf();
    if (file.bad())
    {
      return fail("cannot read the file", 0, 0);
    }
    text = contents.str();
  }

  const ParseResult result =
    Parse(text.data(), text.size(), this->ScalarOpacity, this->Color, this->GradientOpacity);
  if (!result.Success)
  {
    return fail(result.Message, result.Line, result.Column);
  }
  if (result.Relative)
  {
    const double lo = this->ScalarRange[0], hi = this->ScalarRange[1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    {
      return fail("'units relative' needs the volume's scalar range (SetScalarRange)", 0, 0);
    }
    // Rebuild with the positions mapped from [0, 1] onto the range.
    std::vector<double> values;
    const int nOpacity = this->ScalarOpacity->GetSize();
    for (int i = 0; i < nOpacity; ++i)
    {
      double node[4];
      this->ScalarOpacity->GetNodeValue(i, node);
      values.insert(values.end(), { lo + node[0] * (hi - lo), node[1] });
    }
    this->ScalarOpacity->RemoveAllPoints();
    for (std::size_t i = 0; i < values.size(); i += 2)
    {
      this->ScalarOpacity->AddPoint(values[i], values[i + 1]);
    }
    values.clear();
    const int nColor = this->Color->GetSize();
    for (int i = 0; i < nColor; ++i)
    {
      double node[6];
      this->Color->GetNodeValue(i, node);
      values.insert(values.end(), { lo + node[0] * (hi - lo), node[1], node[2], node[3] });
    }
    this->Color->RemoveAllPoints();
    for (std::size_t i = 0; i < values.size(); i += 4)
    {
      this->Color->AddRGBPoint(values[i], values[i + 1], values[i + 2], values[i + 3]);
    }
  }
  this->HasGradientOpacity = result.HasGradientOpacity;
  return true;
}

//------------------------------------------------------------------------------
void vtkObscuranceTransferFunctionReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "InputString: " << this->InputString.size() << " characters\n";
  os << indent << "ReadFromInputString: " << (this->ReadFromInputString ? "On" : "Off") << "\n";
  os << indent << "ScalarRange: " << this->ScalarRange[0] << ", " << this->ScalarRange[1] << "\n";
  os << indent << "ScalarOpacity points: " << this->ScalarOpacity->GetSize() << "\n";
  os << indent << "Color points: " << this->Color->GetSize() << "\n";
  os << indent << "GradientOpacity: "
     << (this->HasGradientOpacity ? std::to_string(this->GradientOpacity->GetSize()) + " points"
                                  : std::string("(none)"))
     << "\n";
  os << indent << "ErrorMessage: " << (this->ErrorMessage.empty() ? "(none)" : this->ErrorMessage)
     << "\n";
  os << indent << "ErrorLine: " << this->ErrorLine << ", ErrorColumn: " << this->ErrorColumn
     << "\n";
}
