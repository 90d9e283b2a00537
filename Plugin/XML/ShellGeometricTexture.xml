<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellGeometricTexture" class="vtkShellGeometricTexture" label="Shell Geometric Texture">
      <Documentation short_help="Carry geometry placed in the domain shell P into the shell M (a shell map).">
        Geometric texture: polydata placed in the domain shell P (between P0 and P1 of Shell Domain Map's embedding) is carried into M's shell by the inverse map, so a pattern laid out on the simple domain follows M. Output: the geometry in M with point data DomainCoordinates and HarmonicField.
      </Documentation>
      <InputProperty name="Input" label="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Polydata placed in P, e.g. small spheres at levels between 0 and 1; its point data is carried along.</Documentation>
      </InputProperty>
      <InputProperty name="Reference" label="Reference" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>Required. The reference mesh: tets or hexes with point data DomainCoordinates and HarmonicField (the output of Hex Shell Mesh). It fixes the domain (field data Domain, or from the coordinates), P0's faces and P's thickness.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaximumEdgeLength" label="Maximum Edge Length" command="SetMaximumEdgeLength" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Triangles are split until no edge is longer than this fraction of the DomainCoordinates' bounding-box diagonal, so that they bend with the shell; 0 = no splitting. Default 0.01.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DomainThickness" label="Domain Thickness" command="SetDomainThickness" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Thickness h of the domain shell P, a fraction of the diagonal of the DomainCoordinates' bounding box; 0 = automatic (0.05, on a polycube at most half of P0's shortest face edge, so that P does not fold at concave edges). Default 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LevelDirection" label="Level Direction" command="SetLevelDirection" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Outward"/>
          <Entry value="2" text="Inward"/>
        </EnumerationDomain>
        <Documentation>How the level f runs in P from P0: Automatic keeps the orientation of the reference's cells; Outward or Inward along P0's normal. Default Automatic.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
