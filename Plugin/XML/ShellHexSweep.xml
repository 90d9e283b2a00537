<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellHexSweep" class="vtkShellHexSweep" label="Shell Hex Sweep">
      <Documentation short_help="Sweep a quad mesh of M0 along the harmonic field's integral curves into layered hexes.">
        Step 7: every vertex of a quad mesh of M0 follows the integral curve of grad f, and the hex vertices are the points where f = k / L, so every layer has the quads' tessellation. Output: hexes with cell data Layer and QuadId, point data HarmonicField, field data of hex quality and of the untangling.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        
        <Documentation>The shell's tet mesh with point data HarmonicField and HarmonicGradient (the output of Shell Harmonic Field); ShellBoundary and the cell gradient are used when present.</Documentation>
      </InputProperty>
      <InputProperty name="QuadMesh" label="Quad Mesh" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>An all-quad mesh of M0 (the output of Polycube Quad Mesh, or any quad mesh of the same surface). Its vertices are projected onto M0; one farther than Maximum Distance is an error.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfLayers" label="Number Of Layers" command="SetNumberOfLayers" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Number of hex layers L (at least 1). Default 3.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LayerSpacing" label="Layer Spacing" command="SetLayerSpacing" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Graded"/>
        </EnumerationDomain>
        <Documentation>Uniform: t_k = k / L. Graded: the first L-1 layers have f-thickness First Layer Thickness x Growth Ratio^k, the last layer the rest. Default Uniform.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FirstLayerThickness" label="First Layer Thickness" command="SetFirstLayerThickness" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="1e-6" max="0.999999"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="LayerSpacing" value="1"/>
        </Hints>
        <Documentation>Graded spacing: f-thickness of the layer on M0, a fraction of f's range. Default 0.1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrowthRatio" label="Growth Ratio" command="SetGrowthRatio" number_of_elements="1" default_values="1.2">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="LayerSpacing" value="1"/>
        </Hints>
        <Documentation>Graded spacing: ratio of consecutive layers' f-thickness. Default 1.2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumDistance" label="Maximum Distance" command="SetMaximumDistance" number_of_elements="1" default_values="1e-3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Largest distance of a quad-mesh vertex from M0, as a fraction of the tet mesh's bounding-box diagonal. Default 1e-3; raise it only if the quad mesh is meant to lie off M0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Integrator" label="Integrator" command="SetIntegrator" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="ConstantPerTet"/>
          <Entry value="1" text="Euler"/>
          <Entry value="2" text="RK4"/>
        </EnumerationDomain>
        <Documentation>Integrator of the curves: the gradient constant per tet, or Euler / RK4 on the interpolated vertex gradients. Default RK4.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepLength" label="Step Length" command="SetStepLength" number_of_elements="1" default_values="0.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-3" max="1"/>
        <Documentation>Step of Euler / RK4 as a fraction of the local mean edge length; unused by ConstantPerTet. Default 0.2. Lower it if curves fail to reach M1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps" label="Maximum Number Of Steps" command="SetMaximumNumberOfSteps" number_of_elements="1" default_values="2000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10000000"/>
        <Documentation>Steps after which a curve is abandoned (an error). Default 2000; raise it for very fine tet meshes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Untangle" label="Untangle" command="SetUntangle" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Move the vertices of hexes whose scaled Jacobian is below 0.6 (those on M0 and M1 slide on their surface) so that the worst hex rises and never falls. UntangledVertices counts the moved vertices, InvertedHexesBeforeUntangling the inverted hexes of the raw sweep. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MeanQualityTarget" label="Mean Quality Target" command="SetMeanQualityTarget" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>With Untangle on, smooth the hexes whose scaled Jacobian is below this for a higher mean (the worst never falls; moved vertices leave their curves). 0 = off, the paper's sweep. Default 0; 0.9 in HexShellMesh.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="QuadSurface" label="Quad Surface" command="SetQuadSurface" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="M0"/>
          <Entry value="1" text="M1"/>
        </EnumerationDomain>
        <Documentation>The boundary the quad mesh lies on and the sweep starts from: M0 (f = 0, up the field) or M1 (f = 1, down the field, e.g. quads on an outer surface swept inward). Layer counts from M0 either way. Default: M0.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Layers">
        <Property name="NumberOfLayers"/>
        <Property name="LayerSpacing"/>
        <Property name="FirstLayerThickness"/>
        <Property name="GrowthRatio"/>
      </PropertyGroup>
      <PropertyGroup label="Tracing">
        <Property name="MaximumDistance"/>
        <Property name="Integrator"/>
        <Property name="StepLength"/>
        <Property name="MaximumNumberOfSteps"/>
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
