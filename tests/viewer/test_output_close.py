"""A recording whose writer failed (a full disk) ends with a message, not a traceback."""

from __future__ import annotations

from baton.viewer.output import OpenedRecording, close_recording


class _DeadWriter:
    """A recording stream whose file writer died (Rerun's flush raises then: the disk filled
    up in an operations trial, and the viewer's shutdown was a traceback). A full disk
    cannot be made here without mounting one."""

    disconnected = False

    def flush(self) -> None:
        raise RuntimeError("File-writer thread shut down prematurely")

    def disconnect(self) -> None:
        self.disconnected = True


def test_a_failed_writer_is_said_and_the_recording_still_closed() -> None:
    dead = _DeadWriter()
    failure = close_recording(OpenedRecording(rec=dead, description="recording to /x.rrd"))  # type: ignore[arg-type]
    assert dead.disconnected
    assert failure is not None and failure.startswith(
        "the recording (recording to /x.rrd) stopped early: Rerun's writer failed"
    )
