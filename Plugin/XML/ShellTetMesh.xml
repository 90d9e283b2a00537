<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellTetMesh" class="vtkShellTetMesher" label="Shell Tet Mesh">
      <Documentation short_help="Fills the shell between two nested surfaces with tetrahedra (TetGen)."
          long_help="Tetrahedral mesh of the shell between M0 and M1 (step 2 of Han, Xia and He 2011).">
        Builds the tetrahedral mesh of a shell, the region between the two boundaries M0 and
        M1 of the output of Offset Shell, with TetGen. Only the shell is meshed: the cavity
        inside the inner surface and the outside of the outer one are removed, for any genus
        and for thin or non-convex shells. The output holds tetrahedra only, each of positive
        volume; with Preserve Boundary on, point i of the output is point i of the input and
        the boundary triangles are exactly the input triangles. Point data ShellBoundary
        (0 on M0, 1 on M1, -1 inside); field data MinimumDihedralAngle (degrees),
        MaximumRadiusEdgeRatio, TargetEdgeLength, EstimatedThickness, InteriorSeedsUsed,
        SteinerPointsAdded, SpanningTetsSplit, CrossingFacesSplit, RidgeFacesSplit (interior
        faces with three vertices on M1, split so that no integral curve ends short of M1).
        With Interior Seeds on,
        layers of seed points across the shell let
        every integral curve cross several tets even where the boundary triangles are larger
        than the thickness. No tet has its four vertices on one boundary (such a tet would
        stop the integral curves of the harmonic field): each is split, with its neighbour, at
        the centroid of a face they share. Each tet made of a triangle of M0 and a vertex of M1
        is split at its centroid, so that the integral curve from any point inside a triangle
        of M0 crosses at least three tets. Where the curve from a vertex of M0 could leave its
        first tet into a tet on M1 (the M0 vertex faces an edge of M1 within 30 degrees of its
        normal), the face of that vertex and that edge is split at its centroid.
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
          Target tet edge length in model units: the largest tet volume allowed is that of a
          regular tet with this edge, and the interior seeds are spaced about this far apart.
          0 = automatic: three layers of seeds across the local thickness, seed columns about
          a third of the local thickness apart, and a volume bound of edge = the estimated thickness
          (a third of it without Interior Seeds).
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
          Seed columns of interior points across the shell before TetGen meshes it: from each
          vertex of M0 along its normal to M1, the points at k/n, k = 1..n-1 (n = 3 when Target
          Edge Length is automatic, else max(3, round(length / Target Edge Length))), slightly
          jittered; vertices closer than 0.35 times the local thickness to one already seeded get
          none. With Preserve Boundary on, TetGen may not split a boundary triangle, so where
          the triangles are larger than the thickness only these seeds put vertices inside the
          shell; without them the tets span the shell. If TetGen fails with the seeds, the
          shell is meshed without them (with a warning). Off: TetGen's quality mesh alone.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Mesh Quality">
        <Property name="TargetEdgeLength"/>
        <Property name="RadiusEdgeRatio"/>
        <Property name="PreserveBoundary"/>
        <Property name="InteriorSeeds"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
