<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="OffsetShell" class="vtkOffsetShell" label="Offset Shell">
      <Documentation long_help="Builds the two boundaries of a shell: a closed surface M0 and its exact offset M1 at a signed thickness."
                     short_help="Closed surface and its exact offset, the two boundaries of a shell.">
        Takes a closed, manifold, oriented triangle surface M0 and computes M1, the surface at
        distance |Thickness| from M0 inside (Thickness &lt; 0) or outside (Thickness &gt; 0)
        the solid. The exact signed distance to M0 is sampled on a grid in a narrow band
        around M0 (angle-weighted pseudo-normals give the sign), the iso-surface at the
        thickness is extracted with flying edges, each vertex is moved onto the exact offset by
        Newton steps, and short edges are collapsed without changing the topology. M1 must be
        closed, manifold, of M0's genus and disjoint from M0; otherwise the filter reports the
        problem and the largest safe thickness. An inward-facing M0 is reoriented.
        Output: one polydata with M0's triangles (first, as given) and M1's; cell data
        ShellBoundary (int: 0 = M0, 1 = M1); field data Thickness, SampleSpacing,
        OffsetDeviationMaximum and OffsetDeviationMean (fractions of |Thickness|).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          M0: a closed, manifold, consistently oriented triangle surface (polygons are
          triangulated, exactly equal points merged). No arrays are needed.
        </Documentation>
      </InputProperty>
      <InputProperty name="SecondSurface" label="Second Surface" command="SetInputConnection"
          port_index="1" null_on_empty="1">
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
        <Documentation>
          Optional: a given M1 instead of the computed offset (for example a sphere around a
          duck). It must be closed, manifold, of M0's genus, disjoint from M0 and nested with
          it. Thickness and Sample Spacing are then unused.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Thickness" label="Thickness" command="SetThickness"
          number_of_elements="1" default_values="1.0">
        <Documentation>
          Signed thickness of the shell in Thickness Units: negative grows the shell into the
          solid, positive outward. Zero is an error. Default: 1 (percent of the diagonal).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ThicknessUnits" label="Thickness Units" command="SetThicknessUnits"
          number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="PercentOfDiagonal"/>
          <Entry value="1" text="ModelUnits"/>
        </EnumerationDomain>
        <Documentation>
          Units of Thickness: percent of the input's bounding-box diagonal (the same relative
          shell on any model) or model units. Default: PercentOfDiagonal.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThicknessUsed" label="Thickness Used" command="GetThicknessUsed"
          information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Read only: the signed thickness of the last run in model units (0 before a run).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" label="Sample Spacing" command="SetSampleSpacing"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Spacing of the distance grid in model units; 0 = automatic (half the thickness,
          enlarged to respect Maximum Number Of Voxels). Default: 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumNumberOfVoxels" label="Maximum Number Of Voxels"
          command="SetMaximumNumberOfVoxels" number_of_elements="1" default_values="2e7"
          panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e4" max="1e9"/>
        <Documentation>
          Largest number of voxels of the distance grid (memory: about 13 bytes each). An
          automatic spacing is enlarged to respect it; an explicit spacing that exceeds it is
          an error. Default: 2e7.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Thickness">
        <Property name="Thickness"/>
        <Property name="ThicknessUnits"/>
        <Property name="ThicknessUsed"/>
      </PropertyGroup>
      <PropertyGroup label="Sampling">
        <Property name="SampleSpacing"/>
        <Property name="MaximumNumberOfVoxels"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
