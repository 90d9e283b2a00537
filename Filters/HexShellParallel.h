// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The filters under several processes (ParaView's pvbatch or pvserver on MPI ranks, or any
 * VTK program that sets a global vtkMultiProcessController): the input gathered to every
 * process, and the share of a hex mesh that one piece of the output takes. Only
 * vtkMultiProcessController is used (VTK::ParallelCore, present in every VTK build), never MPI
 * itself: without a global controller, or with one of a single process, every function here
 * hands its input back unchanged.
 *
 * gatherSurface is collective: every process of the global controller must call it, in the
 * same order, as ParaView's parallel pipeline does (every rank runs RequestData). A VTK program
 * that runs the filter on one rank only while the controller has several would wait forever.
 */
#ifndef HexShellParallel_h
#define HexShellParallel_h

#include "vtkSmartPointer.h"

class vtkInformationVector;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace hexshell
{

/// The processes of the global controller (1 where there is none).
int numberOfProcesses();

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
