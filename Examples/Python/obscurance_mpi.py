#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Obscurance (and saliency) on N MPI ranks, a piece per rank, from Python.

The Python twin of Examples/Cxx/ObscuranceMPI.cxx, and what a ParaView pvbatch script looks
like: every rank builds the same pipeline, asks for piece `rank` of `ranks` (the filters add
their halos upstream), and writes its piece of a .pvti.  With --saliency the [0, 1] scale is
the whole volume's maximum: an AllReduce(MAX) of the pieces' maxima, then the saliency alone
re-runs with it as ScaleMaximum.

    mpirun -np 4 python3 obscurance_mpi.py --input ct.vti --saliency --output out/ct.pvti

--check gathers the pieces on rank 0 and compares them with a serial run (exit status 1 when
they differ by more than --tolerance).
"""
import argparse
import sys

from mpi4py import MPI  # noqa: F401  initialises MPI; vtkMPIController.Initialize() expects it

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonExecutionModel import (
    vtkExtentTranslator,
    vtkStreamingDemandDrivenPipeline,
    vtkTrivialProducer,
)
from vtkmodules.vtkIOParallelXML import vtkXMLPImageDataWriter
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController
from vtkmodules.vtkParallelMPI import vtkMPIController

import obscurance_figures  # the input flags and reader of every example
import vtkobscurance

PIECE_TAG = 6102


def parse(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    # The obscurance program's input flags, read by the same vtkObscuranceVolumeReader
    # (.pvti and .vti: each rank reads only its extent and halo); none: the vessel phantom.
    obscurance_figures.add_input_arguments(parser)
    parser.add_argument("--size", type=int, default=64, help="phantom size N^3 (default 64)")
    parser.add_argument("--noise", type=int, default=0, help="phantom background noise 0..20")
    parser.add_argument("--directions", type=obscurance_figures.direction_count,
                        default=obscurance_figures.DEFAULT_DIRECTIONS,
                        help=obscurance_figures.directions_help())
    parser.add_argument("--max-distance", type=float, default=0.0,
                        help="dmax in world units (default: 64 x the smallest spacing)")
    parser.add_argument("--saliency", action="store_true", help="also compute the saliency")
    parser.add_argument("--output", help="write FILE.pvti (+ one FILE_<rank>.vti per rank)")
    parser.add_argument("--check", action="store_true", help="compare with a serial run")
    parser.add_argument("--tolerance", type=float, default=1e-6)
    return parser.parse_args(argv)


def build_pipeline(args):
    if not args.input:
        source = vtkobscurance.vtkImageVesselTreeSource()
        source.SetSize(args.size)
        source.SetBackgroundNoise(args.noise)
    else:
        source = obscurance_figures.make_reader(args)
    obscurance = vtkobscurance.vtkImageObscurance()
    obscurance.SetInputConnection(source.GetOutputPort())
    obscurance.SetNumberOfDirections(args.directions)
    if args.max_distance > 0:
        obscurance.SetMaxDistance(args.max_distance)
    saliency = vtkobscurance.vtkImageSaliency()
    saliency.SetInputConnection(obscurance.GetOutputPort())
    return source, obscurance, saliency


def all_reduce(controller, value, operation):
    send, receive = vtkDoubleArray(), vtkDoubleArray()
    send.InsertNextValue(value)
    controller.AllReduce(send, receive, operation)
    return receive.GetValue(0)


def max_difference(piece, whole, name, covered):
    """Largest |piece - whole| of array `name` over the piece's extent; marks `covered`."""
    a = piece.GetPointData().GetArray(name)
    b = whole.GetPointData().GetArray(name)
    if a is None or b is None:
        return float("inf")
    e = piece.GetExtent()
    worst = 0.0
    for z in range(e[4], e[5] + 1):
        for y in range(e[2], e[3] + 1):
            for x in range(e[0], e[1] + 1):
                i = whole.ComputePointId((x, y, z))
                covered[i] = 1
                d = abs(a.GetTuple1(piece.ComputePointId((x, y, z))) - b.GetTuple1(i))
                worst = max(worst, d if d == d else float("inf"))
    return worst


def main(argv):
    args = parse(argv)  # before MPI: --help and bad options exit on every rank alike
    controller = vtkMPIController()
    controller.Initialize()
    vtkMultiProcessController.SetGlobalController(controller)
    rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()

    source, obscurance, saliency = build_pipeline(args)
    last = saliency if args.saliency else obscurance
    # The piece by number, as pvbatch asks; the translator tells which block it must be.
    last.UpdateInformation()
    whole = last.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
    whole = tuple(whole) if whole else (0, -1, 0, -1, 0, -1)
    ok = whole[0] <= whole[1] and whole[2] <= whole[3] and whole[4] <= whole[5]
    translator = vtkExtentTranslator()
    translator.SetWholeExtent(whole)
    translator.SetNumberOfPieces(ranks)
    translator.SetPiece(rank)
    translator.SetGhostLevel(0)
    translator.SetSplitModeToBlock()
    translator.PieceToExtent()
    extent = translator.GetExtent()
    if ok and args.saliency:
        saliency.ScaleToUnitRangeOff()
        ok = saliency.UpdatePiece(rank, ranks, 0) == 1
        maximum = all_reduce(controller, saliency.GetSaliencyMaximum(), vtkCommunicator.MAX_OP)
        if maximum > 0:
            saliency.ScaleToUnitRangeOn()
            saliency.SetScaleMaximum(maximum)
            ok = ok and saliency.UpdatePiece(rank, ranks, 0) == 1
    elif ok:
        ok = obscurance.UpdatePiece(rank, ranks, 0) == 1
    piece = last.GetOutputDataObject(0)
    ok = ok and piece is not None and tuple(piece.GetExtent()) == tuple(extent)
    if all_reduce(controller, 1.0 if ok else 0.0, vtkCommunicator.MIN_OP) < 1:
        if rank == 0:
            print("ERROR: the pipeline failed on at least one rank", file=sys.stderr)
        controller.Finalize(1)  # mpi4py finalises MPI
        return 1

    if args.output:
        # A producer of the finished piece answers the writer's request without re-execution.
        finished = vtkImageData()
        finished.ShallowCopy(piece)
        producer = vtkTrivialProducer()
        producer.SetOutput(finished)
        producer.SetWholeExtent(whole)
        writer = vtkXMLPImageDataWriter()
        writer.SetInputConnection(producer.GetOutputPort())
        writer.SetFileName(args.output)
        writer.SetController(controller)
        writer.SetNumberOfPieces(ranks)
        writer.SetStartPiece(rank)
        writer.SetEndPiece(rank)
        writer.SetGhostLevel(0)
        writer.Write()

    e = piece.GetExtent()
    print(f"rank {rank}/{ranks}: extent {tuple(e)}", flush=True)

    status = 0
    if args.check:
        mine = vtkImageData()
        mine.ShallowCopy(piece)
        verdict = vtkIntArray()
        verdict.InsertNextValue(1)
        if rank != 0:
            controller.Send(mine, 0, PIECE_TAG)
        else:
            serial = build_pipeline(args)[2 if args.saliency else 1]
            serial.UpdateWholeExtent()
            whole = serial.GetOutputDataObject(0)
            name = (vtkobscurance.SALIENCY_ARRAY_NAME if args.saliency
                    else vtkobscurance.OBSCURANCE_ARRAY_NAME)
            pieces = [mine]
            for other in range(1, ranks):
                received = vtkImageData()
                controller.Receive(received, other, PIECE_TAG)
                pieces.append(received)
            seen = bytearray(whole.GetNumberOfPoints())
            worst = max(max_difference(p, whole, name, seen) for p in pieces)
            covered = all(seen)
            print(f"check: max |parallel - serial| of {name} over {ranks} pieces = {worst:.3e}")
            passed = covered and worst <= args.tolerance
            print("check: PASS" if passed else "ERROR: check failed")
            verdict.SetValue(0, 1 if passed else 0)
        controller.Broadcast(verdict, 0)
        status = 0 if verdict.GetValue(0) == 1 else 1

    controller.Finalize(1)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
