"""The two-joint closed loop's time a step over the one-joint loop's, both in one process,
interleaved (the ratio drifts less than the times on a shared machine). Run it in two trees to
compare them:

    NUMBA_NUM_THREADS=1 PYTHONPATH=. python studies/multijoint/loop_ratio.py 3

(the argument: timed trials of each loop, after one warm-up trial each).
"""

import statistics
import sys

import torch

from experiments.bench.joints import JointClosedLoop, task_path
from experiments.bench.parts import ClosedLoop
from experiments.config.loader import load_config


def main(trials: int) -> None:
    torch.set_num_threads(1)
    one = ClosedLoop(load_config(task_path("configs/ff_pd.yaml")), "fused")
    two = JointClosedLoop(load_config(task_path("configs/tasks/two_joint_sines.yaml")))
    one.trial_us_per_step()
    two.trial_us_per_step()
    a, b = [], []
    for _ in range(trials):
        a.append(one.trial_us_per_step())
        b.append(two.trial_us_per_step())
    one_us, two_us = statistics.median(a), statistics.median(b)
    print(f"one joint {one_us:.1f} us/step, two joints {two_us:.1f} us/step, ratio {two_us / one_us:.2f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
