<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellHarmonicField" class="vtkShellHarmonicField" label="Shell Harmonic Field">
      <Documentation short_help="Step 3: harmonic field f of the shell: f = 0 on M0, f = 1 on M1, Laplace inside."
          long_help="Step 3: solves Laplace's equation on the shell's tet mesh with f = 0 on M0 and f = 1 on M1, and gives f with its gradient.">
        Step 3: solves Laplace's equation (P1 finite elements) on the tet mesh with f = 0 on M0
        and f = 1 on M1. Output: the mesh with point data HarmonicField, point and cell data
        HarmonicGradient, and field data SolverName, SolverIterations, SolverResidual,
        VerticesOutsideRange, InteriorExtrema and ClippedCouplings.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>
          A tet mesh of the shell (only tetrahedra), e.g. Shell Tet Mesh's output, with point
          data ShellBoundary: 0 on M0 (f = 0), 1 on M1 (f = 1), -1 inside. Both 0 and 1 must
          occur.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Tolerance" label="Tolerance" command="SetTolerance"
          number_of_elements="1" default_values="1e-08" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-16" max="1"/>
        <Documentation>
          Relative residual ||b - A x|| / ||b|| at which the iterative solvers stop, in
          [1e-16, 1]; default 1e-8. Smaller costs more iterations; the direct solvers ignore it.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Solver" label="Solver" command="SetSolver"
          number_of_elements="1" default_values="4" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="4" text="Conjugate Gradient (symmetric Gauss-Seidel)"/>
          <Entry value="0" text="Conjugate Gradient (Jacobi, threaded)"/>
          <Entry value="1" text="Conjugate Gradient (Incomplete Cholesky)"/>
          <Entry value="2" text="Simplicial LDLT (direct)"/>
          <Entry value="3" text="CHOLMOD (direct)"/>
        </EnumerationDomain>
        <Documentation>
          The linear solver; default Conjugate Gradient preconditioned by symmetric
          Gauss-Seidel (no factor memory, the fastest, also on busy cores). The others are for
          comparison; CHOLMOD only where the build found SuiteSparse.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WarmStart" label="Warm Start" command="SetWarmStart"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Start the iterative solvers from f0 = d0 / (d0 + d1), d0 and d1 the edge counts to
          M0 and M1, instead of from 0. Default off: it saves about as much as it costs.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EnforceMaximumPrinciple" label="Enforce Maximum Principle"
          command="SetEnforceMaximumPrinciple" number_of_elements="1" default_values="1"
          panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep f within [0, 1] with no interior extremum: where the P1 solution breaks the
          maximum principle (obtuse dihedral angles), drop the positive couplings around those
          vertices and solve again (field data ClippedCouplings). Default on; other meshes get
          the exact P1 solution.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Solver">
        <Property name="Tolerance"/>
        <Property name="Solver"/>
        <Property name="WarmStart"/>
        <Property name="EnforceMaximumPrinciple"/>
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
