// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The filters under several processes (ParaView's pvbatch or pvserver on MPI ranks, or any
 * VTK program that sets a global vtkMultiProcessController): the input gathered to every
 * process (the one-step mesher) or to process 0 (the step filters), and the share of a hex mesh
 * that one piece of the output takes. Only vtkMultiProcessController is used (VTK::ParallelCore,
 * present in every VTK build), never MPI itself: without a global controller, or with one of a
 * single process, every function here hands its input back unchanged.
 *
 * gatherSurface and ProcessZeroInputs are collective: every process of the global controller
 * must call them, in the same order, as ParaView's parallel pipeline does (every rank runs
 * RequestData). A VTK program that runs a filter on one rank only while the controller has
 * several would wait forever.
 */
#ifndef HexShellParallel_h
#define HexShellParallel_h

#include "vtkInformationVector.h" // for vtkSmartPointer<vtkInformationVector>
#include "vtkSmartPointer.h"

#include <vector> // for std::vector

class vtkPolyData;
class vtkUnstructuredGrid;

namespace hexshell
{

/**
 * The whole surface on every process, from each process's piece (`piece` may be null or
 * empty). The pieces are joined in process order (their points are not merged here: the
 * filters' input preparation merges coincident points). Ghost cells (vtkGhostType) are left
 * out; a surface that every process holds whole (a replicated source) is taken once; where
 * every non-empty piece carries global cell ids (vtkDataSetAttributes::GetGlobalIds), the
 * triangles are put back in the order of those ids and a cell held by two processes is taken
 * once, so that a surface spread by a redistribution filter is the surface one process reads.
 * With one process: `piece` itself.
 */
vtkSmartPointer<vtkPolyData> gatherSurface(vtkPolyData* piece);

/**
 * The inputs of a step filter under several processes: each connection's data of every port
 * gathered to process 0 and joined as gatherSurface joins surfaces (unstructured grids appended,
 * coincident points merged; a piece that one process holds alone is taken as it is). Process 0
 * then runs the filter on vectors() and holds the whole output; every other process holds an
 * empty output (idleProcess). Collective: every process constructs it. With one process (or no
 * controller) vectors() is the filter's own inputVector and idleProcess() is false.
 */
class ProcessZeroInputs
{
public:
  ProcessZeroInputs(vtkInformationVector** inputs, int ports);
  /// The input vectors to run the filter on.
  vtkInformationVector** vectors();
  /// True on a process other than 0 under several: its outputs are emptied, it runs nothing.
  bool idleProcess(vtkInformationVector* outputs);

private:
  vtkInformationVector** Original;
  std::vector<vtkSmartPointer<vtkInformationVector>> Gathered;
  std::vector<vtkInformationVector*> Pointers;
  bool Idle = false;
};

/// While one lives, the functions above act on this thread as with one process: the one-step
/// mesher runs the step filters inside on a surface that every process already holds.
class SingleProcessScope
{
public:
  SingleProcessScope();
  ~SingleProcessScope();
  SingleProcessScope(const SingleProcessScope&) = delete;
  SingleProcessScope& operator=(const SingleProcessScope&) = delete;
};

/// The piece of the output that the pipeline asks for (UPDATE_PIECE_NUMBER and
/// UPDATE_NUMBER_OF_PIECES of output port 0; 0 of 1 where they are not set).
void requestedPiece(vtkInformationVector* outputs, int& piece, int& pieces);

/**
 * Into `out`: the hexes of `whole` whose `QuadId` (cell data) lies in piece `piece`'s share of
 * the quads, [Q piece / pieces, Q (piece + 1) / pieces) for the Q quads (max QuadId + 1): whole
 * columns, every layer of a quad in the same piece. The hexes keep their order, the points are
 * renumbered in the order of first use, and the point, cell and field data are copied (the
 * field data describe the whole mesh). With pieces <= 1: a shallow copy of `whole`.
 */
void extractColumns(vtkUnstructuredGrid* whole, int piece, int pieces, vtkUnstructuredGrid* out);

}

#endif
