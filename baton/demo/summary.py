"""The demo's figures, counted honestly.

A pair is *skipped* only when no semantic path exists between its states (decided with the
semantic planner alone, before the pair runs: no geometric planner, no executor). Every
other pair is *counted*, whatever happened to it:

- planning success = planned pairs / counted pairs (a reset failure, a client error such as
  ``unavailable`` or ``timeout``, and every planner error code count as not planned);
- execution success = successful pairs / planned pairs (the executor finished the plan and
  the object ended within the tolerance of the target);
- end-to-end success = successful pairs / counted pairs = planning x execution success.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from baton.demo.runner import SUCCESS_ORIENTATION_RAD, SUCCESS_POSITION_M, ExperimentResult


def _rate(numerator: int, denominator: int) -> float | None:
    return numerator / denominator if denominator else None


def failure_stage(r: ExperimentResult) -> str:
    """Where a counted pair failed: ``planning`` (no plan: reset, client or planner error)
    or ``execution`` (planned, but not finished within the tolerance)."""
    return "execution" if r.planned else "planning"


def failures(results: Sequence[ExperimentResult]) -> list[dict[str, str]]:
    """Every counted pair that did not succeed, with its stage and reason."""
    return [
        {
            "name": r.name,
            "description": r.description,
            "stage": failure_stage(r),
            "outcome": r.outcome,
            "message": r.message,
        }
        for r in results
        if not r.skipped and not r.success
    ]


def cut(text: str, limit: int) -> str:
    """``text`` whole if it has at most ``limit`` characters, else up to the last space
    before the limit, saying how much is left out (a message cut mid-word read as a wrong
    name; the JSON output has every message whole)."""
    if len(text) <= limit:
        return text
    head = text[:limit]
    if " " in head:
        head = head.rsplit(" ", 1)[0]
    return f"{head} ... ({len(text) - len(head)} more characters in --json)"


def summarize(results: Sequence[ExperimentResult]) -> dict[str, Any]:
    """The summary of ``baton demo`` (text and ``--json``) and of ``bench_demo``."""
    counted = [r for r in results if not r.skipped]
    planned = [r for r in counted if r.planned]
    ok = [r for r in planned if r.success]
    errs = [r.position_error_m for r in ok if r.position_error_m is not None]
    angs = [r.orientation_error_rad for r in ok if r.orientation_error_rad is not None]
    sim = sum(r.execution_sim_s for r in planned)
    wall = sum(r.execution_wall_s for r in planned)
    planning_s = [r.planning_s for r in counted]
    return {
        "pairs_drawn": len(results),
        "skipped_no_semantic_path": len(results) - len(counted),
        "counted": len(counted),
        "planned": len(planned),
        "succeeded": len(ok),
        "planning_success_rate": _rate(len(planned), len(counted)),
        "execution_success_rate": _rate(len(ok), len(planned)),
        "success_rate": _rate(len(ok), len(counted)) or 0.0,
        "failures": failures(results),
        "position_error_m_median": float(np.median(errs)) if errs else None,
        "position_error_m_max": float(max(errs)) if errs else None,
        "orientation_error_rad_median": float(np.median(angs)) if angs else None,
        "orientation_error_rad_max": float(max(angs)) if angs else None,
        "planning_s_median": float(np.median(planning_s)) if planning_s else None,
        "planning_s_p90": float(np.percentile(planning_s, 90)) if planning_s else None,
        "execution_sim_s_total": sim,
        "execution_wall_s_total": wall,
        "real_time_factor": sim / wall if wall > 0 else None,
        "replans": sum(r.replans for r in results),
        "success_tolerance": {
            "position_m": SUCCESS_POSITION_M,
            "orientation_rad": SUCCESS_ORIENTATION_RAD,
        },
    }


def _pct(rate: float | None) -> str:
    return "n/a" if rate is None else f"{rate * 100:.1f}%"


def summary_lines(s: dict[str, Any]) -> list[str]:
    """The summary as text: the three rates with their counts, then every failure's reason."""
    lines = [
        f"end to end: {s['succeeded']}/{s['counted']} succeeded ({_pct(s['success_rate'])})"
        f" = planning {s['planned']}/{s['counted']} ({_pct(s['planning_success_rate'])})"
        f" x execution {s['succeeded']}/{s['planned']} ({_pct(s['execution_success_rate'])})"
    ]
    if s["skipped_no_semantic_path"]:
        lines.append(
            f"{s['skipped_no_semantic_path']} of {s['pairs_drawn']} drawn pair(s) skipped: "
            "no semantic path between their states"
        )
    for f in s["failures"]:
        lines.append(
            f"  {f['stage']} failure {f['name']}: {f['outcome']}: {cut(f['message'], 300)}"
        )
    if s["position_error_m_median"] is not None:
        lines.append(
            f"final error of the {s['succeeded']} that succeeded: median "
            f"{s['position_error_m_median'] * 1000:.1f} mm / "
            f"{math.degrees(s['orientation_error_rad_median']):.2f} deg, max "
            f"{s['position_error_m_max'] * 1000:.1f} mm / "
            f"{math.degrees(s['orientation_error_rad_max']):.2f} deg"
        )
    if s["real_time_factor"]:
        lines.append(
            f"execution: {s['execution_sim_s_total']:.1f} s simulated in "
            f"{s['execution_wall_s_total']:.1f} s wall ({s['real_time_factor']:.1f}x real time)"
        )
    return lines
