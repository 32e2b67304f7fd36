"""Run one experiment from a YAML config.

    python -m experiments.run CONFIG [--set dotted.key=value ...] [--out DIR]

Thin by design: parse arguments, load and validate the whole config (exit status 2 and one line
per problem, never a traceback), make the run directory, call
:func:`experiments.experiment.run_experiment`, print the summary table and the run directory.
torch and BindsNET are imported only once the config is known to be valid.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m experiments.run",
        description="Run a closed-loop experiment (PD, PD + SNN feed-forward, SNN alone) from a YAML config.",
    )
    p.add_argument("config", help="experiment config, e.g. configs/ff_pd.yaml")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override one config value by its dotted key, e.g. --set pd.kp=2e5 "
                        "--set phases.1.trials=5 (repeatable; values are YAML)")
    p.add_argument("--out", default="runs", help="parent folder of the run directory (default: runs)")
    return p


def summary_table(metrics: dict) -> str:
    """A plain-text table of every phase's last trial and the summary ratios."""
    rows = [("phase", "controller", "learning", "trials", "last RMSE [deg]", "last max |e| [deg]")]
    for name, pm in metrics["phases"].items():
        if not pm["rmse_deg"]:
            continue
        rows.append((name, pm["controller"], "on" if pm["learning"] else "off", str(len(pm["rmse_deg"])),
                     f"{pm['rmse_deg'][-1]:.3f}", f"{pm['max_abs_error_deg'][-1]:.3f}"))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    s = metrics["summary"]
    for key in ("ratio_pd_ff_to_pd", "ratio_ff_to_pd"):
        if s.get(key) is not None:
            lines.append(f"{key} = {s[key]:.3f}")
    t = metrics["timing"]
    if t.get("realtime_factor"):
        lines.append(f"simulated {t['simulated_s']:.1f} s in {t['wall_s']:.1f} s wall ({t['realtime_factor']:.2f}x real time)")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    from .config import ConfigError, dump_config, load_config

    try:
        cfg = load_config(args.config, args.overrides)
    except ConfigError as err:
        for line in err.lines():
            print(f"error: {line}", file=sys.stderr)
        print(f"error: {len(err.problems)} problem(s); nothing was run", file=sys.stderr)
        return 2

    from . import rundir
    from .experiment import run_experiment

    run_dir = rundir.new_run_dir(Path(args.out), cfg.name)
    header = f"# resolved config of {args.config}\n# git_commit: {rundir.git_commit()}\n"
    if args.overrides:
        header += "".join(f"# --set {o}\n" for o in args.overrides)
    rundir.write_text(run_dir / "config.yaml", header + dump_config(cfg))
    print(f"run directory: {run_dir}", file=sys.stderr)
    metrics = run_experiment(cfg, run_dir, config_path=str(args.config), progress=sys.stderr.isatty())
    print(summary_table(metrics))
    print(f"run directory: {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
