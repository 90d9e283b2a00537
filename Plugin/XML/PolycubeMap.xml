<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeMap" class="vtkPolycubeMap" label="Polycube Map">
      <Documentation short_help="Maps a closed triangle surface onto a polycube.">
        Step 5: labels each triangle of a closed surface with an axis direction and maps the
        surface one to one onto a polycube on the lattice. Output 0: the surface with
        PolycubeCoordinates, ChartLabel, ChartId and field data PolycubeValid and the
        distortion. Output 1: the polycube. An invalid map gets a warning.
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
        <Documentation>On (default): a genus-0 surface whose automatic labelings give no valid
        polycube is mapped onto one cube, from the surface flowed to a sphere. Always valid but
        follows the shape less closely. Turn off to get the invalid map instead. Not used with
        input labels.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDistortionIterations"
          label="Number Of Distortion Iterations" command="SetNumberOfDistortionIterations"
          number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="200"/>
        <Documentation>Newton steps (default 30, 0 = off) lowering the distortion of a valid map
        without changing the polycube or flipping a triangle; kept only if no angle or area
        distortion rises. Lower it (or 0) to save time or to see the map before the
        reduction.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SqueezedAreaWeight" label="Squeezed Area Weight"
          command="SetSqueezedAreaWeight" number_of_elements="1" default_values="0.5"
          panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Area weight tried first on a map that squeezes parts of the surface
        (mean area distortion above 100). Larger covers thin parts with more even quads,
        smaller keeps them squarer. Default 0.5; 0 = treat it as any other map.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumWorkPerTriangle" label="Maximum Work Per Triangle"
          command="SetMaximumWorkPerTriangle" number_of_elements="1" default_values="6000"
          panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Work budget of the labeling search, in units per triangle (about one
        visit of a triangle each; at least 50,000 triangles counted). The same map on every
        run; where it is spent, PolycubeValid = 0 unless bijective. Default 6000; 0 = no
        limit.</Documentation>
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
        <Property name="MaximumWorkPerTriangle"/>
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
