# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers of the Obscurance plugin for pvpython, pvbatch and ParaView's Python shell.

After ``LoadPlugin(...)``::

    import obscurance_paraview as op
    obscurance = Obscurance(Input=reader, DensityMode='Opacity')
    op.use_color_map(obscurance)                # the colour-map editor's functions
    display = op.show_obscurance_volume(obscurance)
    views = ViewpointSaliency(Input=saliency, OpacityFunction=...)
    op.place_camera(views, which="most")        # or "least", "most-per-area"
"""

from paraview import servermanager, simple

# The rows of the best views, as vtkViewpointSaliency writes them into the table's field data.
_BEST_VIEW_FIELDS = {
    "most": "MostSalientView",
    "least": "LeastSalientView",
    "most-per-area": "MostSalientPerUnitAreaView",
}


def _density_array(source):
    """The array the obscurance filter reads (its Density Array), or the input's first."""
    selected = source.GetPropertyValue("SelectInputScalars")
    if selected and len(selected) >= 5 and selected[4]:
        return selected[4]
    arrays = source.Input.PointData.keys()
    if not arrays:
        raise ValueError("the obscurance filter's input has no point arrays")
    return arrays[0]


def use_color_map(source, array=None, spectral=False):
    """Make `source` (Obscurance, Obscurance Preview, Sparse Obscurance, Saliency Opacity,
    Viewpoint Saliency) use the opacity function of `array`'s colour map, the one
    ParaView's colour-map editor edits; with spectral=True also its colours (spectral
    obscurance). Editing the function recomputes the filter on the next update. Returns the
    opacity function proxy."""
    array = array or _density_array(source)
    opacity = simple.GetOpacityTransferFunction(array)
    source.OpacityFunction = opacity
    if "DensityMode" in source.ListProperties():
        source.DensityMode = "Opacity"
    if spectral:
        source.ColorFunction = simple.GetColorTransferFunction(array)
    return opacity


def show_obscurance_volume(source, view=None, array=None, **properties):
    """Show `source` (an image with its scalars and an Obscurance array, e.g. the Obscurance
    filter's output) as an Obscurance Volume coloured by `array`; extra keyword arguments
    set representation properties (ObscuranceMode='Spectral', ObscuranceLow=0.3, ...)."""
    if view is None:
        view = simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(source, view)
    display.SetRepresentationType("Obscurance Volume")
    if array is None:
        names = [n for n in source.PointData.keys()
                 if n not in ("Obscurance", "SpectralObscurance", "Saliency")]
        array = names[0] if names else "Obscurance"
    simple.ColorBy(display, ("POINTS", array))
    for name, value in properties.items():
        setattr(display, name, value)
    return display


def best_view(viewpoints, which="most"):
    """The row of `viewpoints` (a Viewpoint Saliency proxy) for which = "most", "least" or
    "most-per-area", and its camera: (row, position, focal point, view up, parallel scale)."""
    if which not in _BEST_VIEW_FIELDS:
        raise ValueError("which must be one of %s" % ", ".join(sorted(_BEST_VIEW_FIELDS)))
    viewpoints.UpdatePipeline()
    table = servermanager.Fetch(viewpoints)
    if table is None or table.GetNumberOfRows() == 0:
        raise RuntimeError("the Viewpoint Saliency filter produced no views (see its error)")
    index = table.GetFieldData().GetArray(_BEST_VIEW_FIELDS[which])
    if index is None:
        raise RuntimeError("the viewpoint table has no %s field" % _BEST_VIEW_FIELDS[which])
    row = int(index.GetValue(0))

    def column(name):
        return table.GetColumnByName(name).GetTuple(row)

    return (row, column("CameraPosition"), column("CameraFocalPoint"), column("CameraViewUp"),
            column("CameraParallelScale")[0])


def place_camera(viewpoints, which="most", view=None):
    """Put `view`'s camera (default: the active view) on the most, least or most-per-area
    salient view of `viewpoints`, exactly as vtkViewpointSaliency::PlaceCamera would.
    Returns the row of the chosen view."""
    if view is None:
        view = simple.GetActiveViewOrCreate("RenderView")
    row, position, focal, up, scale = best_view(viewpoints, which)
    # paraview.simple resets a view's camera on its first render: have it happen first.
    simple.Render(view)
    view.CameraPosition = list(position)
    view.CameraFocalPoint = list(focal)
    view.CameraViewUp = list(up)
    view.CameraParallelProjection = 1
    view.CameraParallelScale = scale
    return row
