// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/PiecewiseFunction.h"

#include <algorithm>
#include <cmath>

namespace obscurance
{
bool PiecewiseFunction::AddPoint(double x, double y, double midpoint, double sharpness)
{
  if (!(midpoint >= 0.0 && midpoint <= 1.0) || !(sharpness >= 0.0 && sharpness <= 1.0) ||
    !std::isfinite(x))
  {
    return false;
  }
  const auto at = std::lower_bound(this->Nodes.begin(), this->Nodes.end(), x,
    [](const Node& node, double value) { return node.X < value; });
  if (at != this->Nodes.end() && at->X == x)
  {
    *at = Node{ x, y, midpoint, sharpness };
  }
  else
  {
    this->Nodes.insert(at, Node{ x, y, midpoint, sharpness });
  }
  return true;
}

std::string PiecewiseFunction::Check() const
{
  for (std::size_t i = 0; i < this->Nodes.size(); ++i)
  {
    const Node& n = this->Nodes[i];
    if (!std::isfinite(n.X) || !std::isfinite(n.Y))
    {
      return "node " + std::to_string(i) + " is not finite";
    }
    if (!(n.Midpoint >= 0.0 && n.Midpoint <= 1.0) || !(n.Sharpness >= 0.0 && n.Sharpness <= 1.0))
    {
      return "node " + std::to_string(i) + " has a midpoint or sharpness outside [0, 1]";
    }
    if (i > 0 && !(this->Nodes[i - 1].X <= n.X))
    {
      return "the nodes are not sorted by x";
    }
  }
  return std::string();
}

double PiecewiseFunction::GetValue(double value) const
{
  // VTK evaluates one value as a table of one entry halfway between start and end (both the
  // value): the same rounding here (it only matters where value + value overflows).
  const double x = 0.5 * (value + value);
  const int n = static_cast<int>(this->Nodes.size());
  // The first node at or after x (VTK walks the nodes while x is beyond them).
  int idx = 0;
  while (idx < n && x > this->Nodes[idx].X)
  {
    ++idx;
  }
  if (idx >= n)
  {
    return this->Clamping && n > 0 ? this->Nodes[n - 1].Y : 0.0;
  }
  if (idx == 0)
  {
    return this->Clamping ? this->Nodes[0].Y : 0.0;
  }
  const Node& lower = this->Nodes[idx - 1];
  const Node& upper = this->Nodes[idx];
  const double x1 = lower.X, x2 = upper.X, y1 = lower.Y, y2 = upper.Y;
  // Away from the ends of the segment, where the midpoint's adjustment divides by zero.
  const double midpoint = std::min(std::max(lower.Midpoint, 0.00001), 0.99999);
  const double sharpness = lower.Sharpness;

  double s = this->UseLogScale
    ? (std::log10(x) - std::log10(x1)) / (std::log10(x2) - std::log10(x1))
    : (x - x1) / (x2 - x1);
  // The midpoint's value is (y1 + y2) / 2.
  if (s < midpoint)
  {
    s = 0.5 * s / midpoint;
  }
  else
  {
    s = 0.5 + 0.5 * (s - midpoint) / (1.0 - midpoint);
  }
  if (sharpness > 0.99)
  {
    return s < 0.5 ? y1 : y2;
  }
  if (sharpness < 0.01)
  {
    return (1 - s) * y1 + s * y2;
  }
  // A hermite curve whose tangents shrink and whose parameter is pulled towards the ends as
  // the sharpness grows.
  if (s < .5)
  {
    s = 0.5 * std::pow(s * 2, 1.0 + 10 * sharpness);
  }
  else if (s > .5)
  {
    s = 1.0 - 0.5 * std::pow((1.0 - s) * 2, 1 + 10 * sharpness);
  }
  const double ss = s * s;
  const double sss = ss * s;
  const double h1 = 2 * sss - 3 * ss + 1;
  const double h2 = -2 * sss + 3 * ss;
  const double h3 = sss - 2 * ss + s;
  const double h4 = sss - ss;
  const double t = (1.0 - sharpness) * (y2 - y1);
  const double curve = h1 * y1 + h2 * y2 + h3 * t + h4 * t;
  const double lowest = (y1 < y2) ? y1 : y2;
  const double highest = (y1 > y2) ? y1 : y2;
  return std::min(std::max(curve, lowest), highest);
}
} // namespace obscurance
