"""Reading a recording back with Rerun's own reader (``rerun.chunk.RrdReader``) for tests."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pyarrow as pa
from rerun.chunk import Chunk, RrdReader


@dataclass(frozen=True)
class Recording:
    chunks: list[Chunk]
    blueprints: int

    def entity_paths(self) -> set[str]:
        return {c.entity_path for c in self.chunks}

    def under(self, prefix: str) -> set[str]:
        return {p for p in self.entity_paths() if p == prefix or p.startswith(prefix + "/")}

    def rows(self, entity: str, component: str, timeline: str = "wall_time") -> list[Any]:
        """Every logged value of ``component`` on ``entity`` (null rows skipped), static first,
        then in ``timeline`` order (the viewer puts all temporal data on wall time)."""
        static: list[Any] = []
        temporal: list[tuple[int, bytes, Any]] = []
        for chunk in self.chunks:
            if chunk.entity_path != entity:
                continue
            batch = chunk.to_record_batch()
            if component not in batch.schema.names:
                continue
            values = batch.column(component).to_pylist()
            if chunk.is_static:
                static.extend(v for v in values if v is not None)
                continue
            assert timeline in chunk.timeline_names, f"{entity} has no {timeline}"
            times = batch.column(timeline).cast(pa.int64()).to_pylist()
            row_ids = batch.column("rerun.controls.RowId").to_pylist()
            temporal.extend(
                (t, i, v) for t, i, v in zip(times, row_ids, values, strict=True) if v is not None
            )
        temporal.sort(key=lambda r: (r[0], r[1]))  # row ids (16 bytes) order by creation
        return static + [v for _, _, v in temporal]

    def times(self, entity: str, timeline: str) -> list[float]:
        """Every time (seconds) ``entity`` has data at on ``timeline``, sorted."""
        out: list[float] = []
        for chunk in self.chunks:
            if chunk.entity_path == entity and timeline in chunk.timeline_names:
                column = chunk.to_record_batch().column(timeline).cast(pa.int64())
                out.extend(t / 1e9 for t in column.to_pylist())
        return sorted(out)

    def last(self, entity: str, component: str) -> Any:
        rows = self.rows(entity, component)
        assert rows, f"no {component} on {entity}; entities: {sorted(self.entity_paths())}"
        return rows[-1]

    def timelines(self, entity: str) -> set[str]:
        return {t for c in self.chunks if c.entity_path == entity for t in c.timeline_names}


def read_recording(path: Path) -> Recording:
    reader = RrdReader(path)
    return Recording(chunks=list(reader.stream()), blueprints=len(reader.blueprints()))
