"""The log line format of every ``baton`` command, safe for text that came from the network.

A request id, a plan id or an object name is whatever a client sent (within its length
limit). Written raw, a newline in one starts a line of the client's choosing (a forged
``CRITICAL``), an ANSI escape recolours the operator's terminal, and a NUL makes ``grep``
call the log binary. :class:`SafeFormatter` escapes control characters in the message
(``\\n`` as ``\\\\n``, others as ``\\\\xNN`` or ``\\\\uNNNN``), so one record stays one line;
a traceback (``exc_info``) keeps its own lines.
"""

from __future__ import annotations

import copy
import logging

_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _escape_table() -> dict[int, str]:
    codes = [*range(0x00, 0x20), 0x7F, *range(0x80, 0xA0), 0x2028, 0x2029]
    return {c: _NAMED.get(chr(c), f"\\x{c:02x}" if c < 0x100 else f"\\u{c:04x}") for c in codes}


_ESCAPES = _escape_table()


def escape_controls(text: str) -> str:
    """``text`` with every control character (C0, DEL, C1, line and paragraph separators)
    written as an escape."""
    return text.translate(_ESCAPES)


class SafeFormatter(logging.Formatter):
    """A formatter whose message never holds a raw control character."""

    def format(self, record: logging.LogRecord) -> str:
        message = record.getMessage()
        safe = escape_controls(message)
        if safe != message:
            record = copy.copy(record)
            record.msg, record.args = safe, None
        return super().format(record)
