"""Random draws of one generator made a block of steps ahead, handed out one step at a time.

Every per-step draw of the controller has a fixed size whatever the state: the IO encoder draws
``io`` uniforms a step, the Bernoulli MF encoder ``mf`` uniforms, the membrane noise ``pk + dcn``
standard normals. NumPy's ``Generator.random`` and ``standard_normal`` fill an array value by
value from the bit generator's stream, with no state kept between calls (the ziggurat draws
whole 64-bit words; nothing is buffered), so ``k`` draws of ``n`` values are the same numbers
as one draw of ``k * n`` values. :class:`DrawAhead` draws a block of steps at once (one NumPy
call instead of one a step) and hands out one row per step.

The generator is then ahead of where step-by-step drawing would have left it. :meth:`sync`
puts it back exactly: it restores the state saved before the block and draws again only the
rows handed out (a save of the random state calls it first, so a resumed run goes on as one
that never stopped). :meth:`drop` forgets the block (before the generator's state is set from
outside).
"""

from __future__ import annotations

import numpy as np

__all__ = ["DrawAhead", "block_steps"]

#: the most bytes of one block of draws (float64): a block stays in the core's own cache (L2)
#: between its drawing and its use instead of pushing the weights out of the shared one
BLOCK_BYTES = 256 * 1024


def block_steps(width: int, most: int = 64) -> int:
    """Steps drawn ahead at once for ``width`` draws a step: ``most`` (64), fewer where a block
    would exceed :data:`BLOCK_BYTES` (at least 1). The values are the same for any block size."""
    return max(1, min(most, BLOCK_BYTES // (8 * max(1, width))))


class DrawAhead:
    """Per-step draws of ``rng`` (``kind`` ``"random"`` or ``"standard_normal"``, ``width`` values a
    step), made ``block`` steps at a time.

    Attributes
    ----------
    rng : numpy.random.Generator
        The generator; its state is exact after :meth:`sync`.
    block : numpy.ndarray
        ``[block, width]`` float64: the drawn rows (row :attr:`row` is the next one handed out).
    """

    def __init__(self, rng: np.random.Generator, width: int, kind: str, block: int = 64,
                 cursors: np.ndarray | None = None, slot: int = 0) -> None:
        if kind not in ("random", "standard_normal"):
            raise ValueError(f"unknown kind {kind!r}")
        self.rng = rng
        self.kind = kind
        self.block = np.empty((block, width))
        #: int64 array whose element :attr:`slot` is the next row to hand out (the block's length:
        #: none left); shared by several streams so that a compiled step advances them in place
        self.cursors = np.zeros(1, dtype=np.int64) if cursors is None else cursors
        self.slot = slot
        self.row = block
        self._state_before: dict | None = None  # the generator's state before the block was drawn

    @property
    def row(self) -> int:
        """The next row to hand out (the block's length: none left)."""
        return int(self.cursors[self.slot])

    @row.setter
    def row(self, value: int) -> None:
        self.cursors[self.slot] = value

    def refill(self) -> None:
        """Draw a new block (call when :attr:`row` reached the end; the old rows are all used)."""
        self._state_before = self.rng.bit_generator.state
        self._fill(self.block)
        self.row = 0

    def refill_if_used_up(self) -> None:
        """:meth:`refill` if :attr:`row` reached the block's end, else nothing (a compiled step
        that found some stream's block used up asks every stream)."""
        if self.row >= self.block.shape[0]:
            self.refill()

    def _fill(self, out: np.ndarray) -> None:
        if self.kind == "random":
            self.rng.random(out=out)
        else:
            self.rng.standard_normal(out=out)

    def take(self) -> np.ndarray:
        """This step's draws (a view of the block, valid until the next :meth:`refill`)."""
        row = self.row
        if row >= self.block.shape[0]:
            self.refill()
            row = 0
        self.row = row + 1
        return self.block[row]

    def sync(self) -> None:
        """Set the generator to where drawing step by step would have left it; forget the block."""
        used = self.row
        if self._state_before is not None and used < self.block.shape[0]:  # (all used: it is there)
            self.rng.bit_generator.state = self._state_before
            if used:
                self._fill(np.empty((used, self.block.shape[1])))
        self.drop()

    def drop(self) -> None:
        """Forget the block (its rows not handed out are lost: call :meth:`sync` to keep them)."""
        self._state_before = None
        self.row = self.block.shape[0]
