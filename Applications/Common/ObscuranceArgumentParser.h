// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The project's one argument parser, for the `obscurance` program and the example and
// benchmark programs: CLI11 (Debian libcli11-dev) underneath, with the project's rules and
// messages on top.  Parse(), like ParseObscuranceCommandLine(), never exits, prints or
// throws; ParseProgramArguments() is what a program's main() does with its result.
//
// Rules: arguments are read in order and the first problem is the one reported; "--flag
// value" and "--flag=value"; a value may start with '-' when it is a number ("--azimuth
// -45"); an option given twice is an error unless it is repeatable; plain arguments go to
// the positional handler, in order.  Messages: "unknown option '--x' (see --help)",
// "--flag: missing value", "--flag: given twice", "--switch: takes no value", and whatever
// a handler reports.
#ifndef ObscuranceArgumentParser_h
#define ObscuranceArgumentParser_h

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

class ObscuranceArgumentParser
{
public:
  enum class Result
  {
    Run,     ///< every argument read
    Help,    ///< a help flag came before any problem
    Version, ///< a version flag came before any problem
    Error    ///< the first problem, in the error text
  };

  /// A switch's action (a flag without a value).
  using Switch = std::function<void()>;
  /// An option's handler: false after Fail() (or after setting the message itself).
  using Handler = std::function<bool(const std::string& flag, const std::string& value)>;

  ObscuranceArgumentParser();
  ~ObscuranceArgumentParser();

  /// Names: "--name" or "-n,--name".
  void AddSwitch(const std::string& names, Switch action);
  void AddOption(const std::string& names, Handler handler, bool repeatable = false);
  /// An option whose value is stored as given (a file name, a mode); `target` must outlive
  /// Parse().
  void AddText(const std::string& names, std::string& target);
  /// Plain arguments; `name` is the flag name the handler gets ("input").  Without one,
  /// a plain argument is an error ("unexpected argument 'x'").
  void SetPositional(const std::string& name, Handler handler);
  void AddHelp(const std::string& names = "-h,--help");
  void AddVersion(const std::string& names = "--version");

  /// For handlers: records the message and returns false.
  bool Fail(const std::string& message);

  /// Parses the arguments (without the program name).
  Result Parse(const std::vector<std::string>& arguments, std::string& error);

  /// Writes a program's usage text.
  using Usage = std::function<void(std::ostream&)>;

  /**
   * What every program of the project does with its arguments, so that they all behave
   * alike: parses argv; a help flag writes `usage` to stdout and ends the program with
   * status 0; a problem is reported as by UsageError() and ends it with status 1.  With
   * `report` false nothing is written (the MPI ranks other than 0), the statuses are the
   * same.  Returns true when the program should go on; otherwise `status` is what main()
   * returns.  (`obscurance`, the one program with --version, reads Parse() itself.)
   */
  bool ParseProgramArguments(
    int argc, char* argv[], const Usage& usage, int& status, bool report = true);

  /// Writes "PROGRAM: error: MESSAGE" and "Run 'PROGRAM --help' for the options." to stderr,
  /// as the `obscurance` program does, and returns 1, its status for a bad option.  For the
  /// checks a program makes after parsing (an option that depends on another).
  static int UsageError(const char* argv0, const std::string& message);

  ///@{
  /// Strict values for handlers (Fail() with "FLAG: expected ..., got 'TEXT'" otherwise).
  bool Integer(const std::string& flag, const std::string& text, long long low, long long high,
    long long& value);
  bool Int(const std::string& flag, const std::string& text, int low, int high, int& value);
  bool Number(const std::string& flag, const std::string& text, double low, double high,
    double& value, bool openLow = false);
  bool Triple(const std::string& flag, const std::string& text, double low, double high,
    double value[3], bool openLow = false);
  bool Choice(const std::string& flag, const std::string& text,
    const std::vector<std::string>& names, int& index);
  ///@}

  /// The pieces of a separated list ("a,b,c").
  static std::vector<std::string> Split(const std::string& text, char separator);
  /// A strict integer: optional sign and digits only, within [low, high]; no message (the
  /// caller's says what was expected).
  static bool ParseInteger(
    const std::string& text, long long low, long long high, long long& value);

private:
  struct Internals;
  std::unique_ptr<Internals> In;
};

#endif
