"""Messages of the viewer (``baton viewer``)."""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from baton.schemas.common import Strict

Count = Annotated[int, Field(ge=0)]


class ViewerStatus(Strict):
    """Reply of ``PREFIX/viewer/<id>/status``: what one viewer received and logged so far."""

    viewer_id: str
    received: Count
    """Messages received on every subscribed key, liveliness changes included."""
    pending: Count
    """Received but not logged yet."""
    malformed: Count
    """Messages skipped because they did not validate."""
    errors: Count
    """Messages the viewer failed to log (a bug; see its log)."""
    states_received: Count
    states_dropped: Count
    """Robot-state frames dropped because Rerun could not keep up (events are never dropped)."""
    state_frames: Count
    """Robot-state frames logged."""
    state_frames_unchanged: Count = 0
    """Robot-state frames not logged: nothing had moved since the last one logged (an idle
    cell's recording does not grow with them)."""
    plans: Count
    events: Count
    graphs: dict[str, Count] = Field(default_factory=dict)
    """Nodes of the graph logged per object."""
