<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HexShellMesh" class="vtkHexShellMesher" label="Hex Shell Mesh">
      <Documentation short_help="The whole hex shell pipeline in one step: closed surface in, layered all-hex shell out.">
        Runs Offset Shell, Shell Tet Mesh, Shell Harmonic Field, Polycube Map, Polycube Quad
        Mesh and Shell Hex Sweep on a closed triangle surface M0 (Han, Xia and He 2011).
        Output: VTK_HEXAHEDRON only, cell data Layer and QuadId, point data HarmonicField,
        field data of the quality summary (ScaledJacobian/Condition/Oddy Min/Mean/Max,
        InvertedHexes), the time of each step (TimeOffsetShell ... TimeShellHexSweep,
        TimeTotal, seconds) and Thickness, NumberOfLayers, Genus, NumberOfTetPoints,
        NumberOfTets, HexesPerLayer, QuadMeshMethod. An error of any step is reported with the
        step named. A surface with no valid polycube map is meshed from split triangles
        (Quad Method), with a warning.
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
      <DoubleVectorProperty name="Thickness" label="Thickness" command="SetThickness" number_of_elements="1" default_values="0.0">
        <Documentation>Signed shell thickness in model units: positive grows outward, negative inward; 0 = 1% of the bounding-box diagonal, outward.</Documentation>
      </DoubleVectorProperty>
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
        <Documentation>Seed columns of interior points across the shell before the tet mesh is made (Shell Tet Mesh's Interior Seeds): without them, where M0's triangles are larger than the shell's thickness the tets span the shell.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseInputPolycubeMap" label="Use Input Polycube Map" command="SetUseInputPolycubeMap" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use the polycube map that the input carries (PolycubeCoordinates, ChartLabel, PolycubeLatticeSpacing, PolycubeValid = 1, e.g. the exact maps of Hex Shell Shape Source) instead of computing one.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumVolumeError" label="Maximum Volume Error" command="SetMaximumVolumeError" number_of_elements="1" default_values="0.015" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>With the automatic quad size: the largest relative difference between the hexes' volume and the shell's. The quads' flat-ish faces are chords of the curved boundaries; a lattice too coarse for the thickness is refined (up to three times) until the volume is within this tolerance. 0 = never refine.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SqueezedAreaWeight" label="Squeezed Area Weight" command="SetSqueezedAreaWeight" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>The polycube step's Squeezed Area Weight (PolycubeMap's default is 0.1): on a single-cube map that squeezes fins or limbs, how strongly the areas are evened out first. The shell needs those parts covered by quads of the size of the rest, or the hexes miss their volume (blub +1%: -19.8% without it, -1.4% at 0.5). 0 = off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="QuadMethod" label="Quad Method" command="SetQuadMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Polycube Only"/>
          <Entry value="2" text="Triangle Split"/>
        </EnumerationDomain>
        <Documentation>Where the quads come from. Automatic: the polycube lattice (the method: every vertex regular except at polycube corners), and where the polycube step finds no valid map (the skull), a warning and Polycube Quad Mesh's Triangle Split quads instead: the input's triangles paired into quads where a pair makes a good one, the others split in three, smoothed on the input. Their hexes are conforming like the lattice's, but about one vertex in eight is irregular on scanned models and the quality follows the input's triangles (skull +1%: mean scaled Jacobian 0.82; forced on the bunny 0.876, where the lattice gives 0.952). Polycube Only: fail at the polycube step instead. Triangle Split: the split quads on any surface (the polycube step is skipped). The field QuadMeshMethod says which was used (0 lattice, 1 split).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
