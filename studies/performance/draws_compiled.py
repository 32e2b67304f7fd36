"""NumPy's standard normals drawn from compiled code: the same values, and what they cost.

    PYTHONPATH=. python studies/performance/draws_compiled.py [--values N] [--seeds 0,1,2,3,4]

PCG64 (O'Neill 2014, "PCG: a family of simple fast space-efficient statistically good algorithms
for random number generation", HMC-CS-2014-0905) stepped in numba on two 64-bit halves of its
128-bit state, and the float64 ziggurat (Marsaglia and Tsang 2000, "The ziggurat method for
generating random variables", J. Stat. Softw. 5(8)) in the form NumPy's ``Generator`` uses (256
strips, a 52-bit magnitude, the sign and strip from the same word, the tail by Marsaglia's
exponential method). The strips' tables are not exposed by NumPy, so they are read from it: a
``Generator`` over a bit generator of ours that hands out chosen words gives each strip's width
(magnitude 1) and, by bisection, the bound under which it takes the fast path; the strip edges'
densities are ``exp(-x^2 / 2)``, and the tail's start is read the same way. Prints, per seed,
whether N values and the generator's state after them equal NumPy's, then the time a value of
each in one process (a block of the generalist's size). docs/performance.md ("The bench again")
has the figures; the lever was not taken into the package (it is not faster).
"""

from __future__ import annotations

import argparse
import ctypes
import math
import threading
import time

import numba
import numpy as np

MULTIPLIER = 0x2360ED051FC65DA44385DF649FCCF645  # PCG64's 128-bit LCG multiplier
MASK64 = (1 << 64) - 1
LOW32 = np.uint64(0xFFFFFFFF)


@numba.njit(inline="always")
def _mul64(a, b):
    """The 128-bit product of two uint64, as (high, low)."""
    a_lo, a_hi = a & LOW32, a >> np.uint64(32)
    b_lo, b_hi = b & LOW32, b >> np.uint64(32)
    p0, p1, p2, p3 = a_lo * b_lo, a_lo * b_hi, a_hi * b_lo, a_hi * b_hi
    mid = (p0 >> np.uint64(32)) + (p1 & LOW32) + (p2 & LOW32)
    return p3 + (p1 >> np.uint64(32)) + (p2 >> np.uint64(32)) + (mid >> np.uint64(32)), \
        (p0 & LOW32) | (mid << np.uint64(32))


@numba.njit(inline="always")
def _step(s_hi, s_lo, i_hi, i_lo, m_hi, m_lo):
    """One PCG64 step (state times the multiplier plus the increment), then its XSL-RR output."""
    hi, lo = _mul64(s_lo, m_lo)
    hi = hi + s_lo * m_hi + s_hi * m_lo
    s_lo = lo + i_lo
    s_hi = hi + i_hi + (np.uint64(1) if s_lo < lo else np.uint64(0))
    x = s_hi ^ s_lo
    rot = s_hi >> np.uint64(58)
    return s_hi, s_lo, (x >> rot) | (x << ((np.uint64(64) - rot) & np.uint64(63)))


@numba.njit(inline="always")
def _unit(word):
    return float(np.int64(word >> np.uint64(11))) * (1.0 / 9007199254740992.0)


@numba.njit
def normals(st, out, wi, ki, fi, r, inv_r):
    """``out`` filled with standard normals from the PCG64 state ``st`` (uint64: state high, low,
    increment high, low, multiplier high, low; the state written back)."""
    s_hi, s_lo, i_hi, i_lo, m_hi, m_lo = st[0], st[1], st[2], st[3], st[4], st[5]
    for k in range(out.shape[0]):
        while True:
            s_hi, s_lo, w = _step(s_hi, s_lo, i_hi, i_lo, m_hi, m_lo)
            idx = np.int64(w & np.uint64(0xFF))
            w = w >> np.uint64(8)
            rabs = (w >> np.uint64(1)) & np.uint64(0x000FFFFFFFFFFFFF)
            x = float(np.int64(rabs)) * wi[idx]
            if w & np.uint64(1):
                x = -x
            if rabs < ki[idx]:
                break
            if idx == 0:  # the tail beyond r
                while True:
                    s_hi, s_lo, w1 = _step(s_hi, s_lo, i_hi, i_lo, m_hi, m_lo)
                    s_hi, s_lo, w2 = _step(s_hi, s_lo, i_hi, i_lo, m_hi, m_lo)
                    xx = -inv_r * math.log1p(-_unit(w1))
                    yy = -math.log1p(-_unit(w2))
                    if yy + yy > xx * xx:
                        break
                x = -(r + xx) if (rabs >> np.uint64(8)) & np.uint64(1) else r + xx
                break
            s_hi, s_lo, w1 = _step(s_hi, s_lo, i_hi, i_lo, m_hi, m_lo)
            if (fi[idx - 1] - fi[idx]) * _unit(w1) + fi[idx] < math.exp(-0.5 * x * x):
                break
        out[k] = x
    st[0], st[1] = s_hi, s_lo


def packed_state(rng: np.random.Generator) -> np.ndarray:
    s = rng.bit_generator.state["state"]
    state, inc = s["state"], s["inc"]
    return np.array([state >> 64, state & MASK64, inc >> 64, inc & MASK64, MULTIPLIER >> 64,
                     MULTIPLIER & MASK64], dtype=np.uint64)


class _ChosenWords:
    """A NumPy ``Generator`` over a bit generator that hands out the words queued in :attr:`queue`
    (then 2^63 + 1: a uniform of one half), counting the words taken."""

    NEXT64 = ctypes.CFUNCTYPE(ctypes.c_uint64, ctypes.c_void_p)
    NEXT32 = ctypes.CFUNCTYPE(ctypes.c_uint32, ctypes.c_void_p)
    NEXTD = ctypes.CFUNCTYPE(ctypes.c_double, ctypes.c_void_p)

    def __init__(self) -> None:
        self.queue: list[int] = []
        self.taken = 0
        self._callbacks = (self.NEXT64(lambda _: self._word()), self.NEXT32(lambda _: self._word() >> 32),
                           self.NEXTD(lambda _: (self._word() >> 11) * (1.0 / 9007199254740992.0)))
        fields = [("state", ctypes.c_void_p), ("next_uint64", self.NEXT64), ("next_uint32", self.NEXT32),
                  ("next_double", self.NEXTD), ("next_raw", self.NEXT64)]
        bitgen_type = type("Bitgen", (ctypes.Structure,), {"_fields_": fields})
        self._bitgen = bitgen_type(None, self._callbacks[0], self._callbacks[1], self._callbacks[2],
                                   self._callbacks[0])
        new = ctypes.pythonapi.PyCapsule_New
        new.restype, new.argtypes = ctypes.py_object, [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p]
        self.capsule = new(ctypes.addressof(self._bitgen), b"BitGenerator", None)
        self.lock = threading.Lock()
        self.generator = np.random.Generator(self)

    def _word(self) -> int:
        self.taken += 1
        return self.queue.pop(0) if self.queue else (1 << 63) | 1

    def normal(self, words: list[int]) -> tuple[float, int]:
        self.queue, self.taken = list(words), 0
        return self.generator.standard_normal(), self.taken


def numpy_tables():
    """(wi, ki, fi, r) of NumPy's float64 ziggurat, read through chosen words."""
    chosen = _ChosenWords()

    def word(idx, rabs):
        return (rabs << 9) | idx

    wi = np.zeros(256)
    ki = np.zeros(256, dtype=np.uint64)
    for idx in range(256):
        wi[idx] = chosen.normal([word(idx, 1), 0])[0]  # (a uniform of 0 accepts a slow path here)
        lo, hi = 1, 1 << 52
        if chosen.normal([word(idx, hi - 1)] + [1 << 63] * 4)[1] == 1:
            ki[idx] = hi
            continue
        while hi - lo > 1:  # the least magnitude that leaves the fast path
            mid = (lo + hi) // 2
            lo, hi = (mid, hi) if chosen.normal([word(idx, mid)] + [1 << 63] * 4)[1] == 1 else (lo, mid)
        ki[idx] = hi
    edges = wi * 2.0 ** 52
    fi = np.exp(-0.5 * edges * edges)
    fi[0] = 1.0
    r = -chosen.normal([word(0, (1 << 52) - 1), 0, 1 << 63])[0]  # the tail at its start: -(r + 0)
    return wi, ki, fi, r


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--values", type=int, default=20_000_000)
    p.add_argument("--seeds", default="0,1,2,3,4")
    args = p.parse_args()
    wi, ki, fi, r = numpy_tables()
    inv_r = 0.27366123732975827203338247596  # 1 / r as NumPy writes it (checked by the equality below)
    for seed in (int(s) for s in args.seeds.split(",")):
        rng = np.random.default_rng(seed)
        st = packed_state(rng)
        expected = rng.standard_normal(args.values)
        got = np.empty(args.values)
        normals(st, got, wi, ki, fi, r, inv_r)
        state = (int(st[0]) << 64) | int(st[1])
        print(f"seed {seed}: {args.values} values equal: {np.array_equal(expected.view(np.uint64), got.view(np.uint64))}, "
              f"state after equal: {state == rng.bit_generator.state['state']['state']}")
    block = np.empty(64 * 640)
    rng = np.random.default_rng(9)
    st = packed_state(rng)
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(100):
            normals(st, block, wi, ki, fi, r, inv_r)
        ours = (time.perf_counter() - t0) / 100 / block.size * 1e9
        t0 = time.perf_counter()
        for _ in range(100):
            rng.standard_normal(out=block)
        theirs = (time.perf_counter() - t0) / 100 / block.size * 1e9
        print(f"compiled {ours:.1f} ns, NumPy {theirs:.1f} ns a normal")


if __name__ == "__main__":
    main()
