<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellSolidTexture" class="vtkShellSolidTexture" label="Shell Solid Texture">
      <Documentation short_help="Sample a 3D texture (an image, wood or marble) at each point's place in the domain shell P.">
        Solid texture mapping: each point goes to its place in P (Shell Domain Map's Forward) and a 3D texture is sampled there: an image over P (trilinear), or procedural wood (noisy rings around Texture Axis) or marble (a turbulent sine across it). Output: point data SolidTexture, seamless through the shell.
      </Documentation>
      <InputProperty name="Input" label="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>A dataset with point data DomainCoordinates and HarmonicField: the hex mesh of Hex Shell Mesh, or a slice or surface of it. It also sets the domain shell P up.</Documentation>
      </InputProperty>
      <InputProperty name="TextureImage" label="Texture Image" command="SetInputConnection" port_index="1" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional, for the Image texture: an image whose point scalars (any components) cover P's bounding box.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Texture" label="Texture" command="SetTexture" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Image"/>
          <Entry value="1" text="Wood"/>
          <Entry value="2" text="Marble"/>
        </EnumerationDomain>
        <Documentation>Image: the Texture Image input. Wood: rings around Texture Axis. Marble: veins across it. Default Wood.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Frequency" label="Frequency" command="SetFrequency" number_of_elements="1" default_values="8">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6"/>
        <Documentation>Rings (wood) or veins (marble) across the diagonal of P's bounding box. Default 8.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseAmplitude" label="Noise Amplitude" command="SetNoiseAmplitude" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Strength of the noise, in rings or veins; 0 gives perfect rings or straight veins. Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseScale" label="Noise Scale" command="SetNoiseScale" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6"/>
        <Documentation>Noise cells across the diagonal of P's bounding box; larger gives finer grain. Default 4.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TextureAxis" label="Texture Axis" command="SetTextureAxis" number_of_elements="3" default_values="0 0 1">
        <Documentation>The wood's ring axis (through the centre of P's box) and the direction across the marble's veins, in domain coordinates. Default (0, 0, 1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RandomSeed" label="Random Seed" command="SetRandomSeed" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>Seed of the noise: another seed gives another grain. Default 0.</Documentation>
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
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
