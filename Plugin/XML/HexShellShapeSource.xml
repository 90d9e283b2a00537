<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="HexShellShapeSource" class="vtkHexShellShapeSource" label="Hex Shell Shape Source">
      <Documentation short_help="Closed test surfaces with known genus, volume and polycube map.">
        Closed, outward-facing test surfaces of known genus: CubeSphere (genus 0), Torus (1), BoxTorus (1) and DoubleBoxTorus (2). With Generate Polycube Map, the cube-sphere and the box shapes carry their exact polycube map (PolycubeCoordinates, ChartLabel, PolycubeLatticeSpacing), as Polycube Map gives it.
      </Documentation>
      <IntVectorProperty name="Shape" label="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="CubeSphere"/>
          <Entry value="1" text="Torus"/>
          <Entry value="2" text="BoxTorus"/>
          <Entry value="3" text="DoubleBoxTorus"/>
        </EnumerationDomain>
        <Documentation>The shape to generate.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" label="Radius" command="SetRadius" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-12" max="1e12"/>
        <Documentation>Sphere radius, torus major radius, or cube edge of the box shapes (model units).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinorRadius" label="Minor Radius" command="SetMinorRadius" number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="1e-12" max="1e12"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1"/>
        </Hints>
        <Documentation>Tube radius of the Torus; must be smaller than Radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Resolution" label="Resolution" command="SetResolution" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Grid subdivisions per cube edge (the Torus gets 4n x 2n).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Warp" label="Warp" command="SetWarp" number_of_elements="1" default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Amplitude of a smooth bijective bend of the box shapes, as a fraction of the cube edge.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GeneratePolycubeMap" label="Generate Polycube Map" command="SetGeneratePolycubeMap" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Attach the exact polycube map where the shape has one.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
