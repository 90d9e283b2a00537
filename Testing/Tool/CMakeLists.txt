# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause

# Tests of the hexshell tool itself (Tool.*): exit codes, messages, output files. Each runs the
# tool once through RunTool.cmake in its own folder. A MODEL is looked up in Data/ first, then in
# HEXSHELL_MODELS_DIR; a test whose model is in neither (the shared bad models) is not added, and
# its Data/ twin runs in its place.
set(tool_dir "${CMAKE_CURRENT_BINARY_DIR}")
function (hexshell_tool_test name expect output regex)
  cmake_parse_arguments(arg "" "FILE_REGEX;MODEL" "ARGS" ${ARGN})
  set(args ${arg_ARGS})
  if (arg_MODEL)
    # Data/ first, then the shared models folder; a test whose model is in neither is not added.
    if (EXISTS "${PROJECT_SOURCE_DIR}/Data/${arg_MODEL}")
      list(PREPEND args "${PROJECT_SOURCE_DIR}/Data/${arg_MODEL}")
    elseif (EXISTS "${HEXSHELL_MODELS_DIR}/${arg_MODEL}")
      list(PREPEND args "${HEXSHELL_MODELS_DIR}/${arg_MODEL}")
    else ()
      return ()
    endif ()
  endif ()
  string(REPLACE ";" "|" args "${args}")
  add_test(NAME "Tool.${name}" COMMAND "${CMAKE_COMMAND}"
    "-DTOOL=$<TARGET_FILE:hexshell>" "-DARGS=${args}" "-DWORKDIR=${tool_dir}/${name}"
    "-DOUTPUT=${output}" "-DEXPECT=${expect}" "-DREGEX=${regex}" "-DFILE_REGEX=${arg_FILE_REGEX}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunTool.cmake")
  set_tests_properties("Tool.${name}" PROPERTIES TIMEOUT 300)
endfunction ()

# The main job: no arguments, the embedded default model, a default output file and the
# Table 1 row.
hexshell_tool_test(Default success hexshell_default.vtu "\\| default model.*\\| 1 \\|"
  FILE_REGEX "UnstructuredGrid")
# (The .inp / .msh / .exo writers are tested in Cxx.TestHexShellMeshWriter, their files in
# Gmsh and CalculiX below; a second run of the default model here
# would double the time of these tests.)
# Bad inputs: exit code != 0, a message that names the problem, no output file.
hexshell_tool_test(ZeroLayers failure out.vtu "zero layers" ARGS --layers 0 -o out.vtu)
hexshell_tool_test(NaNThickness failure out.vtu "not a finite number" ARGS --thickness nan -o out.vtu)
hexshell_tool_test(TooThick failure out.vtu "[Tt]hickness.*(large|thick|safe)" ARGS --thickness 60% -o out.vtu)
hexshell_tool_test(BadQuadMethod failure out.vtu "--quads 'lattice' is not auto, polycube or split"
  ARGS --quads lattice -o out.vtu)
# The default model from split triangles (every triangle of the torus pairs: a regular mesh).
hexshell_tool_test(SplitQuads success split.vtu "quads: split triangles.*\\| default model"
  FILE_REGEX "UnstructuredGrid" ARGS --quads split -o split.vtu)
hexshell_tool_test(BadOutputFormat failure out.txt "unknown output format" ARGS -o out.txt)
hexshell_tool_test(BadMshVersion failure out.msh "--msh-version .3.0. is not 4.1 or 2.2"
  ARGS --msh-version 3.0 -o out.msh)
hexshell_tool_test(MissingInput failure out.vtu "could not read|not found|cannot|does not exist"
  ARGS "${CMAKE_CURRENT_BINARY_DIR}/no-such-model.obj" -o out.vtu)
hexshell_tool_test(OpenSurface failure out.vtu "boundary|closed|hole"
  MODEL bad/stanford-bunny.obj ARGS -o out.vtu)
hexshell_tool_test(PinchedSurface failure out.vtu "manifold|pinched"
  MODEL bad/cow.obj ARGS -o out.vtu)
# The same two errors on the project's own bad models (Data/).
hexshell_tool_test(OpenSurfaceData failure out.vtu "2 holes \\(boundary loops"
  MODEL eight_open.off ARGS -o out.vtu)
hexshell_tool_test(PinchedSurfaceData failure out.vtu "pinched"
  MODEL pinched_tetrahedra.off ARGS -o out.vtu)

# The tool's FEA files in the programs that read them, through the system Python (Debian's
# python3-gmsh installs Gmsh's module for /usr/bin/python3 only): Gmsh reads the .msh 4.1 and 2.2
# of a generated sphere with the .inp's groups; CalculiX runs the README's example deck on its
# .inp. Each reports itself skipped (125) where gmsh or ccx is missing.
find_program(HEXSHELL_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if (HEXSHELL_SYSTEM_PYTHON3)
  add_test(NAME Tool.GmshReadBack COMMAND "${HEXSHELL_SYSTEM_PYTHON3}"
    "${CMAKE_CURRENT_SOURCE_DIR}/fea_read_back.py" gmsh "$<TARGET_FILE:hexshell>"
    "${tool_dir}/GmshReadBack")
  add_test(NAME Tool.CalculiXExampleDeck COMMAND "${HEXSHELL_SYSTEM_PYTHON3}"
    "${CMAKE_CURRENT_SOURCE_DIR}/fea_read_back.py" ccx "$<TARGET_FILE:hexshell>"
    "${tool_dir}/CalculiXExampleDeck" "${PROJECT_SOURCE_DIR}/docs/fea/shell_pressure.inp")
  set_tests_properties(Tool.GmshReadBack Tool.CalculiXExampleDeck PROPERTIES TIMEOUT 300
    SKIP_RETURN_CODE 125)
endif ()
# Bounded memory: a run whose estimate passes the limit is refused before the offset, with the
# estimate and a remedy, and writes nothing. HEXSHELL_MEMORY_LIMIT lowers the limit below what
# the default model needs; a tet edge of 1e-3 (about 5e9 tets) passes the default limit of any
# machine.
hexshell_tool_test(MemoryLimit failure out.vtu
  "tet mesh of this input's shell.*would need about [0-9]+ tets.*peak of [0-9.]+ [MG]B of memory.*more than the 1.05 MB allowed \\(HEXSHELL_MEMORY_LIMIT.*remesh the surface coarser.*nothing written"
  ARGS -o out.vtu)
set_tests_properties(Tool.MemoryLimit PROPERTIES ENVIRONMENT "HEXSHELL_MEMORY_LIMIT=1M")
hexshell_tool_test(TetEdgeTooSmall failure out.vtu
  "would need about [0-9]+ tets.*shell volume.*tet edge 0.001\\).*give a tet edge length \\(TargetEdgeLength of the tet mesh\\) of [0-9.e+-]+ or more.*nothing written"
  ARGS --tet-edge-length 0.001 -o out.vtu)
set_tests_properties(Tool.TetEdgeTooSmall PROPERTIES ENVIRONMENT "HEXSHELL_MEMORY_LIMIT=")
