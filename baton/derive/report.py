"""What a derivation kept and dropped, and why: text for a terminal, JSON for tools."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Literal

Verdict = Literal["kept", "dropped"]


@dataclass(frozen=True)
class Entry:
    stage: str
    item: str
    """What was decided on, e.g. ``right_hand/right_top in middle``."""
    verdict: Verdict
    reason: str


GROUP_SHOWN = 3
"""Items named on the line of the ones dropped for one reason (``-v`` lists every one)."""


@dataclass
class Report:
    entries: list[Entry] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    """Seconds per stage."""
    counters: dict[str, int] = field(default_factory=dict)
    """E.g. IK solves, collision checks."""

    def keep(self, stage: str, item: str, reason: str) -> None:
        self.entries.append(Entry(stage, item, "kept", reason))

    def drop(self, stage: str, item: str, reason: str) -> None:
        self.entries.append(Entry(stage, item, "dropped", reason))

    def count(self, name: str, n: int = 1) -> None:
        self.counters[name] = self.counters.get(name, 0) + n

    def merge(self, other: Report) -> None:
        self.entries.extend(other.entries)
        for k, v in other.timings.items():
            self.timings[k] = self.timings.get(k, 0.0) + v
        for k, n in other.counters.items():
            self.count(k, n)

    def summary(self) -> dict[str, dict[str, int]]:
        """Per stage: how many items were kept and dropped."""
        out: dict[str, dict[str, int]] = {}
        for e in self.entries:
            stage = out.setdefault(e.stage, {"kept": 0, "dropped": 0})
            stage[e.verdict] += 1
        return out

    def to_json(self) -> str:
        return json.dumps(
            {
                "summary": self.summary(),
                "timings_s": {k: round(v, 3) for k, v in self.timings.items()},
                "counters": self.counters,
                "entries": [asdict(e) for e in self.entries],
            },
            indent=2,
        )

    def to_text(self, *, verbose: bool = False) -> str:
        """Per stage its counts, then every item (``verbose``) or the dropped ones, those
        dropped for one reason on one line (a three-arm cell listed 3,498 lines of them:
        outside trial)."""
        lines = []
        for stage, counts in self.summary().items():
            seconds = self.timings.get(stage)
            took = f" in {seconds:.1f} s" if seconds is not None else ""
            lines.append(f"{stage}: kept {counts['kept']}, dropped {counts['dropped']}{took}")
            if verbose:
                for e in self.entries:
                    if e.stage == stage:
                        lines.append(f"  {e.verdict:7} {e.item}: {e.reason}")
                continue
            by_reason: dict[str, list[str]] = {}
            for e in self.entries:
                if e.stage == stage and e.verdict == "dropped":
                    by_reason.setdefault(e.reason, []).append(e.item)
            for reason, items in by_reason.items():
                if len(items) == 1:
                    lines.append(f"  dropped {items[0]}: {reason}")
                    continue
                shown = ", ".join(items[:GROUP_SHOWN])
                more = f" and {len(items) - GROUP_SHOWN} more" if len(items) > GROUP_SHOWN else ""
                lines.append(f"  dropped {len(items)}: {reason} ({shown}{more}; -v lists all)")
        if self.counters:
            lines.append(", ".join(f"{k} {v}" for k, v in sorted(self.counters.items())))
        return "\n".join(lines)
