<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- "Obscurance Volume": ParaView's image volume rendering with obscurance shading, next to
       "Volume" in the representation list of image data. -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="ObscuranceVolumeRepresentation"
                         class="vtkObscuranceVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        Volume rendering whose shading is multiplied by the obscurance of a point array
        (Ruiz et al. 2008, section 5.1), with spectral obscurance and saliency-driven opacity.
      </Documentation>
      <IntVectorProperty name="ObscuranceShading" label="Obscurance Shading"
                         command="SetObscuranceShading" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Off: the volume renders as the plain Volume representation.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ObscuranceArrayName" label="Obscurance Array"
                            command="SetObscuranceArrayName" number_of_elements="1"
                            default_values="Obscurance">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
                         input_domain_name="input_array_any">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>One-component point array in [0, 1] with the volume's dimensions.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ShadingMode" label="Obscurance Mode" command="SetShadingMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Modulate"/>
          <Entry value="1" text="Spectral"/>
          <Entry value="2" text="Obscurance Only"/>
        </EnumerationDomain>
        <Documentation>
          Modulate: shaded colour x O (eq. 5). Spectral: x the RGB spectral obscurance
          (colour bleeding). Obscurance Only: the grey obscurance with the volume's opacity.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Low" label="Obscurance Low" command="SetLow"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Obscurances below Low become 0 (section 5.1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="High" label="Obscurance High" command="SetHigh"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Obscurances above High become 1 (section 5.1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AmbientOnly" label="Ambient Only" command="SetAmbientOnly"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>On: only the ambient term is multiplied (classic ambient occlusion).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SpectralObscuranceArrayName" label="Spectral Obscurance Array"
                            command="SetSpectralObscuranceArrayName" number_of_elements="1"
                            default_values="SpectralObscurance" panel_visibility="advanced">
        <Documentation>Three-component point array of Spectral mode.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ObscuranceInterpolation" label="Obscurance Interpolation"
                         command="SetObscuranceInterpolation" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/><Entry value="1" text="Linear"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="SaliencyOpacityMode" label="Saliency Opacity"
                         command="SetSaliencyOpacityMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off"/>
          <Entry value="1" text="Multiply"/>
          <Entry value="2" text="Threshold Gain"/>
        </EnumerationDomain>
        <Documentation>
          Saliency-driven opacity (section 5.2): opacity x S, or 0 below the threshold and
          opacity x gain above it.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SaliencyArrayName" label="Saliency Array"
                            command="SetSaliencyArrayName" number_of_elements="1"
                            default_values="Saliency" panel_visibility="advanced"/>
      <DoubleVectorProperty name="SaliencyThreshold" label="Saliency Threshold"
                            command="SetSaliencyThreshold" number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SaliencyGain" label="Saliency Gain" command="SetSaliencyGain"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShadingActive" label="Shading Active"
                         command="GetShadingActive" information_only="1">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <StringVectorProperty name="ShadingRefusalReason" label="Shading Refusal Reason"
                            command="GetShadingRefusalReason" information_only="1">
        <SimpleStringInformationHelper/>
      </StringVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="ObscuranceVolumeRepresentation" text="Obscurance Volume"/>
      <SubProxy>
        <Proxy name="ObscuranceVolumeRepresentation" proxygroup="representations"
               proxyname="ObscuranceVolumeRepresentation"/>
        <!-- The colour map, opacity function and volume settings are the Volume
             representation's: switching between the two keeps them. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Obscurance Shading">
            <Property name="ObscuranceShading"/>
            <Property name="ObscuranceArrayName"/>
            <Property name="ShadingMode"/>
            <Property name="Low"/>
            <Property name="High"/>
            <Property name="AmbientOnly"/>
            <Property name="SpectralObscuranceArrayName"/>
            <Property name="ObscuranceInterpolation"/>
            <Property name="SaliencyOpacityMode"/>
            <Property name="SaliencyArrayName"/>
            <Property name="SaliencyThreshold"/>
            <Property name="SaliencyGain"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Obscurance Volume"/>
            </Hints>
          </PropertyGroup>
          <Property name="ShadingActive" panel_visibility="never"/>
          <Property name="ShadingRefusalReason" panel_visibility="never"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
