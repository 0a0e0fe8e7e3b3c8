// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkObscuranceTransferFunctionReader
 * @brief   Reads a transfer-function file (opacity, colour, gradient-opacity points).
 *
 * The format (docs/transfer-function-format.md) is plain text, one statement per line:
 * @code
 * obscurance-transfer-function 1   # first statement: the format and its version
 * opacity 0    0.0                 # opacity X A
 * opacity 255  0.9
 * color   255  1.0 0.9 0.8         # color X R G B
 * @endcode
 *
 * Read() reads FileName, or InputString when ReadFromInputString is on (with `units
 * relative`, positions are fractions of ScalarRange); GetScalarOpacity(), GetColor() and
 * GetGradientOpacity() give the functions.  Anything that breaks the format's rules is an
 * error that names the line and the column, reported by Read() with vtkErrorMacro as
 * "<file>:<line>:<column>: <message>".  Parse() works on a buffer and never throws.
 *
 * Details (every statement and rule): docs/transfer-function-format.md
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
