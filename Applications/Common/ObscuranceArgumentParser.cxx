// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceArgumentParser.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>

namespace
{
/// Thrown by the callbacks to end the parse at the first problem (or at a help flag): CLI11
/// lets exceptions of other types than its own through.
struct Stop
{
};

/// A strict finite decimal number (no nan, inf or hex).
bool ToNumber(const std::string& text, double& value)
{
  if (text.empty() || text.size() > 64 ||
    text.find_first_not_of("+-0123456789.eE") != std::string::npos ||
    text.find_first_of("0123456789") == std::string::npos)
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

/// What CLI11 leaves over that is meant as an option: "-x", "--x", "--x=1" (not "-").
bool LooksLikeOption(const std::string& text)
{
  return text.size() >= 2 && text[0] == '-';
}

// Arguments that CLI11 reads differently from the project's rules are marked before it sees
// them: "-qh" (CLI11: -q and -h; here an unknown option) and "--switch=..." (CLI11 accepts
// "--switch="; here it takes no value).  A marked argument is a plain one to CLI11: taken as
// an option's value it is unmarked again, left over it gives the project's message.
const char UnknownMark = '\x01';
const char SwitchValueMark = '\x02';

std::string Unmark(const std::string& text)
{
  return !text.empty() && (text[0] == UnknownMark || text[0] == SwitchValueMark) ? text.substr(1)
                                                                                 : text;
}

/// "--bogus=3" is reported as '--bogus'.
std::string OptionName(const std::string& text)
{
  const auto equals = text.find('=');
  return text.compare(0, 2, "--") == 0 && equals != std::string::npos ? text.substr(0, equals)
                                                                      : text;
}

/// The arguments last to first, as CLI11 reads them, with the marks (above) on a single-dash
/// word and on "--switch=...".
template <typename Entries>
std::vector<std::string> MarkReversed(
  const std::vector<std::string>& arguments, const Entries& switches)
{
  std::vector<std::string> reversed;
  for (auto it = arguments.rbegin(); it != arguments.rend(); ++it)
  {
    const std::string& a = *it;
    const bool singleDashWord = a.size() > 2 && a[0] == '-' && a[1] != '-' &&
      a.find_first_not_of("+-0123456789.eE,") != std::string::npos;
    bool switchValue = false;
    const auto equals = a.find('=');
    if (a.compare(0, 2, "--") == 0 && equals != std::string::npos)
    {
      const std::string name = a.substr(0, equals);
      for (const auto& entry : switches)
      {
        for (const auto& n : ObscuranceArgumentParser::Split(entry.Names, ','))
        {
          switchValue |= n == name;
        }
      }
    }
    reversed.push_back(singleDashWord ? UnknownMark + a : switchValue ? SwitchValueMark + a : a);
  }
  return reversed;
}

/// The project's message for CLI11's ArgumentMismatch `text`: a switch given a value, an
/// option without its value (or given twice, `seen`), else CLI11's own text.
std::string MismatchMessage(const std::string& text, const std::vector<std::string>& switchNames,
  const std::set<std::string>& seen)
{
  const auto colon = text.find(':');
  const auto over = text.find(" was given a disallowed flag override");
  if (over != std::string::npos)
  {
    // "quiet was given ...": the switch's long name.
    std::string name = text.substr(0, over);
    for (const auto& names : switchNames)
    {
      if (names.find("--" + name) != std::string::npos)
      {
        name = "--" + name;
      }
    }
    return name + ": takes no value";
  }
  if (colon != std::string::npos && text.find("required", colon) != std::string::npos)
  {
    // A second one without its value is given twice before it misses its value.
    const std::string flag = text.substr(0, colon);
    const bool twice = seen.count(flag) != 0;
    return flag + (twice ? ": given twice" : ": missing value");
  }
  return text;
}
} // namespace

struct ObscuranceArgumentParser::Internals
{
  struct Entry
  {
    std::string Names;
    Switch Action;
    Handler Handle;
    bool Repeatable = false;
  };
  std::vector<Entry> Switches, Options;
  std::string HelpNames, VersionNames, PositionalName;
  Handler Positional;
  std::string Error;
};

ObscuranceArgumentParser::ObscuranceArgumentParser()
  : In(new Internals)
{
}

ObscuranceArgumentParser::~ObscuranceArgumentParser() = default;

void ObscuranceArgumentParser::AddSwitch(const std::string& names, Switch action)
{
  this->In->Switches.push_back({ names, std::move(action), nullptr, true });
}

void ObscuranceArgumentParser::AddOption(const std::string& names, Handler handler, bool repeatable)
{
  this->In->Options.push_back({ names, nullptr, std::move(handler), repeatable });
}

void ObscuranceArgumentParser::AddText(const std::string& names, std::string& target)
{
  this->AddOption(names,
    [&target](const std::string&, const std::string& value)
    {
      target = value;
      return true;
    });
}

void ObscuranceArgumentParser::SetPositional(const std::string& name, Handler handler)
{
  this->In->PositionalName = name;
  this->In->Positional = std::move(handler);
}

void ObscuranceArgumentParser::AddHelp(const std::string& names)
{
  this->In->HelpNames = names;
}

void ObscuranceArgumentParser::AddVersion(const std::string& names)
{
  this->In->VersionNames = names;
}

bool ObscuranceArgumentParser::Fail(const std::string& message)
{
  this->In->Error = message;
  return false;
}

//------------------------------------------------------------------------------
ObscuranceArgumentParser::Result ObscuranceArgumentParser::Parse(
  const std::vector<std::string>& arguments, std::string& error)
{
  Internals& in = *this->In;
  in.Error.clear();
  error.clear();
  Result result = Result::Run;

  CLI::App app;
  app.set_help_flag(); // ours, below: CLI11's own would print and be read out of order
  app.allow_extras();  // unknown options and plain arguments are left over, in order

  // CLI11 calls an option's callback when it reads the option, but leaves what it does not
  // know for the end: each callback first takes over what was left before it, so that the
  // first problem on the command line is the one reported.
  std::size_t drained = 0;
  auto drain = [&]()
  {
    const std::vector<std::string> left = app.remaining();
    for (; drained < left.size(); ++drained)
    {
      const std::string& argument = left[drained];
      if (!argument.empty() && argument[0] == SwitchValueMark)
      {
        in.Error = OptionName(argument.substr(1)) + ": takes no value";
        throw Stop{};
      }
      if (!argument.empty() && argument[0] == UnknownMark)
      {
        in.Error = "unknown option '" + OptionName(argument.substr(1)) + "' (see --help)";
        throw Stop{};
      }
      if (LooksLikeOption(argument))
      {
        in.Error = "unknown option '" + OptionName(argument) + "' (see --help)";
        throw Stop{};
      }
      if (!in.Positional)
      {
        in.Error = "unexpected argument '" + argument + "' (see --help)";
        throw Stop{};
      }
      if (!in.Positional(in.PositionalName, argument))
      {
        throw Stop{};
      }
    }
  };

  if (!in.HelpNames.empty())
  {
    app
      .add_flag_callback(in.HelpNames,
        [&]
        {
          drain();
          result = Result::Help;
          throw Stop{};
        })
      ->trigger_on_parse();
  }
  if (!in.VersionNames.empty())
  {
    app
      .add_flag_callback(in.VersionNames,
        [&]
        {
          drain();
          result = Result::Version;
          throw Stop{};
        })
      ->trigger_on_parse();
  }
  std::vector<std::string> switchNames;
  for (const auto& entry : in.Switches)
  {
    const Switch action = entry.Action;
    CLI::Option* option = app.add_flag_callback(entry.Names,
      [&, action]
      {
        drain();
        action();
      });
    option->trigger_on_parse()->disable_flag_override();
    switchNames.push_back(option->get_name(false, true));
  }
  std::set<std::string> seen;
  for (const auto& entry : in.Options)
  {
    const Handler handle = entry.Handle;
    const bool repeatable = entry.Repeatable;
    // The name a message gives: the long one.
    const std::string flag = entry.Names.substr(entry.Names.rfind(',') + 1);
    app
      .add_option_function<std::string>(entry.Names,
        [&, handle, repeatable, flag](const std::string& marked)
        {
          drain();
          const std::string value = Unmark(marked);
          if (!repeatable && !seen.insert(flag).second)
          {
            in.Error = flag + ": given twice";
            throw Stop{};
          }
          if (!handle(flag, value))
          {
            if (in.Error.empty())
            {
              in.Error = flag + ": bad value '" + value + "'";
            }
            throw Stop{};
          }
        })
      ->expected(1)
      ->trigger_on_parse()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  }

  // The marks (above); CLI11 reads its arguments last to first from a vector.
  std::vector<std::string> reversed = MarkReversed(arguments, in.Switches);
  try
  {
    try
    {
      app.parse(reversed);
      drain();
    }
    catch (const CLI::ArgumentMismatch& mismatch)
    {
      drain(); // an unknown option or a bad plain argument before it comes first
      in.Error = MismatchMessage(mismatch.what(), switchNames, seen);
      result = Result::Error;
    }
    catch (const CLI::ParseError& other)
    {
      drain();
      in.Error = other.what();
      result = Result::Error;
    }
  }
  catch (const Stop&)
  {
    if (result == Result::Run)
    {
      result = Result::Error;
    }
  }
  if (result == Result::Error)
  {
    error = in.Error.empty() ? std::string("bad arguments (see --help)") : in.Error;
  }
  return result;
}

//------------------------------------------------------------------------------
bool ObscuranceArgumentParser::Integer(
  const std::string& flag, const std::string& text, long long low, long long high, long long& value)
{
  if (!ParseInteger(text, low, high, value))
  {
    return this->Fail(flag + ": expected an integer in " + std::to_string(low) + ".." +
      std::to_string(high) + ", got '" + text + "'");
  }
  return true;
}

bool ObscuranceArgumentParser::Int(
  const std::string& flag, const std::string& text, int low, int high, int& value)
{
  long long v = 0;
  if (!this->Integer(flag, text, low, high, v))
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

bool ObscuranceArgumentParser::Number(const std::string& flag, const std::string& text, double low,
  double high, double& value, bool openLow)
{
  if (!ToNumber(text, value) || value < low || value > high || (openLow && value == low))
  {
    std::ostringstream message;
    message << flag << ": expected a finite number in " << (openLow ? "(" : "[") << low << ", "
            << high << "], got '" << text << "'";
    return this->Fail(message.str());
  }
  return true;
}

bool ObscuranceArgumentParser::Triple(const std::string& flag, const std::string& text, double low,
  double high, double value[3], bool openLow)
{
  const auto parts = Split(text, ',');
  if (parts.size() != 3)
  {
    return this->Fail(flag + ": expected three comma-separated numbers X,Y,Z, got '" + text + "'");
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!this->Number(flag, parts[i], low, high, value[i], openLow))
    {
      return false;
    }
  }
  return true;
}

bool ObscuranceArgumentParser::Choice(const std::string& flag, const std::string& text,
  const std::vector<std::string>& names, int& index)
{
  const auto it = std::find(names.begin(), names.end(), text);
  if (it == names.end())
  {
    std::string list;
    for (const auto& name : names)
    {
      list += (list.empty() ? "" : ", ") + name;
    }
    return this->Fail(flag + ": unknown value '" + text + "' (expected one of " + list + ")");
  }
  index = static_cast<int>(it - names.begin());
  return true;
}

std::vector<std::string> ObscuranceArgumentParser::Split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  for (;;)
  {
    const auto at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos)
    {
      return parts;
    }
    start = at + 1;
  }
}

//------------------------------------------------------------------------------
bool ObscuranceArgumentParser::ParseInteger(
  const std::string& text, long long low, long long high, long long& value)
{
  if (text.empty() || text.size() > 20 ||
    text.find_first_not_of("+-0123456789") != std::string::npos)
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size() && value >= low && value <= high;
}

//------------------------------------------------------------------------------
namespace
{
std::string ProgramName(const char* argv0)
{
  const std::string path = argv0 ? argv0 : "program";
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
} // namespace

bool ObscuranceArgumentParser::ParseProgramArguments(
  int argc, char* argv[], const Usage& usage, int& status, bool report)
{
  std::string error;
  const std::vector<std::string> arguments(argv + (argc > 0 ? 1 : 0), argv + argc);
  const Result result = this->Parse(arguments, error);
  status = EXIT_SUCCESS;
  if (result == Result::Error)
  {
    status = report ? UsageError(argc > 0 ? argv[0] : nullptr, error) : EXIT_FAILURE;
  }
  else if (result != Result::Run && report)
  {
    usage(std::cout); // help (or a --version this function's programs do not register)
  }
  return result == Result::Run;
}

int ObscuranceArgumentParser::UsageError(const char* argv0, const std::string& message)
{
  const std::string name = ProgramName(argv0);
  std::cerr << name << ": error: " << message << "\nRun '" << name << " --help' for the options.\n";
  return EXIT_FAILURE;
}
