<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellTetMesh" class="vtkShellTetMesher" label="Shell Tet Mesh">
      <Documentation short_help="Fills the shell between two nested surfaces with tetrahedra (TetGen)."
          long_help="Tetrahedral mesh of the shell between M0 and M1 (step 2 of Han, Xia and He 2011).">
        Tetrahedral mesh of the shell between M0 and M1 (the output of Offset Shell), with
        TetGen; the cavity and the outside are removed. Point data ShellBoundary (0 on M0,
        1 on M1, -1 inside). Interior seeds and local splits let every integral curve of the
        harmonic field cross several tets, even where triangles are larger than the thickness.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1"/>
        <Documentation>
          Triangles of both shell boundaries with the integer cell array ShellBoundary
          (0 = M0, 1 = M1), e.g. the output of Offset Shell. The surfaces must be closed,
          disjoint and nested, and every point must be used by a triangle.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetEdgeLength" label="Target Edge Length"
          command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Target tet edge length in model units (default 0 = automatic, from the estimated
          shell thickness). Sets the largest tet volume and the seed spacing; set it for a
          finer or coarser mesh.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" label="Radius Edge Ratio"
          command="SetRadiusEdgeRatio" number_of_elements="1" default_values="1.5"
          panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.05" max="100"/>
        <Documentation>
          Largest radius-edge ratio (circumradius / shortest edge) of a tet, TetGen's -q
          bound. Smaller values give better-shaped tets and more of them.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveBoundary" label="Preserve Boundary"
          command="SetPreserveBoundary" number_of_elements="1" default_values="1"
          panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep the input triangles exactly (TetGen -Y): no Steiner point on M0 or M1, so the
          boundary of the tet mesh is the input triangulation and later steps can map the
          points of M0 into the mesh. Off lets TetGen split boundary triangles.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InteriorSeeds" label="Interior Seeds"
          command="SetInteriorSeeds" number_of_elements="1" default_values="1"
          panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add columns of seed points across the shell from M0's vertices (default on). Needed
          when Preserve Boundary is on and the triangles are larger than the thickness, else
          tets span the shell. If TetGen fails with them, the shell is meshed without.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Mesh Quality">
        <Property name="TargetEdgeLength"/>
        <Property name="RadiusEdgeRatio"/>
        <Property name="PreserveBoundary"/>
        <Property name="InteriorSeeds"/>
      </PropertyGroup>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Threads of the run (0 = all cores). Lower it on a machine that others share; the result is the same for any number.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
