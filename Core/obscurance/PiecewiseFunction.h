// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   PiecewiseFunction.h
 * @brief  A transfer function by nodes, evaluated as vtkPiecewiseFunction::GetValue does.
 *
 * The opacity density of the core.  Nodes carry x, y, a midpoint and a sharpness in [0, 1];
 * between two nodes the first one's midpoint and sharpness shape the curve: linear below
 * sharpness 0.01, a step at the midpoint above 0.99, and a hermite curve in between.  Outside
 * the nodes the function is the nearest end node's value with Clamping, 0 without.  The
 * evaluation repeats VTK 9.1's arithmetic, so the VTK filters and the pip package give the
 * same opacities, bit for bit (Testing/Cxx/TestCorePiecewiseFunction.cxx compares it with
 * vtkPiecewiseFunction on random functions).
 */
#ifndef obscurance_PiecewiseFunction_h
#define obscurance_PiecewiseFunction_h

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace obscurance
{
class PiecewiseFunction
{
public:
  struct Node
  {
    double X, Y, Midpoint, Sharpness;
  };

  /// Adds a node (kept sorted by x; a node at the same x is replaced, as VTK does).  False,
  /// with nothing added, for a midpoint or sharpness outside [0, 1] or a non-finite x.
  bool AddPoint(double x, double y, double midpoint = 0.5, double sharpness = 0.0);

  /// Takes nodes as they are (sorted by x; equal x allowed, as VTK's AllowDuplicateScalars):
  /// the way to copy a vtkPiecewiseFunction's nodes in its own order.
  void SetNodes(std::vector<Node> nodes) { this->Nodes = std::move(nodes); }

  void RemoveAllPoints() { this->Nodes.clear(); }
  const std::vector<Node>& GetNodes() const { return this->Nodes; }
  int GetSize() const { return static_cast<int>(this->Nodes.size()); }
  /// x, y, midpoint, sharpness of node `index` (vtkPiecewiseFunction::GetNodeValue's order).
  void GetNodeValue(int index, double node[4]) const
  {
    const Node& n = this->Nodes[static_cast<std::size_t>(index)];
    node[0] = n.X;
    node[1] = n.Y;
    node[2] = n.Midpoint;
    node[3] = n.Sharpness;
  }
  bool GetClamping() const { return this->Clamping; }

  /// Outside the nodes: the end nodes' values (true, VTK's default) or 0.
  bool Clamping = true;
  /// Interpolates in log10(x) between nodes (vtkPiecewiseFunction::UseLogScale).
  bool UseLogScale = false;

  /// The function's value at x (NaN x: as VTK, the value before the first node).
  double GetValue(double x) const;

  /// Why the nodes cannot be used, or empty when they can (sorted, finite, in range).
  std::string Check() const;

private:
  std::vector<Node> Nodes;
};
} // namespace obscurance

#endif
