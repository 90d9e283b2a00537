<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellDomainMap" class="vtkShellDomainMap" label="Shell Domain Map">
      <Documentation short_help="Map data between the shell M and its shelled domain P (polycube, sphere or cylinder shell).">
        The volumetric map of the paper: a point with DomainCoordinates p0 and HarmonicField f goes to X = p0 + s h f n(p0) in the domain shell P (Forward), and a point placed in P is located in P's image of the reference mesh and interpolated back into M (Inverse). Forward then Inverse returns a point to where it was.
      </Documentation>
      <InputProperty name="Input" label="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>The data to map: a point set. Forward: with DomainCoordinates and HarmonicField (the hex mesh, a slice of it), the tet mesh of Shell Harmonic Field (mapped by its curves), or any geometry inside M, with a reference. Inverse: geometry placed in P.</Documentation>
      </InputProperty>
      <InputProperty name="Reference" label="Reference" command="SetInputConnection" port_index="1" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional for Forward on data with DomainCoordinates, required otherwise. The reference mesh: tets or hexes with point data DomainCoordinates and HarmonicField (the output of Hex Shell Mesh). It fixes the domain (field data Domain, or from the coordinates), P0's faces and P's thickness.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Direction" label="Direction" command="SetDirection" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Forward"/>
          <Entry value="1" text="Inverse"/>
        </EnumerationDomain>
        <Documentation>Forward: M to P. Inverse: P to M (needs the reference). Default Forward.</Documentation>
      </IntVectorProperty>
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
      <IntVectorProperty name="KeepPoints" label="Keep Points" command="SetKeepPoints" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Forward only: keep the points in M and only add DomainCoordinates and HarmonicField (e.g. a tet mesh for Shell Solid Texture). Off: the points go to their places in P.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
