<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShellHarmonicField" class="vtkShellHarmonicField" label="Shell Harmonic Field">
      <Documentation short_help="Harmonic field of a shell: f = 0 on M0, f = 1 on M1, Laplace inside."
          long_help="Solves Laplace's equation on a tetrahedral mesh of a shell with f = 0 on M0 and f = 1 on M1, and gives f with its gradient.">
        Solves Laplace's equation on a tetrahedral mesh of a shell with the Dirichlet
        conditions f = 0 on the points marked as M0 and f = 1 on the points marked as M1
        (Han, Xia and He 2011, section 3.3): the P1 finite-element stiffness matrix (the
        cotangent weights) is assembled with threads and the system of the interior points is
        solved. The field has no critical point inside the shell, so its integral curves run
        from M0 to M1 without meeting. Output: the input mesh with point data HarmonicField
        (double), point data HarmonicGradient (3 doubles, volume-weighted average of the
        adjacent tets' gradients), cell data HarmonicGradient (3 doubles, the exact per-tet
        gradient), and field data SolverName, SolverIterations, SolverResidual,
        VerticesOutsideRange (points with f outside [0, 1] by more than 1e-9) and
        InteriorExtrema (interior points above or below all their neighbours), ClippedCouplings (see Enforce Maximum Principle). Cells other
        than tetrahedra, a missing ShellBoundary array or a missing boundary value are errors.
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
          A tetrahedral mesh of the shell (only VTK_TETRA cells), typically ShellTetMesh's
          output, with the point array ShellBoundary (integers: 0 = M0, where f = 0; 1 = M1,
          where f = 1; -1 = interior). Both 0 and 1 must occur.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Tolerance" label="Tolerance" command="SetTolerance"
          number_of_elements="1" default_values="1e-08" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-16" max="1"/>
        <Documentation>
          Relative residual ||b - A x|| / ||b|| at which the iterative solvers stop, in
          [1e-16, 1]. Smaller values cost more iterations; the direct solvers ignore it.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Solver" label="Solver" command="SetSolver"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Conjugate Gradient (Jacobi, threaded)"/>
          <Entry value="1" text="Conjugate Gradient (Incomplete Cholesky)"/>
          <Entry value="2" text="Simplicial LDLT (direct)"/>
          <Entry value="3" text="CHOLMOD (direct)"/>
        </EnumerationDomain>
        <Documentation>
          The linear solver. Conjugate Gradient with the Jacobi preconditioner, threaded, is the fastest measured and needs no factor memory; the incomplete
          Cholesky variant and the two direct solvers (Eigen's SimplicialLDLT, SuiteSparse's
          CHOLMOD where the build has it) are there for comparison.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WarmStart" label="Warm Start" command="SetWarmStart"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Start the iterative solvers from f0 = d0 / (d0 + d1), with d0 and d1 the edge counts
          of the shortest paths to M0 and M1, instead of from 0. It saves few iterations for
          about their cost, so it is off by default.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EnforceMaximumPrinciple" label="Enforce Maximum Principle"
          command="SetEnforceMaximumPrinciple" number_of_elements="1" default_values="1"
          panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep f within [0, 1] with no interior extremum: across obtuse dihedral angles the P1
          Laplacian can break the maximum principle (seen on thin shells with one or two tets
          across). Where the solution does, the positive couplings around the offending
          vertices are dropped and the system is solved again (field data ClippedCouplings
          counts them); meshes without such vertices get the exact P1 solution.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Solver">
        <Property name="Tolerance"/>
        <Property name="Solver"/>
        <Property name="WarmStart"/>
        <Property name="EnforceMaximumPrinciple"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Hex Shell"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
