"""The generalist's resume point as a run makes it after each trial: the learner's state taken,
then written (``experiments.run.atomic.write_torch``), best of N, and the file's size.

On a tree before d56bda5 the recorder also shared the state's equal tensors before writing
(``share_equal_tensors(self.last_state, {})``); the script does what the tree it runs in does.

    PYTHONPATH=. python studies/performance/resume_cost.py 4
"""

import os
import sys
import time
from pathlib import Path

from experiments.config.loader import load_config
from experiments.run import atomic, recorder
from experiments.run.feedforward import build_feedforward

OUT = Path("/tmp/resume_cost.pt")


def main(repeats: int) -> None:
    cfg = load_config("configs/tasks/generalize_mixed.yaml", model="generalist")
    learner = build_feedforward(cfg).learner
    shares = "share_equal_tensors(self.last_state, {})" in Path(recorder.__file__).read_text()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        state = learner.state_dict()
        t1 = time.perf_counter()
        if shares:
            state = recorder.share_equal_tensors(state, {})
        t2 = time.perf_counter()
        atomic.write_torch(OUT, {"learner": state})
        t3 = time.perf_counter()
        times.append((t3 - t0, t1 - t0, t2 - t1, t3 - t2))
    total, taken, shared, written = min(times)
    print(f"{'shared, then written' if shares else 'written'}: {total:.3f} s (state_dict {taken:.3f}, sharing "
          f"{shared:.3f}, write {written:.3f}); {OUT.stat().st_size / 1e6:.1f} MB")
    os.remove(OUT)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 4)
