"""Which queries the executor treats as commands.

A command (run, stop, reset, inject) is acted on only when the query's key expression is
exactly the command's key: a monitoring query such as ``get("PREFIX/**")`` or ``get("**")``
also reaches every queryable it intersects, and must never stop, reset or run anything.
Such a query gets no reply from a command queryable (it is dropped, and logged at debug).
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import zenoh

log = logging.getLogger(__name__)


def is_command(query: zenoh.Query, command_key: str) -> bool:
    """Whether ``query`` addresses ``command_key`` exactly; if not, the query is dropped."""
    key = str(query.key_expr)
    if key == command_key:
        return True
    log.debug("ignoring a query on %s at command key %s (not exactly it)", key, command_key)
    query.drop()
    return False
