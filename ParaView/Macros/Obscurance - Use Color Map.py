# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# ParaView macro (Macros > Import new macro...): the active Obscurance (or Obscurance Preview,
# Sparse Obscurance, Saliency Opacity, Viewpoint Saliency) filter takes the opacity function
# (and, where it has a Color Function, the colours) of its density array's colour map, the
# ones the colour-map editor edits.  Editing them afterwards recomputes the filter on the
# next update.
from paraview import simple
import obscurance_paraview  # loaded with the Obscurance plugin

source = simple.GetActiveSource()
if source is None or "OpacityFunction" not in source.ListProperties():
    raise RuntimeError("select an Obscurance filter (one with an Opacity Function) first")
obscurance_paraview.use_color_map(source, spectral="ColorFunction" in source.ListProperties())
if simple.GetActiveView() is not None:
    simple.Render()
