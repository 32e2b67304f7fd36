"""``feedforward_clip: trained``: clip the learner's state inputs to the span it was trained on.

A learner whose basis is local in the state space (the SNN's granule conjunctions, the adaptive
filter's Gaussians) learns only where its training references go. Beyond that span its cells
keep their initial weights, and a larger movement drives exactly those cells: the learned map
collapses there (docs/protocols.md, "Clipping the code at the trained span"). Clipping the inputs
to the trained span makes a state beyond it drive the cells trained at the span's edge instead,
so the map saturates at the edge's value rather than falling to nothing.

The span is that of every phase with ``learning: true``: the desired angle and velocity its
references give the learner (with the preview, ``feedforward_preview_ms`` and ``_kind``, as
:mod:`experiments.loop` hands them over) on every tick of a trial, minimum to maximum.
:func:`with_trained_clip` writes it into ``cerebellum.encoding`` and ``adaptive_filter``
(``angle_clip_rad``, ``velocity_clip_rad_s``) of the loaded config, so the resolved config and
``config.yaml`` carry the numbers. A clip set in the file must then be the same (a resolved
config loads again unchanged) or it is refused.
"""

from __future__ import annotations

import dataclasses

from .config import Config
from .loop import learner_reference

__all__ = ["trained_span", "with_trained_clip"]

CLIP_KEYS = ("angle_clip_rad", "velocity_clip_rad_s")
_DIGITS = 6  #: the span is rounded to this many decimals [rad, rad/s], so a dumped config reloads equal


def trained_span(cfg: Config) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """``((lowest, highest) desired angle [rad], (lowest, highest) desired velocity [rad/s])`` over
    every tick of every learning phase's references, or None if no phase learns."""
    refs = {ref for ph in cfg.phases if ph.learning for ref in cfg.references_of(ph)}
    if not refs:
        return None
    q_lo = v_lo = float("inf")
    q_hi = v_hi = float("-inf")
    for ref in refs:
        qs, vs = learner_reference(cfg, ref, round(ref.duration_s / cfg.dt_s))
        q_lo, q_hi, v_lo, v_hi = min(q_lo, *qs), max(q_hi, *qs), min(v_lo, *vs), max(v_hi, *vs)
    return ((round(q_lo, _DIGITS), round(q_hi, _DIGITS)), (round(v_lo, _DIGITS), round(v_hi, _DIGITS)))


def with_trained_clip(cfg: Config) -> tuple[Config, list[tuple[str, str]]]:
    """``cfg`` with the trained span as both learners' clips if ``feedforward_clip`` is
    ``trained`` (else ``cfg`` itself), and the problems that prevent it, by dotted key."""
    if cfg.feedforward_clip != "trained":
        return cfg, []
    span = trained_span(cfg)
    if span is None:
        return cfg, [("feedforward_clip", "'trained' needs a phase with learning: true to take the span from; "
                                          "set cerebellum.encoding.angle_clip_rad / velocity_clip_rad_s instead")]
    problems = []
    for key, (low, high) in zip(CLIP_KEYS, span):
        if not low < high:
            problems.append(("feedforward_clip", f"the learning phases' references do not move in {key.split('_')[0]} "
                                                 f"(it stays at {low:g}); set the {key} keys instead"))
    blocks = {"cerebellum.encoding": cfg.cerebellum.encoding, "adaptive_filter": cfg.adaptive_filter}
    for prefix, block in blocks.items():
        for key, value in zip(CLIP_KEYS, span):
            given = getattr(block, key)
            if given is not None and tuple(given) != value:
                problems.append((f"{prefix}.{key}", f"is {list(given)}, but feedforward_clip: trained sets it to "
                                                    f"the trained span {list(value)}; leave it out or set "
                                                    "feedforward_clip: none"))
    if problems:
        return cfg, problems
    clips = dict(zip(CLIP_KEYS, span))
    encoding = dataclasses.replace(cfg.cerebellum.encoding, **clips)
    return dataclasses.replace(cfg, cerebellum=dataclasses.replace(cfg.cerebellum, encoding=encoding),
                               adaptive_filter=dataclasses.replace(cfg.adaptive_filter, **clips)), []
