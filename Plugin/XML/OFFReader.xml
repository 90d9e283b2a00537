<!-- SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkOFFReader" label="OFF Reader">
      <Documentation short_help="Reads Object File Format (.off) polygon meshes.">
        Reads the Object File Format of Geomview and of most geometry-processing datasets:
        the header OFF (COFF, NOFF, CNOFF, STOFF accepted, per-vertex extras skipped), the
        counts, the vertex coordinates and one line per face with zero-based indices. Gives
        a polygonal dataset with no arrays. A malformed file gives an error naming the line.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
          number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>Path of the .off file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format (HexShell)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
