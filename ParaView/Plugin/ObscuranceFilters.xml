<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- The obscurance filters of Obscurance::Filters, in the Filters menu under "Obscurance".
       Python names come from the labels (Obscurance(NumberOfDirections=162, ...)). -->
  <ProxyGroup name="filters">
    <!-- ================================================================ -->
    <SourceProxy name="Obscurance" class="vtkImageObscurance" label="Obscurance">
      <Documentation short_help="Per-voxel obscurance (Ruiz et al. 2008)."
                     long_help="Obscurance and, with a colour function, spectral obscurance of an image.">
        For every voxel, the mean over a set of directions of rho(d), d the distance to the
        nearest denser voxel along the direction (1 when there is none within MaxDistance).
        The output carries the input's point arrays and "Obscurance" (and
        "SpectralObscurance" with a colour function), ready for the Obscurance Volume
        representation.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Density Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array whose values (or their opacity) are the density.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="InputComponent" label="Density Component" command="SetInputComponent"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Component of the density array.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDirections" label="Number Of Directions"
                         command="SetNumberOfDirections" number_of_elements="1" default_values="42">
        <EnumerationDomain name="enum">
          <Entry value="12" text="12"/><Entry value="42" text="42"/><Entry value="162" text="162"/>
          <Entry value="642" text="642"/><Entry value="2562" text="2562"/>
        </EnumerationDomain>
        <Documentation>Directions: vertices of a subdivided icosahedron.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticMaxDistance" label="Automatic Max Distance"
                         command="SetAutomaticMaxDistance" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>On: dmax is 64 times the smallest spacing.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxDistance" label="Max Distance" command="SetMaxDistance"
                            number_of_elements="1" default_values="64">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>dmax in world units (used when Automatic Max Distance is off).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="AutomaticMaxDistance" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="DistanceFunction" label="Distance Function" command="SetDistanceFunction"
                         number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All Or Nothing"/><Entry value="1" text="Linear"/>
          <Entry value="2" text="Exponential"/><Entry value="3" text="Square Root"/>
        </EnumerationDomain>
        <Documentation>rho(d): 0, d/dmax, 1-exp(-d/dmax) or sqrt(d/dmax).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DensityMode" label="Density Mode" command="SetDensityMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Intensity"/><Entry value="1" text="Opacity"/>
        </EnumerationDomain>
        <Documentation>Intensity: the scalar itself; Opacity: its opacity under Opacity Function.</Documentation>
      </IntVectorProperty>
      <ProxyProperty name="OpacityFunction" label="Opacity Function"
                     command="SetOpacityTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="piecewise_functions"/></ProxyGroupDomain>
        <Documentation>
          The opacity function of Opacity mode, e.g. the one of the colour-map editor:
          GetOpacityTransferFunction('array') in Python, or the "Obscurance: Use Color Map"
          macro. Editing it recomputes the obscurance on the next update.
        </Documentation>
      </ProxyProperty>
      <IntVectorProperty name="VisibleVoxelsOnly" label="Visible Voxels Only"
                         command="SetVisibleVoxelsOnly" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Default off. On: only the voxels that a volume rendering through the Opacity
          Function can see are computed, exactly (the same values as with it off); every
          other voxel gets obscurance 1 (and Ambient Color). Needs the Opacity Function, in
          both density modes (without one the filter fails with an error); editing the
          function recomputes. Where few voxels are seen (a bone preset on a CT), only
          those and the voxels that can occlude them are swept.
        </Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                        property="OpacityFunction" value="null" inverse="1"/></Hints>
      </IntVectorProperty>
      <ProxyProperty name="ColorFunction" label="Color Function"
                     command="SetColorTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="lookup_tables"/></ProxyGroupDomain>
        <Documentation>
          When set, the output also carries SpectralObscurance (colour bleeding): the colour
          map of the density array, GetColorTransferFunction('array') in Python.
        </Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="AmbientColor" label="Ambient Color" command="SetAmbientColor"
                            number_of_elements="3" default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Spectral obscurance of an unoccluded direction.</Documentation>
        <!-- value="null": ParaView 5.11's decorator compares a proxy property only with
             "null" (no proxy); any other value hides the widget once a proxy is set. -->
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                        property="ColorFunction" value="null" inverse="1"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="PassInputArrays" label="Pass Input Arrays"
                         command="SetPassInputArrays" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the input's point arrays beside the obscurance.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="ObscurancePreview" class="vtkImageObscurancePreview"
                 label="Obscurance Preview (approximate)">
      <Documentation short_help="APPROXIMATE obscurance on a coarser grid, for editing transfer functions."
                     long_help="The exact obscurance of a coarser density: a fast approximation.">
        An approximation of the Obscurance filter, for editing transfer functions on large
        volumes: the input's density is averaged in blocks of Shrink Factor^3 voxels (in
        Opacity mode the voxels' opacities are averaged), and the exact obscurance of that
        coarse density is computed on the coarse grid (one point per block, spacing Shrink
        Factor times the input's), with the same directions, rho and Max Distance in world
        units. The output is that coarse grid with "Obscurance" only; its error against the
        full obscurance is measured in docs/benchmarks/clinical.md.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Density Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array whose values (or their opacity) are the density.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="InputComponent" label="Density Component" command="SetInputComponent"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Component of the density array.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShrinkFactor" label="Shrink Factor" command="SetShrinkFactor"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="2" max="8"/>
        <Documentation>
          Block size f, 2 to 8 (default 2): the coarse grid has f^3 times fewer voxels.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDirections" label="Number Of Directions"
                         command="SetNumberOfDirections" number_of_elements="1" default_values="12">
        <EnumerationDomain name="enum">
          <Entry value="12" text="12"/><Entry value="42" text="42"/><Entry value="162" text="162"/>
          <Entry value="642" text="642"/><Entry value="2562" text="2562"/>
        </EnumerationDomain>
        <Documentation>Directions: vertices of a subdivided icosahedron (default 12).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticMaxDistance" label="Automatic Max Distance"
                         command="SetAutomaticMaxDistance" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On: dmax is 64 times the smallest spacing of the input (not of the coarse grid),
          as in the Obscurance filter.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxDistance" label="Max Distance" command="SetMaxDistance"
                            number_of_elements="1" default_values="64">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>dmax in world units (used when Automatic Max Distance is off).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="AutomaticMaxDistance" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="DistanceFunction" label="Distance Function" command="SetDistanceFunction"
                         number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All Or Nothing"/><Entry value="1" text="Linear"/>
          <Entry value="2" text="Exponential"/><Entry value="3" text="Square Root"/>
        </EnumerationDomain>
        <Documentation>rho(d): 0, d/dmax, 1-exp(-d/dmax) or sqrt(d/dmax).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DensityMode" label="Density Mode" command="SetDensityMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Intensity"/><Entry value="1" text="Opacity"/>
        </EnumerationDomain>
        <Documentation>
          Intensity: the blocks average the scalars; Opacity: they average the scalars'
          opacities under Opacity Function.
        </Documentation>
      </IntVectorProperty>
      <ProxyProperty name="OpacityFunction" label="Opacity Function"
                     command="SetOpacityTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="piecewise_functions"/></ProxyGroupDomain>
        <Documentation>
          The opacity function of Opacity mode, e.g. the colour map's
          (GetOpacityTransferFunction('array')). Editing it recomputes the preview.
        </Documentation>
      </ProxyProperty>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="ObscuranceSaliency" class="vtkImageSaliency" label="Saliency">
      <Documentation short_help="Voxel saliency of an obscurance image (Ruiz et al. 2008, 5.2)."
                     long_help="Saliency from the curvature of the obscurance.">
        The saliency of each voxel, from a quadric fit of the obscurance around it. The
        output keeps the input's arrays and adds "Saliency".
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Obscurance Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0" default_values="Obscurance">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The obscurance array.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NeighborhoodRadius" label="Neighborhood Radius"
                         command="SetNeighborhoodRadius" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>Radius of the fitting neighbourhood, in voxels.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeightFunction" label="Weight Function" command="SetWeightFunction"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Distance"/><Entry value="1" text="Inverse Distance"/>
          <Entry value="2" text="Uniform"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="NormalizeGradient" label="Normalize Gradient"
                         command="SetNormalizeGradient" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="ScaleToUnitRange" label="Scale To Unit Range"
                         command="SetScaleToUnitRange" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScaleMaximum" label="Scale Maximum" command="SetScaleMaximum"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputGradient" label="Output Gradient" command="SetOutputGradient"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="PassInputArrays" label="Pass Input Arrays"
                         command="SetPassInputArrays" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="ObscuranceSaliencyOpacity" class="vtkImageSaliencyOpacity"
                 label="Saliency Opacity">
      <Documentation short_help="Opacity modulated by saliency (Ruiz et al. 2008, Fig. 7).">
        The volume's opacity times its saliency, or thresholded and scaled ("ModulatedOpacity").
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
      </InputProperty>
      <InputProperty name="Saliency" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <Documentation>The saliency image (optional: else the volume's own Saliency array).</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
      </StringVectorProperty>
      <ProxyProperty name="OpacityFunction" label="Opacity Function"
                     command="SetOpacityTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="piecewise_functions"/></ProxyGroupDomain>
      </ProxyProperty>
      <IntVectorProperty name="Mode" label="Mode" command="SetMode" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Multiply"/><Entry value="1" text="Threshold Gain"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="Threshold" label="Threshold" command="SetThreshold"
                            number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gain" label="Gain" command="SetGain" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1000000"/>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="ViewpointSaliency" class="vtkViewpointSaliency" label="Viewpoint Saliency">
      <Documentation short_help="Saliency of viewpoints and the most salient views (eq. 6).">
        A table with one row per viewpoint: ViewpointDirection, Saliency, VoxelSaliency,
        ProjectedArea and SaliencyPerUnitArea. The plugin's Python module
        obscurance_paraview puts a view's camera on the most, least or most-per-area
        salient view.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
      </InputProperty>
      <InputProperty name="Saliency" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <Documentation>The saliency image (optional: else the volume's own Saliency array).</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
      </StringVectorProperty>
      <ProxyProperty name="OpacityFunction" label="Opacity Function"
                     command="SetOpacityTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="piecewise_functions"/></ProxyGroupDomain>
      </ProxyProperty>
      <IntVectorProperty name="NumberOfViewpoints" label="Number Of Viewpoints"
                         command="SetNumberOfViewpoints" number_of_elements="1" default_values="162">
        <EnumerationDomain name="enum">
          <Entry value="12" text="12"/><Entry value="42" text="42"/><Entry value="162" text="162"/>
          <Entry value="642" text="642"/><Entry value="2562" text="2562"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="AreaOpacityThreshold" label="Area Opacity Threshold"
                            command="SetAreaOpacityThreshold" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Obscurance"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="SparseObscurance" class="vtkSparseImageObscurance" label="Sparse Obscurance">
      <Documentation short_help="Obscurance of the voxels above a threshold only.">
        The obscurance of the active voxels (density above Threshold) of a sparse volume, as
        points with the Obscurance and VoxelIndex arrays; the inactive voxels are never stored.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Density Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
      </StringVectorProperty>
      <DoubleVectorProperty name="Threshold" label="Threshold" command="SetThreshold"
                            number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="NumberOfDirections" label="Number Of Directions"
                         command="SetNumberOfDirections" number_of_elements="1" default_values="42">
        <EnumerationDomain name="enum">
          <Entry value="12" text="12"/><Entry value="42" text="42"/><Entry value="162" text="162"/>
          <Entry value="642" text="642"/><Entry value="2562" text="2562"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticMaxDistance" label="Automatic Max Distance"
                         command="SetAutomaticMaxDistance" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxDistance" label="Max Distance" command="SetMaxDistance"
                            number_of_elements="1" default_values="64">
        <DoubleRangeDomain name="range" min="0"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="DistanceFunction" label="Distance Function" command="SetDistanceFunction"
                         number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All Or Nothing"/><Entry value="1" text="Linear"/>
          <Entry value="2" text="Exponential"/><Entry value="3" text="Square Root"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="DensityMode" label="Density Mode" command="SetDensityMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Intensity"/><Entry value="1" text="Opacity"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <ProxyProperty name="OpacityFunction" label="Opacity Function"
                     command="SetOpacityTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="piecewise_functions"/></ProxyGroupDomain>
      </ProxyProperty>
      <IntVectorProperty name="SlabThickness" label="Slab Thickness" command="SetSlabThickness"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
