# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# ParaView macro (Macros > Import new macro...): puts the active view's camera on the most
# salient view of the active Viewpoint Saliency filter (Ruiz et al. 2008, eq. 6).  For the
# least salient or the most salient per unit area, call
# obscurance_paraview.place_camera(source, "least" or "most-per-area") in the Python shell.
from paraview import simple
import obscurance_paraview  # loaded with the Obscurance plugin

source = simple.GetActiveSource()
if source is None or source.GetXMLName() != "ViewpointSaliency":
    raise RuntimeError("select a Viewpoint Saliency filter first")
view = simple.GetActiveView()
if view is None:
    raise RuntimeError("no active view")
simple.Render(view)  # a view's first render resets its camera: let it happen before
row = obscurance_paraview.place_camera(source, "most", view)
print("camera on view %d, the most salient" % row)
simple.Render(view)
