"""Arrays handed to compiled code as one table of addresses, not one argument each.

A numba function call unboxes every array argument (a fresh memory-info record per array per
call, about a tenth of a microsecond each); the compiled controller step works on about fifty
arrays, so that was a good part of its cost. :func:`address_table` writes each array's data
address and shape into one int64 table; compiled code (:func:`f32_2d` and its siblings) makes
views of the same memory from it, so a call unboxes one array.

The table holds no references: its owner must keep the arrays themselves alive for as long as
it uses the table, and make a new table whenever one of them is replaced (not written in
place). Every array must be C-contiguous (checked).
"""

from __future__ import annotations

import numpy as np
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic
from numba.np.arrayobj import populate_array

__all__ = ["address_table", "b_1d", "b_2d", "f32_1d", "f32_2d", "f64_1d", "f64_2d", "i32_1d", "i64_1d", "u8_1d",
           "u32_1d"]


def address_table(arrays: list) -> np.ndarray:
    """int64 ``[len(arrays), 3]``: data address, first and second dimension (-1 for a 1-D array)
    of each array; an ``int`` entry is stored as itself in the first column."""
    table = np.full((len(arrays), 3), -1, dtype=np.int64)
    for k, a in enumerate(arrays):
        if isinstance(a, (int, np.integer)):
            table[k, 0] = int(a)
            continue
        if a.ndim > 2 or not a.flags.c_contiguous:
            raise ValueError(f"array {k}: C-contiguous 1-D or 2-D arrays only, got shape {a.shape}")
        table[k, 0] = a.ctypes.data
        table[k, 1] = a.shape[0]
        if a.ndim == 2:
            table[k, 2] = a.shape[1]
    return table


def _view(dtype, ndim: int, name: str):
    """A compiled ``name(t, k)``: the C-contiguous ``ndim``-D array of ``dtype`` whose data address
    and shape row ``k`` of the table ``t`` holds, a view without a memory-info record (as
    ``numba.carray`` makes it). One intrinsic, not an inlined ``carray`` call: a kernel that makes
    fifty arrays so is typed in a fraction of the time."""
    array_type = types.Array(dtype, ndim, "C")

    def typer(typingctx, t, k):
        if not (isinstance(t, types.Array) and t.dtype == types.int64 and t.ndim == 2 and isinstance(k, types.Integer)):
            return None

        def codegen(context, builder, signature, args):
            t_type, k_type = signature.args
            table = context.make_array(t_type)(context, builder, value=args[0])
            row = context.cast(builder, args[1], k_type, types.intp)
            shape = cgutils.unpack_tuple(builder, table.shape)
            strides = cgutils.unpack_tuple(builder, table.strides)

            def cell(column):
                index = [row, context.get_constant(types.intp, column)]
                return builder.load(cgutils.get_item_pointer2(context, builder, table.data, shape, strides,
                                                              t_type.layout, index))

            view = context.make_array(array_type)(context, builder)
            itemsize = context.get_constant(types.intp, context.get_abi_sizeof(context.get_data_type(dtype)))
            dims = [cell(1 + d) for d in range(ndim)]
            steps = [itemsize] if ndim == 1 else [builder.mul(dims[1], itemsize), itemsize]
            populate_array(view, data=builder.inttoptr(cell(0), view.data.type), shape=dims, strides=steps,
                           itemsize=itemsize, meminfo=None)
            return view._getvalue()  # noqa: SLF001 - numba's own way to hand a struct back (its extending docs)

        return array_type(t, k), codegen

    typer.__name__ = name
    return intrinsic(typer)


f32_1d = _view(types.float32, 1, "f32_1d")
f32_2d = _view(types.float32, 2, "f32_2d")
f64_1d = _view(types.float64, 1, "f64_1d")
f64_2d = _view(types.float64, 2, "f64_2d")
i64_1d = _view(types.int64, 1, "i64_1d")
i32_1d = _view(types.int32, 1, "i32_1d")
u32_1d = _view(types.uint32, 1, "u32_1d")
u8_1d = _view(types.uint8, 1, "u8_1d")
b_1d = _view(types.boolean, 1, "b_1d")
b_2d = _view(types.boolean, 2, "b_2d")
