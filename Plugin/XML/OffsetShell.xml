<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="OffsetShell" class="vtkOffsetShell" label="Offset Shell">
      <Documentation long_help="Builds the two boundaries of a shell: a closed surface M0 and its exact offset M1 at a signed thickness."
                     short_help="Closed surface and its exact offset, the two boundaries of a shell.">
        Step 1: M1, the offset of a closed surface M0 at the signed thickness (negative: inside,
        positive: outside), from the exact signed distance to M0; closed, of M0's genus, disjoint
        from it, the thickness lowered locally where it cannot fit (Adaptive Thickness). Output:
        M0 then M1, cell data ShellBoundary, point data LocalThickness.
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
          Optional: a given M1 instead of the computed offset. It must be closed, manifold,
          of M0's genus, disjoint from M0 and nested with it. The thickness properties are then
          unused.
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
      <IntVectorProperty name="AdaptiveThickness" label="Adaptive Thickness"
          command="SetAdaptiveThickness" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Where the solid is thinner than 2|d| (inward) or parts are closer than 2|d|
          (outward), lower the thickness smoothly there only, never below Minimum Thickness
          Ratio x |d|. Off: exactly |d|, or an error naming the narrowest place. Default: on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumThicknessRatio" label="Minimum Thickness Ratio"
          command="SetMinimumThicknessRatio" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>
          The smallest local thickness Adaptive Thickness may use, as a fraction of |d|.
          Lower it for models with very thin parts. Default: 0.25.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ThicknessArray" label="Thickness Array"
          command="SetThicknessArray" number_of_elements="1" panel_visibility="advanced">
        <Documentation>
          Optional: the name of a point-data array of the input with a positive thickness per
          point in model units (the side is the sign of Thickness), for walls of varying
          thickness. Empty: the uniform thickness.
        </Documentation>
      </StringVectorProperty>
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
        <Property name="AdaptiveThickness"/>
        <Property name="MinimumThicknessRatio"/>
        <Property name="ThicknessArray"/>
      </PropertyGroup>
      <PropertyGroup label="Sampling">
        <Property name="SampleSpacing"/>
        <Property name="MaximumNumberOfVoxels"/>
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
