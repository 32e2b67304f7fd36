"""numba's compile time in one run, per compiled function (nested compilations counted in each
caller too; ``outermost`` is the wall time the run spent compiling), and the run's wall time.
Run it on a fresh cache to see what a first run after installing compiles:

    rm -rf /tmp/nbc && NUMBA_CACHE_DIR=/tmp/nbc PYTHONPATH=. python studies/performance/compile_time.py \
        configs/ff_pd.yaml --out /tmp/ct --set phases.1.trials=1 --set phases.2.trials=1

(the arguments are the run command's). With ``--signatures`` first, it also lists the functions
compiled for more than one signature, and which of their arguments were literal types.
"""

import collections
import sys
import time

import numba.core.event as numba_event
from numba.core.registry import CPUDispatcher

_stack: list = []
_seconds: collections.Counter = collections.Counter()


class _Listener(numba_event.Listener):
    def on_start(self, event):
        dispatcher = event.data.get("dispatcher")
        _stack.append((dispatcher.py_func.__qualname__ if dispatcher is not None else "?", time.perf_counter()))

    def on_end(self, event):
        name, start = _stack.pop()
        _seconds[name] += time.perf_counter() - start
        if not _stack:
            _seconds["outermost"] += time.perf_counter() - start


def _multiple_signatures() -> None:
    for modname, mod in list(sys.modules.items()):
        if modname.split(".")[0] not in ("cerebellum_snn", "plant", "baselines", "experiments"):
            continue
        for name, obj in vars(mod).items():
            if isinstance(obj, CPUDispatcher) and obj.__module__ == modname and len(obj.signatures) > 1:
                literal = [[str(a) for a in sig if "Literal" in str(a)] for sig in obj.signatures]
                print(f"{modname}.{name}: {len(obj.signatures)} signatures, literal arguments {literal}")


def main(argv: list[str]) -> None:
    signatures = argv[:1] == ["--signatures"]
    argv = argv[1:] if signatures else argv
    numba_event.register("numba:compile", _Listener())
    from experiments.run import command

    start = time.perf_counter()
    try:
        command.main(argv)
    finally:
        print(f"wall {time.perf_counter() - start:.1f} s")
        for name, seconds in _seconds.most_common(20):
            print(f"{seconds:7.2f} s  {name}")
        if signatures:
            _multiple_signatures()


if __name__ == "__main__":
    main(sys.argv[1:])
