"""Atomic writes: a failing write leaves the previous file."""

import json
import os

import pytest


def test_a_failing_write_leaves_the_previous_file(tmp_path):
    from experiments.run import atomic

    target = tmp_path / "metrics.json"
    atomic.write_json(target, {"a": 1})

    def boom(f):
        f.write("{half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic.write_atomic(target, boom, binary=False)
    assert json.loads(target.read_text()) == {"a": 1}
    assert [p.name for p in tmp_path.iterdir()] == ["metrics.json"]  # no temporary file left
    mask = os.umask(0)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask  # as open() would make it, not mkstemp's 0600


def test_an_npz_reads_back_as_numpy_wrote_it_and_is_compressed(tmp_path):
    import numpy as np

    from experiments.run import atomic

    rng = np.random.default_rng(0)
    arrays = {"train/3/raster/gr": rng.random((1000, 4000)) < 0.01, "train/3/time_s": np.arange(4000) * 1e-3,
              "pd/0/u_kpa": rng.standard_normal(4000).astype(np.float32), "empty": np.zeros((0, 3), np.int64)}
    ours, numpys = tmp_path / "ours.npz", tmp_path / "numpys.npz"
    atomic.write_npz(ours, arrays)
    np.savez_compressed(numpys, **arrays)
    with np.load(ours) as a, np.load(numpys) as b:
        assert a.files == b.files == list(arrays)
        for key in arrays:
            assert a[key].dtype == b[key].dtype and a[key].shape == b[key].shape
            assert np.array_equal(a[key], b[key])
    raw = sum(v.nbytes for v in arrays.values())
    assert ours.stat().st_size < raw / 4  # a raster of 1 % spikes compresses (stored, it would not)
