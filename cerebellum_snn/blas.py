"""The BLAS call ``torch.mm`` makes for a spike row times a weight matrix, callable from numba.

BindsNET's ``Connection.compute`` is ``s.float() @ w``; for a float32 ``[1, k]`` row and a
contiguous ``[k, n]`` matrix torch (CPU, 2.x) calls the Fortran BLAS ``sgemm_`` of the MKL linked
into ``libtorch_cpu`` with the column-major form of the product, ``out^T = w^T s^T``::

    sgemm_("N", "N", m = n, n = 1, k = k, alpha = 1, w, lda = n, s, ldb = k, beta = 0, out, ldc = n)

A float32 sum depends on its order, and MKL's order is its own, so the fused engine
(:mod:`cerebellum_snn.fused`) must make this very call wherever three or more sources spiked.
Made from Python through torch it costs a few microseconds of dispatch; made from inside the
compiled step, by the function's address (:func:`sgemm_address`) and an LLVM call
(:func:`sgemm_row`), about a tenth of that, on the same buffers, so with the same result (tests
in ``tests/cerebellum_snn/test_fused.py`` compare it with ``torch.mm`` bit for bit).

Where the symbol cannot be found (another platform or build of torch), :func:`sgemm_address`
is 0 and the engine makes the product through ``torch.mm`` from Python, as before.
"""

from __future__ import annotations

import ctypes
import functools
from pathlib import Path

import numba
import numpy as np
import torch
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

__all__ = ["sgemm_address", "sgemm_row", "SGEMM_CONSTS"]

#: ``sgemm_``'s alpha, beta (float32) and the two "N" flags (uint8), passed by reference
SGEMM_CONSTS = (np.array([1.0, 0.0], dtype=np.float32), np.frombuffer(b"NN", dtype=np.uint8).copy())


@functools.lru_cache(maxsize=1)
def sgemm_address() -> int:
    """The address of ``sgemm_`` in the BLAS torch uses, or 0 if it cannot be found."""
    lib = Path(torch.__file__).resolve().parent / "lib" / "libtorch_cpu.so"
    try:
        fn = ctypes.CDLL(str(lib)).sgemm_
    except (OSError, AttributeError):
        return 0
    return int(ctypes.cast(fn, ctypes.c_void_p).value or 0)


@intrinsic
def _call13(typingctx, addr, a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12):
    """Call the C function at ``addr`` with 13 pointer arguments (given as integer addresses)."""
    args = (a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12)
    sig = types.void(addr, *args)

    def codegen(context, builder, signature, llargs):
        voidptr = ir.IntType(8).as_pointer()
        fnty = ir.FunctionType(ir.VoidType(), [voidptr] * 13)
        fn = builder.inttoptr(llargs[0], fnty.as_pointer())
        builder.call(fn, [builder.inttoptr(a, voidptr) for a in llargs[1:]])
        return context.get_dummy_value()

    return sig, codegen


@numba.njit(cache=True)
def sgemm_row(addr, dims, consts, flags, src, w, out):
    """``out = src @ w`` by ``sgemm_`` at ``addr`` (``src`` float32 of ``k``, ``w`` float32
    C-contiguous ``[k, n]``, ``out`` float32 of ``n``, any shape of that many contiguous values).
    ``dims``: int32 scratch of 6."""
    k, n = w.shape
    dims[0] = n  # m
    dims[1] = 1  # n
    dims[2] = k  # k
    dims[3] = n  # lda
    dims[4] = k  # ldb
    dims[5] = n  # ldc
    # (int64: numba types uint64 + int64 as float64)
    d = np.int64(dims.ctypes.data)
    c = np.int64(consts.ctypes.data)
    f = np.int64(flags.ctypes.data)
    _call13(np.int64(addr), f, f + 1, d, d + 4, d + 8, c, np.int64(w.ctypes.data), d + 12, np.int64(src.ctypes.data),
            d + 16, c + 4, np.int64(out.ctypes.data), d + 20)
