// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Settings.h
 * @brief  The settings every front end shares, defined once: defaults, names, enumerations.
 *
 * The VTK filters, the programs, the ParaView plugin and the pip package take these from
 * here (docs/obscurance.md explains each).
 */
#ifndef obscurance_Settings_h
#define obscurance_Settings_h

#include <algorithm>
#include <cmath>
#include <cstring>

namespace obscurance
{
/// rho(d), the weight of an occluder at distance d (d / dmax = x): 0, x, 1 - e^-x, sqrt(x).
enum DistanceFunction
{
  AllOrNothing = 0,
  Linear = 1,
  Exponential = 2,
  SquareRoot = 3
};
constexpr int NumberOfDistanceFunctions = 4;

/// What a voxel's density is: its scalar, or the opacity transfer function of it.
enum DensityMode
{
  Intensity = 0,
  Opacity = 1
};

constexpr int DefaultNumberOfDirections = 42;
constexpr DistanceFunction DefaultDistanceFunction = SquareRoot;
/// The automatic dmax is this many times the smallest spacing.
constexpr double AutomaticMaxDistanceFactor = 64.0;

/// The output arrays' names.
constexpr const char* ObscuranceArrayName = "Obscurance";
constexpr const char* SpectralObscuranceArrayName = "SpectralObscurance";

/// The distance function's name ("AllOrNothing", "Linear", "Exponential", "SquareRoot").
inline const char* DistanceFunctionName(int function)
{
  switch (function)
  {
    case AllOrNothing:
      return "AllOrNothing";
    case Linear:
      return "Linear";
    case Exponential:
      return "Exponential";
    default:
      return "SquareRoot";
  }
}

/// The distance function's name on command lines ("all-or-nothing", "linear", "exponential",
/// "sqrt"): the `obscurance` program's --rho, the viewer and the figure scripts.
inline const char* DistanceFunctionOptionName(int function)
{
  switch (function)
  {
    case AllOrNothing:
      return "all-or-nothing";
    case Linear:
      return "linear";
    case Exponential:
      return "exponential";
    default:
      return "sqrt";
  }
}

/// The option names as text, "all-or-nothing, linear, exponential or sqrt" (for messages).
inline const char* DistanceFunctionOptionNamesText()
{
  return "all-or-nothing, linear, exponential or sqrt";
}

namespace detail
{
inline bool IsNameSeparator(char c)
{
  return c == ' ' || c == '-' || c == '_';
}

/// True when `name` spells `known`, ignoring ASCII case and the separators ' ', '-' and '_'
/// ("Square Root", "square-root" and "SQUAREROOT" spell "SquareRoot").
inline bool SpellsName(const char* known, const char* name)
{
  for (;; ++known, ++name)
  {
    while (IsNameSeparator(*known))
    {
      ++known;
    }
    while (IsNameSeparator(*name))
    {
      ++name;
    }
    if (!*known || !*name)
    {
      return !*known && !*name;
    }
    if ((*known | 0x20) != (*name | 0x20)) // ASCII letters only
    {
      return false;
    }
  }
}
}

/// The function named `name`: its name (DistanceFunctionName, in any case, with or without
/// spaces, hyphens or underscores between the words) or its option name
/// (DistanceFunctionOptionName, any case); -1 for anything else.
inline int DistanceFunctionFromName(const char* name)
{
  for (int f = 0; name && *name && f < NumberOfDistanceFunctions; ++f)
  {
    if (detail::SpellsName(DistanceFunctionName(f), name) ||
      detail::SpellsName(DistanceFunctionOptionName(f), name))
    {
      return f;
    }
  }
  return -1;
}

/// The automatic MaxDistance: AutomaticMaxDistanceFactor times the smallest spacing.
inline double AutomaticMaxDistance(const double spacing[3])
{
  return AutomaticMaxDistanceFactor *
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
}
} // namespace obscurance

#endif
