"""Human-readable rendering of replies for the terminal (the CLI's own output)."""

from __future__ import annotations

from baton.schemas.common import State
from baton.schemas.wire import PlanReply


def _state(s: State) -> str:
    return f"{s.end_effector}:{s.grasp}:{s.workspace}"


def render_reply(reply: PlanReply) -> str:
    """A table of the plan's actions, or the error."""
    if not reply.ok or reply.plan is None:
        assert reply.error is not None
        return f"error [{reply.error.code}]: {reply.error.message}"
    plan = reply.plan
    timing = ", ".join(f"{k} {v:.2f} ms" for k, v in reply.timing_ms.items())
    lines = [
        f"plan: cost {plan.cost:.12g}, {len(plan.states)} states, {len(plan.actions)} actions"
        + (f" ({timing})" if timing else ""),
    ]
    rows = [("#", "action", "from", "to", "cost")]
    for i, a in enumerate(plan.actions, 1):
        if a.kind == "move":
            frm = _state(a.start)
            to = " -> ".join(a.via[1:]) or a.end.workspace
        else:
            frm, to = _state(a.start), _state(a.end)
        rows.append((str(i), a.kind, frm, to, f"{a.cost:.12g}"))
    widths = [max(len(r[c]) for r in rows) for c in range(5)]
    for r in rows:
        lines.append(
            "  " + "  ".join(cell.ljust(w) for cell, w in zip(r, widths, strict=True)).rstrip()
        )
    for where in plan.localized:
        lines.append(
            f"  {where.endpoint} pose localised to {_state(where.state)}: it lies "
            f"{where.outside_m * 1e3:.0f} mm outside workspace {where.state.workspace!r} "
            f"(tolerance {where.tolerance_m * 1e3:.0f} mm)"
        )
    for arc in plan.filtered_arcs:
        lines.append(
            f"  filtered arc {_state(arc.source)} -> {_state(arc.target)}: {arc.reason}"
            + (f" ({arc.detail})" if arc.detail else "")
        )
    if plan.cartesian is not None:
        c = plan.cartesian
        lines.append(
            f"cartesian: scene {c.scene}, seed {c.seed}, {len(c.steps)} steps, "
            f"{c.duration:.2f} s of motion"
        )
        for i, step in enumerate(c.steps, 1):
            traj = step.trajectory
            dur = f"{traj.duration:.2f} s, {len(traj.times)} samples" if traj else "no motion"
            hands = ", ".join(f"{h.end_effector}->{h.closure:g}" for h in step.hand)
            lines.append(
                f"  {i:>2} {step.kind:<8} {'+'.join(step.end_effectors):<22} {dur}"
                + (f"  hand {hands}" if hands else "")
            )
    return "\n".join(lines)
