<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellStreamlines" class="vtkShellStreamTracer" label="Shell Streamlines">
      <Documentation short_help="Step 4: integral curves of the harmonic field's gradient, from M0 to M1.">
        Step 4: follows, from each seed, the curve of grad f (Shell Harmonic Field) through the
        tet mesh: the sweep lines of the hex mesh. Output: one polyline per seed, point data
        HarmonicField, cell data SeedId and ReasonForTermination (1 reached M1, 2 reached M0,
        3 left the mesh or seed outside, 4 step limit, 5 stagnated).
      </Documentation>
      <InputProperty name="Input" label="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>
          The tet mesh with HarmonicField, HarmonicGradient and ShellBoundary: the output of
          Shell Harmonic Field.
        </Documentation>
      </InputProperty>
      <InputProperty name="Seeds" label="Seeds" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>
          Optional seed points (the points of any dataset). Default: the vertices of M0. A
          seed outside the mesh gives a curve of one point with ReasonForTermination 3.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Integrator" label="Integrator" command="SetIntegrator" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Constant per tet"/>
          <Entry value="1" text="Euler (interpolated)"/>
          <Entry value="2" text="RK4 (interpolated)"/>
        </EnumerationDomain>
        <Documentation>
          RK4 (default) or Euler on the gradient interpolated from the vertex gradients (the
          paper's method), or the per-tet constant gradient followed exactly from face to face
          (the traditional method, which zig-zags).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepLength" label="Step Length" command="SetStepLength" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Integrator" value="0" inverse="1"/>
        </Hints>
        <Documentation>
          Euler / RK4 step as a fraction of the current tet's mean edge length, in [0.001, 1];
          default 0.2 (as in Shell Hex Sweep). Lower it where curves must follow a field that
          turns fast within a tet.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps" label="Maximum Number Of Steps" command="SetMaximumNumberOfSteps" number_of_elements="1" default_values="2000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000000"/>
        <Documentation>Steps (Constant per tet: tet crossings) after which a curve stops with reason 4; default 2000. Raise it for very fine meshes or small steps.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Integration">
        <Property name="Integrator"/>
        <Property name="StepLength"/>
      </PropertyGroup>
      <PropertyGroup label="Termination">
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
