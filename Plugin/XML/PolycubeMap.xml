<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeMap" class="vtkPolycubeMap" label="Polycube Map">
      <Documentation short_help="Maps a closed triangle surface onto a polycube.">
        Labels every triangle of a closed surface M0 with one of the six axis directions
        (+X, -X, +Y, -Y, +Z, -Z), groups them into charts, and places every vertex on a
        polycube P0: each chart in one axis-aligned plane on the lattice u Z, no triangle of P0
        flipped, so that the map M0 to P0 is a bijection. The surface is first deformed toward
        the axes (a few Poisson steps), labeled by the nearest axis with a compactness term
        (never opposite labels side by side), and the labeling repaired (small charts merged,
        corners of more than three charts split). Output 0: M0 with point data
        PolycubeCoordinates, cell data ChartLabel (0..5 = +X,-X,+Y,-Y,+Z,-Z) and ChartId,
        field data PolycubeLatticeSpacing, PolycubeValid, NumberOfCharts, NumberOfCorners,
        FlippedTriangles and the angle and area distortion (mean and max). Output 1: P0.
        Where no valid polycube results, a warning names the invalid charts and why, and
        PolycubeValid is 0.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" optional="1"/>
        <Documentation>A closed, manifold, consistently oriented triangle surface of any
        genus (an inward-facing one is reoriented). An optional cell array ChartLabel (int,
        0..5) is used as the labeling when Use Input Labels is on.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Compactness" label="Compactness" command="SetCompactness"
          number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Weight of the chart boundary length against the fidelity to the
        normals. Higher: fewer charts and corners; lower: a polycube closer to the
        shape.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumChartArea" label="Minimum Chart Area"
          command="SetMinimumChartArea" number_of_elements="1" default_values="0.002">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Charts below this fraction of the surface area are merged into a
        neighbour.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfDeformationIterations"
          label="Number Of Deformation Iterations" command="SetNumberOfDeformationIterations"
          number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Poisson steps that deform the surface toward the axes before
        labeling; 0 labels the input's own normals.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LatticeSpacing" label="Lattice Spacing"
          command="SetLatticeSpacing" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Lattice spacing u of the polycube in model units: every chart plane is
        a multiple of u. 0 = automatic (bounding-box diagonal / 40).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfRepairIterations"
          label="Maximum Number Of Repair Iterations"
          command="SetMaximumNumberOfRepairIterations" number_of_elements="1"
          default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Maximum number of rounds of labeling repairs.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRetries" label="Number Of Retries"
          command="SetNumberOfRetries" number_of_elements="1" default_values="3"
          panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Further automatic labelings, with other settings (stronger or weaker
        compactness, more deformation), tried when the first gives no valid polycube; the
        first valid one, else the one with the fewest problems, is kept.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CubeFallback" label="Cube Fallback"
          command="SetCubeFallback" number_of_elements="1" default_values="1"
          panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>For a genus-0 surface whose automatic labelings give no valid polycube:
        map it onto a single cube (six charts, eight corners), from the surface flowed to a
        sphere by conformalized mean-curvature flow. Always valid, but it follows the shape less
        closely (protrusions get few quads). Not used with a given labeling or at genus 1 or
        more.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDistortionIterations"
          label="Number Of Distortion Iterations" command="SetNumberOfDistortionIterations"
          number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="200"/>
        <Documentation>Newton steps lowering the distortion of a valid map without changing the
        polycube: chart-interior vertices move in their planes, vertices on polycube edges
        along the edges, corners stay, no triangle flips (a mostly conformal energy from the
        input surface). Kept only if no mean or worst angle or area distortion rises. 0 =
        off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SqueezedAreaWeight" label="Squeezed Area Weight"
          command="SetSqueezedAreaWeight" number_of_elements="1" default_values="0.1"
          panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>On a map that squeezes parts of the surface (mean area distortion above
        100: the single cube of a model with fins or limbs, which then get few, large quads),
        the distortion reduction evens out the areas first, with this weight of the area term,
        and keeps the result where the mean area distortion falls at least tenfold with no
        angle distortion above 30. Larger covers the squeezed parts better, smaller keeps the
        quads squarer (blub: area / angle distortion mean 2.38 / 1.22 at 0.1, 1.50 / 1.38 at
        0.5). HexShellMesh uses 0.5. 0 = treat it as any other map.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseInputLabels" label="Use Input Labels"
          command="SetUseInputLabels" number_of_elements="1" default_values="1"
          panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use a ChartLabel cell array of the input as the labeling instead of
        computing one.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Labeling">
        <Property name="Compactness"/>
        <Property name="MinimumChartArea"/>
        <Property name="NumberOfDeformationIterations"/>
        <Property name="MaximumNumberOfRepairIterations"/>
        <Property name="NumberOfRetries"/>
        <Property name="CubeFallback"/>
        <Property name="UseInputLabels"/>
      </PropertyGroup>
      <PropertyGroup label="Distortion">
        <Property name="NumberOfDistortionIterations"/>
        <Property name="SqueezedAreaWeight"/>
      </PropertyGroup>
      <PropertyGroup label="Lattice">
        <Property name="LatticeSpacing"/>
      </PropertyGroup>
      <OutputPort name="Surface" index="0">
        <Documentation>M0 with PolycubeCoordinates, ChartLabel, ChartId.</Documentation>
      </OutputPort>
      <OutputPort name="Polycube" index="1">
        <Documentation>P0: M0's triangles at their polycube positions.</Documentation>
      </OutputPort>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
