<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeQuadMesh" class="vtkPolycubeQuadMesher" label="Polycube Quad Mesh">
      <Documentation short_help="Regular quad mesh of a surface from its polycube map.">
        Step 6: the quad mesh that the sweep extrudes: the polycube's lattice squares mapped back to the surface (every vertex regular but at polycube corners), smoothed and untangled on it; or, with Triangle Split, quads from the surface's own triangles. Output: quads with PolycubeCoordinates, SurfaceCellId, ChartLabel and field data LatticeSpacing.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A closed triangle surface with its polycube map, as Polycube Map gives it: point data
          PolycubeCoordinates, cell data ChartLabel, field data PolycubeLatticeSpacing and
          PolycubeValid (must be 1). Triangle Split needs only the closed surface.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" label="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Polycube Lattice"/>
          <Entry value="1" text="Triangle Split"/>
        </EnumerationDomain>
        <Documentation>
          Polycube Lattice (default): the lattice of the input's polycube map, regular except at
          corners. Triangle Split: quads split from the triangles (paired where two make a good
          quad), for a surface without a valid polycube map; not all vertices regular, ChartLabel
          -1, no PolycubeCoordinates.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" label="Target Edge Length" command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Wanted quad edge length in model units; the lattice spacing is u / k with
          k = max(1, round(u / Target Edge Length)). 0 (default): automatic, about as many quad
          vertices as input points. Triangle Split: k = max(1, round(half the mean edge / Target
          Edge Length)), 0: k = 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations" command="SetSmoothingIterations" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Sweeps of the fold-free smoothing on the surface: each vertex moves toward its
          neighbours' centroid (along polycube edges on them), kept only if the worst quad around
          it does not get worse. Default 10; 0 keeps every vertex at the inverse map of its
          lattice point.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingTradeFloor" label="Smoothing Trade Floor" command="SetSmoothingTradeFloor" number_of_elements="1" default_values="0.7" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          A smoothing move may lower quads down to this scaled Jacobian (never below the worst)
          where it raises their summed quality and keeps their chord volume under the surface:
          a higher mean. 1: every move keeps the worst quad around it. Default 0.7.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FixCorners" label="Fix Corners" command="SetFixCorners" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep the polycube-corner vertices where the inverse map puts them during smoothing and
          untangling. Default off: they move like the others, which mends the squeezed corner
          quads of automatic maps.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Untangle" label="Untangle" command="SetUntangle" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Untangle the quads that the inverse map folds (runs only if a quad's scaled Jacobian is
          below 0.1 after the smoothing): nearby vertices minimise an untangling energy on the
          surface, then the smoothing runs again. Default on; off: the smoothing alone.
        </Documentation>
      </IntVectorProperty>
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
