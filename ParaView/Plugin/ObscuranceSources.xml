<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- The paper's phantoms, in the Sources menu under "Obscurance". -->
  <ProxyGroup name="sources">
    <SourceProxy name="CubePhantom" class="vtkImageCubePhantomSource" label="Cube Phantom">
      <Documentation short_help="The paper's cube: floor and two walls (labels 1-3).">
        A cube of Size voxels with a floor and two walls (labels 1, 2, 3; 0 empty), the
        scene of the paper's colour-bleeding figure.
      </Documentation>
      <IntVectorProperty name="Size" label="Size" command="SetSize" number_of_elements="1"
                         default_values="128">
        <IntRangeDomain name="range" min="2" max="4096"/>
      </IntVectorProperty>
      <IntVectorProperty name="WallThickness" label="Wall Thickness" command="SetWallThickness"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="4096"/>
        <Documentation>0: Size / 8.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>
    <SourceProxy name="ConcentricSpheresPhantom" class="vtkImageConcentricSpheresSource"
                 label="Concentric Spheres Phantom">
      <Documentation short_help="Three nested spheres of increasing density."/>
      <IntVectorProperty name="Size" label="Size" command="SetSize" number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="2" max="4096"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radii" label="Radii" command="SetRadii" number_of_elements="3"
                            default_values="0.9 0.6 0.3"/>
      <IntVectorProperty name="Densities" label="Densities" command="SetDensities"
                         number_of_elements="3" default_values="64 128 255"/>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>
    <SourceProxy name="VesselTreePhantom" class="vtkImageVesselTreeSource"
                 label="Vessel Tree Phantom">
      <Documentation short_help="A synthetic vessel tree with an aneurysm."/>
      <IntVectorProperty name="Size" label="Size" command="SetSize" number_of_elements="1"
                         default_values="256">
        <IntRangeDomain name="range" min="16" max="2048"/>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" label="Seed" command="SetSeed" number_of_elements="1"
                         default_values="1"/>
      <IntVectorProperty name="NumberOfGenerations" label="Number Of Generations"
                         command="SetNumberOfGenerations" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="10"/>
      </IntVectorProperty>
      <IntVectorProperty name="VesselIntensity" label="Vessel Intensity"
                         command="SetVesselIntensity" number_of_elements="1" default_values="220">
        <IntRangeDomain name="range" min="0" max="255"/>
      </IntVectorProperty>
      <IntVectorProperty name="BackgroundNoise" label="Background Noise"
                         command="SetBackgroundNoise" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="20"/>
      </IntVectorProperty>
      <IntVectorProperty name="Aneurysm" label="Aneurysm" command="SetAneurysm"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Obscurance"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
