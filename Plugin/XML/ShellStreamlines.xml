<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellStreamlines" class="vtkShellStreamTracer" label="Shell Streamlines">
      <Documentation short_help="Integral curves of the harmonic field's gradient, from M0 to M1.">
        Follows, from each seed, the curve of grad f through the tetrahedral shell mesh, where f
        is the harmonic field of Shell Harmonic Field (f = 0 on M0, f = 1 on M1): the sweep
        lines of the hex mesh. Point location walks across tet faces from the current tet.
        Integrator 0 follows the per-tet constant gradient exactly (the traditional method),
        1 is Euler and 2 RK4 on the gradient interpolated from the vertex gradients (the
        paper's method). A curve that leaves the mesh ends exactly on the boundary face it
        crosses. Output: one polyline per seed, point data HarmonicField, cell data SeedId and
        ReasonForTermination (1 reached M1, 2 reached M0, 3 left the mesh elsewhere or seed
        outside, 4 step limit, 5 stagnated). Seeds are traced in parallel; the output does
        not depend on the number of threads.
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
          The tetrahedral shell mesh with point data HarmonicField and HarmonicGradient, cell
          data HarmonicGradient and point data ShellBoundary (the output of Shell Harmonic
          Field).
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
          Optional seed points (the points of any dataset). Without it the seeds are the
          vertices of M0 (ShellBoundary 0). Seeds outside the mesh give curves of one point
          with ReasonForTermination 3.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Integrator" label="Integrator" command="SetIntegrator" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Constant per tet"/>
          <Entry value="1" text="Euler (interpolated)"/>
          <Entry value="2" text="RK4 (interpolated)"/>
        </EnumerationDomain>
        <Documentation>
          0: the gradient constant in each tet (traditional; exact path tet by tet). 1: Euler
          on barycentric-interpolated vertex gradients (the paper's Algorithm 3). 2: RK4 on the
          same.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepLength" label="Step Length" command="SetStepLength" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.001" max="10"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Integrator" value="0" inverse="1"/>
        </Hints>
        <Documentation>
          Step length of Integrators 1 and 2 as a fraction of the mean edge length of the tet
          the step starts in. Unused by Integrator 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps" label="Maximum Number Of Steps" command="SetMaximumNumberOfSteps" number_of_elements="1" default_values="2000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000000"/>
        <Documentation>Steps (Integrator 0: tet crossings) after which a curve stops with reason 4.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Integration">
        <Property name="Integrator"/>
        <Property name="StepLength"/>
      </PropertyGroup>
      <PropertyGroup label="Termination">
        <Property name="MaximumNumberOfSteps"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
