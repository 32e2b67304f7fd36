"""Atomic file writes: a temporary file in the same folder, fsync, then rename over the target.

A process killed at any moment leaves either the previous complete version of a file or the new
complete one, never half of one. Every file a run, a sweep or a figure command writes goes
through here.
"""

from __future__ import annotations

import io
import json
import os
import tempfile
from pathlib import Path
from typing import Any, Callable


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_FILE_MODE = 0o666 & ~_umask()  #: what open() would give: mkstemp makes files 0600


def write_atomic(path: Path, write: Callable[[Any], None], binary: bool = True) -> None:
    """Call ``write(file)`` on a temporary file beside ``path``, fsync, then rename over ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb" if binary else "w") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def write_text(path: Path, text: str) -> None:
    write_atomic(path, lambda f: f.write(text), binary=False)


def write_json(path: Path, obj: Any) -> None:
    write_text(path, json.dumps(obj, indent=2, allow_nan=False) + "\n")


#: zlib level of the .npz files: 1, not ``np.savez_compressed``'s 6. On a trace of the generalist
#: (86 MB of series, mostly spike rasters) level 6 took 5.0 s and gave 6.6 MB, level 1 1.0 s and
#: 9.2 MB; a run rewrites its trace after each of its first trials (docs/performance.md).
NPZ_LEVEL = 1


def write_npz(path: Path, arrays: dict) -> None:
    """An ``.npz`` of ``arrays`` as ``np.savez_compressed`` writes one (``np.load`` reads it the
    same), compressed at :data:`NPZ_LEVEL`, written atomically."""
    import zipfile

    import numpy as np

    def write(f) -> None:
        with zipfile.ZipFile(f, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=NPZ_LEVEL) as zf:
            for key, value in arrays.items():
                with zf.open(f"{key}.npy", "w", force_zip64=True) as member:
                    np.lib.format.write_array(member, np.asanyarray(value), allow_pickle=False)

    write_atomic(path, write)


def write_figure(path: Path, fig, **savefig: Any) -> None:
    """Render a matplotlib figure (format from ``path``'s suffix) and write it atomically."""
    path = Path(path)
    buf = io.BytesIO()
    fig.savefig(buf, format=path.suffix.lstrip(".") or "png", **savefig)
    write_atomic(path, lambda f: f.write(buf.getvalue()))


def write_torch(path: Path, obj: Any) -> None:
    """``torch.save`` of ``obj`` with every numpy array in it made a tensor first, so that
    ``torch.load(..., weights_only=True)`` reads it back (``numpy.asarray`` undoes it)."""
    import torch

    buf = io.BytesIO()
    torch.save(_tensors(obj), buf)
    write_atomic(path, lambda f: f.write(buf.getvalue()))


def _tensors(obj: Any) -> Any:
    """``obj`` with numpy arrays (at any depth of dicts, lists and tuples) as torch tensors."""
    import numpy as np
    import torch

    if isinstance(obj, np.ndarray):
        return torch.from_numpy(np.ascontiguousarray(obj))
    if isinstance(obj, dict):
        return {k: _tensors(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return type(obj)(_tensors(v) for v in obj)
    return obj


def write_at(path: Path, offset: int, data: bytes) -> int:
    """Write ``data`` into ``path`` at byte ``offset``, cut the file there (whatever a stopped
    write had left beyond it), fsync; returns the offset after it. Not atomic: for an append-only
    record whose reader trusts only the bytes up to an offset written atomically elsewhere."""
    path = Path(path)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT, _FILE_MODE)
    try:
        os.lseek(fd, offset, os.SEEK_SET)
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view):]
        end = offset + len(data)
        os.ftruncate(fd, end)
        os.fsync(fd)
    finally:
        os.close(fd)
    return end
