// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkObscuranceTransferFunctionReader
 * @brief   Reads a transfer-function file (opacity, colour, gradient-opacity points).
 *
 * The format (docs/transfer-function-format.md) is plain text, one statement per line,
 * fields separated by spaces or tabs, `#` starts a comment:
 *
 * @code
 * obscurance-transfer-function 1   # first statement: the format and its version
 * units data                       # optional: data (default) or relative
 * opacity 0    0.0                 # opacity X A
 * opacity 80   0.0
 * opacity 255  0.9
 * color   80   0.6 0.1 0.1         # color X R G B ("colour" too)
 * color   255  1.0 0.9 0.8
 * gradient-opacity 0  0.0          # optional: gradient-opacity G A
 * gradient-opacity 20 1.0
 * @endcode
 *
 * Rules: at least one opacity and one color point; positions (X, G) strictly increase
 * within each kind; A, R, G, B lie in [0, 1]; every number is a finite decimal; with
 * `units relative` the positions X lie in [0, 1] and stand for fractions of ScalarRange
 * (gradient positions stay in data units per world unit).  Anything else is an error that
 * names the line and the column (both from 1) of the offending field.
 *
 * Parse() works on a buffer (not necessarily null-terminated) and never throws; Read()
 * reads FileName, or InputString when ReadFromInputString is on, and reports a failure with
 * vtkErrorMacro as "<file>:<line>:<column>: <message>".
 *
 * @sa vtkObscuranceTransferFunctionPresets vtkPiecewiseFunction vtkColorTransferFunction
 */

#ifndef vtkObscuranceTransferFunctionReader_h
#define vtkObscuranceTransferFunctionReader_h

#include "vtkObject.h"
#include "vtkObscuranceRenderingModule.h" // for export macro

#include <cstddef> // for size_t
#include <string>  // for std::string members

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

class VTKOBSCURANCERENDERING_EXPORT vtkObscuranceTransferFunctionReader : public vtkObject
{
public:
  static vtkObscuranceTransferFunctionReader* New();
  vtkTypeMacro(vtkObscuranceTransferFunctionReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.  Default none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Text to parse instead of the file when ReadFromInputString is on.  Default empty.
  vtkSetStdStringFromCharMacro(InputString);
  vtkGetCharFromStdStringMacro(InputString);
  vtkSetMacro(ReadFromInputString, bool);
  vtkGetMacro(ReadFromInputString, bool);
  vtkBooleanMacro(ReadFromInputString, bool);
  ///@}

  ///@{
  /**
   * The volume's scalar range, for files with `units relative` (Read fails for such a file
   * without a finite range of positive width).  Default (0, 0): unset.
   */
  vtkSetVector2Macro(ScalarRange, double);
  vtkGetVector2Macro(ScalarRange, double);
  ///@}

  /// Reads the file (or the string); false, with an error message, on failure.
  bool Read();

  ///@{
  /// The functions read by the last successful Read(); the gradient opacity is null when
  /// the file had no gradient-opacity point.
  vtkPiecewiseFunction* GetScalarOpacity() { return this->ScalarOpacity; }
  vtkColorTransferFunction* GetColor() { return this->Color; }
  vtkPiecewiseFunction* GetGradientOpacity();
  ///@}

  ///@{
  /// The last failure: message, line and column (0 when none).
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }
  int GetErrorLine() const { return this->ErrorLine; }
  int GetErrorColumn() const { return this->ErrorColumn; }
  ///@}

#ifndef __VTK_WRAP__ // C++ only: Python uses Read() with ReadFromInputString
  /// What Parse() found, besides the functions it fills.
  struct ParseResult
  {
    bool Success = false;
    bool Relative = false; ///< the file said `units relative`
    bool HasGradientOpacity = false;
    std::string Message; ///< the error, empty on success
    int Line = 0;        ///< 1-based line of the error, 0 on success
    int Column = 0;      ///< 1-based column of the error, 0 on success
  };

  /**
   * Parses `length` bytes at `buffer` into the functions (each cleared first; null ones are
   * skipped).  Positions are returned as written: with `units relative` they are fractions
   * in [0, 1] (Read() maps them onto ScalarRange).  The functions are left empty on error.
   */
  static ParseResult Parse(const char* buffer, std::size_t length, vtkPiecewiseFunction* opacity,
    vtkColorTransferFunction* color, vtkPiecewiseFunction* gradientOpacity);
#endif

protected:
  vtkObscuranceTransferFunctionReader();
  ~vtkObscuranceTransferFunctionReader() override;

  std::string FileName;
  std::string InputString;
  bool ReadFromInputString = false;
  double ScalarRange[2] = { 0.0, 0.0 };

  vtkPiecewiseFunction* ScalarOpacity;
  vtkColorTransferFunction* Color;
  vtkPiecewiseFunction* GradientOpacity;
  bool HasGradientOpacity = false;

  std::string ErrorMessage;
  int ErrorLine = 0;
  int ErrorColumn = 0;

private:
  vtkObscuranceTransferFunctionReader(const vtkObscuranceTransferFunctionReader&) = delete;
  void operator=(const vtkObscuranceTransferFunctionReader&) = delete;
};

#endif
