<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HexShellMesh" class="vtkHexShellMesher" label="Hex Shell Mesh">
      <Documentation short_help="The whole hex shell pipeline in one step: closed surface in, layered all-hex shell out.">
        Runs steps 1-7 (Offset Shell, Shell Tet Mesh, Shell Harmonic Field, Polycube Map,
        Polycube Quad Mesh, Shell Hex Sweep) on a closed surface. Output: hexes with cell data
        Layer and QuadId, point data HarmonicField, field data of the quality summary and of
        each step's time. Errors name the step.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed, manifold, consistently oriented triangle surface (inward-facing surfaces are reoriented).</Documentation>
      </InputProperty>
      <InputProperty name="SecondSurface" label="Second Surface" command="SetInputConnection" port_index="1" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: the other boundary of the shell instead of an offset: a closed surface of the input's genus, disjoint from it, enclosing it or inside it. The thickness properties are then unused.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Thickness" label="Thickness" command="SetThickness" number_of_elements="1" default_values="1.0">
        <Documentation>Signed shell thickness in Thickness Units: positive grows outward, negative inward; zero is an error. Default: 1 (1% of the bounding-box diagonal).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ThicknessUnits" label="Thickness Units" command="SetThicknessUnits" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Percent Of Diagonal"/>
          <Entry value="1" text="Model Units"/>
        </EnumerationDomain>
        <Documentation>Percent Of Diagonal: Thickness is a percentage of the input's bounding-box diagonal (the same relative shell on any model). Model Units: the units of the coordinates. The field data Thickness holds the value used.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdaptiveThickness" label="Adaptive Thickness" command="SetAdaptiveThickness" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the thickness wherever the shell fits, and reduce it smoothly only where the solid is thinner, or parts are closer, than twice the thickness. Off: exactly the thickness, or an error naming where it does not fit.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumThicknessRatio" label="Minimum Thickness Ratio" command="SetMinimumThicknessRatio" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>The adaptive thickness never goes below this fraction of the thickness. Default: 0.25.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ThicknessArray" label="Thickness Array" command="SetThicknessArray" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Name of a point-data array of the input giving a per-vertex thickness in model units (the paper's variable thickness; the side is the sign of Thickness). Empty: a uniform thickness.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfLayers" label="Number Of Layers" command="SetNumberOfLayers" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Number of hex layers (at least 1).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" label="Target Edge Length" command="SetTargetEdgeLength" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="1e300"/>
        <Documentation>Target quad edge length on M0 in model units (0 = automatic).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetTargetEdgeLength" label="Tet Target Edge Length" command="SetTetTargetEdgeLength" number_of_elements="1" default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e300"/>
        <Documentation>Target tet edge length of the shell's tet mesh in model units (0 = automatic).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InteriorSeeds" label="Interior Seeds" command="SetInteriorSeeds" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Seed columns of interior points across the shell before the tet mesh is made, so that no tet spans the shell where the input triangles are larger than its thickness.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseInputPolycubeMap" label="Use Input Polycube Map" command="SetUseInputPolycubeMap" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use the polycube map the input carries (PolycubeCoordinates, ChartLabel, PolycubeLatticeSpacing, PolycubeValid = 1, as Polycube Map or Hex Shell Shape Source give) instead of computing one.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumVolumeError" label="Maximum Volume Error" command="SetMaximumVolumeError" number_of_elements="1" default_values="0.015" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>With the automatic quad size: the largest relative difference between the hexes' volume and the shell's; a lattice too coarse for the thickness is refined (up to three times) until the volume is within it. 0 = never refine. Default: 0.015.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SqueezedAreaWeight" label="Squeezed Area Weight" command="SetSqueezedAreaWeight" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>On a polycube map that squeezes thin parts, how strongly the distortion reduction evens the areas out first, so that those parts get quads of the size of the rest. 0 = off. Default: 0.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PolycubeMaximumWorkPerTriangle" label="Polycube Maximum Work Per Triangle" command="SetPolycubeMaximumWorkPerTriangle" number_of_elements="1" default_values="6000" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Work budget of step 5's labeling search, in units per triangle (the same on every run). Where it is spent without a valid map, Automatic falls back to split quads and says so. 0 = no limit. Default: 6000.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="QuadMethod" label="Quad Method" command="SetQuadMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Polycube Only"/>
          <Entry value="2" text="Triangle Split"/>
        </EnumerationDomain>
        <Documentation>Automatic: the polycube lattice (regular vertices), or split triangles with a warning where no valid map or lattice exists. Polycube Only: the lattice or an error. Triangle Split: always quads from paired and split input triangles (conforming, but irregular vertices).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Threads of the run (0 = all cores). Lower it on a machine that others share; the result is the same for any number.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GatherOutput" label="Gather Output" command="SetGatherOutput" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Under MPI ranks (pvbatch, pvserver): on, the whole hex mesh on rank 0 and nothing on the others; off, each rank holds its share of the hex columns. No effect on one process. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="QuadSurface" label="Quad Surface" command="SetQuadSurface" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Input"/>
          <Entry value="1" text="Second"/>
        </EnumerationDomain>
        <Documentation>The boundary that carries the quads; the sweep starts there and runs to the other. Input: the input surface. Second: the other boundary (the offset or the Second Surface), e.g. a sphere around the model, swept inward. Default: Input.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Domain" label="Domain" command="SetDomain" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Polycube"/>
          <Entry value="1" text="Sphere"/>
          <Entry value="2" text="Cylinder"/>
        </EnumerationDomain>
        <Documentation>The parametric domain of the quad-carrying boundary. Polycube: the polycube lattice (any genus). Sphere: a cube-sphere of quads on a bijective sphere map. Cylinder: a capped cylinder along the long axis, grid on the side, O-grids on the caps. Sphere and Cylinder: genus 0, sized by Target Edge Length. Default: Polycube.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
