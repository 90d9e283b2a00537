<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeQuadMesh" class="vtkPolycubeQuadMesher" label="Polycube Quad Mesh">
      <Documentation short_help="Regular quad mesh of a surface from its polycube map.">
        Builds the all-quad mesh of a closed surface M0 that the hex sweep extrudes: the
        squares of the lattice of spacing s on the axis-aligned faces of the polycube P0,
        their corners mapped back to M0 through the inverse of the polycube map (the same
        barycentric combination of M0's triangle corners). Every vertex has four quads except
        at the polycube's corners. Lattice points are identified through P0's chart
        adjacency, never by coordinates alone. Output: VTK_QUAD cells on M0, oriented like M0,
        with point data PolycubeCoordinates (the lattice point on P0) and SurfaceCellId (the
        input triangle holding the vertex), cell data ChartLabel
        (0..5 = +X, -X, +Y, -Y, +Z, -Z) and field data LatticeSpacing (s = u / k),
        LatticeSubdivisions (k), NumberOfCorners and IrregularVertices. Optional fold-free
        smoothing on M0 (Smoothing Iterations) evens out the quads where the map is uneven,
        and the untangling (Untangle) unfolds quads where it squeezes. The input is refused
        if PolycubeValid is not 1, if an array is missing, if it has cells other than
        triangles, or if a chart is not planar or not on the lattice. Method Triangle Split
        is the fallback for a surface without a valid polycube map: three quads per triangle
        of any closed surface (valid for the sweep, but not regular).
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
          A closed triangle surface with its polycube map, as Polycube Map gives it (or Hex
          Shell Shape Source with Generate Polycube Map on): point data PolycubeCoordinates (3
          doubles), cell data ChartLabel (int 0..5), field data PolycubeLatticeSpacing
          (double u) and PolycubeValid (int, must be 1).
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" label="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Polycube Lattice"/>
          <Entry value="1" text="Triangle Split"/>
        </EnumerationDomain>
        <Documentation>
          Polycube Lattice (the method; needs Polycube Map's output): the lattice squares of
          P0 mapped to M0, every vertex regular except at polycube corners. Triangle Split
          (any closed triangle surface, no map needed; the fallback where Polycube Map finds
          no valid map): triangles are paired across shared edges into quads where the quad is
          good (worst corner scaled Jacobian at least 0.5, the two triangles at most 30 degrees
          apart), each pair split into 2k x 2k quads and every other triangle into three (its
          corner, the midpoints of its two edges there and its centroid), each k x k; then
          smoothed and untangled on M0. Not every vertex is regular: a vertex of the input has
          as many quads as pairs and unpaired triangles around it, a centroid three. No
          PolycubeCoordinates; ChartLabel = -1; field data PairedTriangles.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" label="Target Edge Length" command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Wanted quad edge length on the polycube, in model units. The lattice spacing is
          u / k with k = max(1, round(u / Target Edge Length)). 0 = automatic: the target is
          sqrt(area of P0 / number of points of M0), so that the quad mesh has about as many
          vertices as the input. Triangle Split: k = max(1, round(0.5 e / Target Edge Length)),
          e the mean edge length of M0 (0 = automatic: k = 1).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations" command="SetSmoothingIterations" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Sweeps of the fold-free smoothing of the quad vertices on the surface: each vertex
          moves toward the centroid of its neighbours, projected back onto M0 (vertices on
          polycube edges only along the edge; corners too unless Fix Corners), or else to the
          minimiser of the untangler's corner energy in its tangent plane, and a move is kept
          only if it raises the smallest scaled Jacobian of the quads around it (or keeps it
          and raises their sum) without lowering the smallest Verdict scaled Jacobian there. 0 = none: every vertex is exactly the inverse polycube map of its lattice
          point.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FixCorners" label="Fix Corners" command="SetFixCorners" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep the polycube-corner vertices where the inverse map puts them during smoothing
          and untangling.
          Off, they move like the others, under the same rule (never lower the smallest scaled
          Jacobian around the vertex), which mends the squeezed corner quads of automatic maps.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Untangle" label="Untangle" command="SetUntangle" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Untangle the quads that the inverse polycube map folds where the map squeezes: runs
          only if a quad is folded or nearly so after the smoothing (scaled Jacobian below 0.1). Vertices near the folds minimise an
          untangling and shape energy of their quad corners in their tangent plane and are
          projected back onto M0 (vertices on polycube edges may leave the edge; corners move
          unless Fix Corners); then the smoothing runs again. Off: only the smoothing.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
