"""A Linux PM QoS CPU latency request, held while the planner serves (``cpu_latency_us``).

An idle CPU sleeps in an idle state, and waking it for the next message costs that state's
exit latency: on bare metal a deep C-state, in a virtual machine a halted vCPU that the host
must schedule again (tens of microseconds each). A semantic round trip wakes a sleeping CPU
several times (the planner's receiving thread, its Zenoh threads, the client's), so on an
idle cell those wake-ups, not the planning, are most of it (``bench_service``, issue 12).

Writing a latency in microseconds to ``/dev/cpu_dma_latency`` asks the kernel's cpuidle
governor to use no idle state slower to leave than that, for as long as the file stays open
(closing it, or the process ending, withdraws the request). The request is system-wide: it
also keeps the cores of the other processes of the host awake (the client's, the router's),
and costs power: 0 on a virtual machine whose only states are polling and halting keeps the
idle vCPUs polling. The device is root's; see ``deploy/README.md``.
"""

from __future__ import annotations

import logging
import os
import struct
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from baton.schemas.errors import BatonError

__all__ = ["DEVICE", "MAX_CPU_LATENCY_US", "CpuLatencyError", "current_us", "hold"]

log = logging.getLogger(__name__)

DEVICE = Path("/dev/cpu_dma_latency")
MAX_CPU_LATENCY_US = 1_000_000
"""The largest request taken (1 s): any idle state is faster to leave than that."""

_S32 = struct.Struct("=i")  # the device reads and writes the latency as a native int32


class CpuLatencyError(BatonError):
    """A CPU latency request cannot be held (no device, no permission)."""


@contextmanager
def hold(latency_us: int, device: Path | None = None) -> Iterator[None]:
    """Hold a request that idle CPUs wake within ``latency_us`` microseconds, for the block
    (``device``: default :data:`DEVICE`).

    Raises :class:`CpuLatencyError` (before the block runs) when the request cannot be made.
    """
    device = DEVICE if device is None else device
    if not 0 <= latency_us <= MAX_CPU_LATENCY_US:
        raise CpuLatencyError(
            f"cpu_latency_us must be 0 to {MAX_CPU_LATENCY_US} microseconds, got {latency_us}"
        )
    try:
        fd = os.open(device, os.O_WRONLY | os.O_CLOEXEC)
    except FileNotFoundError:
        raise CpuLatencyError(
            f"cpu_latency_us is set but {device} does not exist: the kernel has no PM QoS "
            "CPU latency device (not Linux), or a container was not given it (compose: "
            f"devices: [{device}]); unset cpu_latency_us to serve without it"
        ) from None
    except PermissionError:
        raise CpuLatencyError(
            f"cpu_latency_us is set but {device} cannot be opened for writing (it is root's): "
            "run the planner as root or give its user write access to the device (a udev "
            "rule); unset cpu_latency_us to serve without it"
        ) from None
    except OSError as exc:
        raise CpuLatencyError(
            f"cpu_latency_us is set but {device} cannot be opened: {exc.strerror}"
        ) from None
    try:
        try:
            os.write(fd, _S32.pack(latency_us))
        except OSError as exc:
            raise CpuLatencyError(
                f"cpu_latency_us: the kernel refused a request of {latency_us} us on {device}: "
                f"{exc.strerror}"
            ) from None
        log.info(
            "holding a CPU latency request of %d us on %s while serving (system-wide: idle "
            "CPUs wake within it)",
            latency_us,
            device,
        )
        yield
    finally:
        os.close(fd)  # withdraws the request


def current_us(device: Path | None = None) -> int | None:
    """The latency the kernel keeps now, the least of every request held (its default, about
    2000 s, when none is); None when the device cannot be read (it is root's)."""
    device = DEVICE if device is None else device
    try:
        with device.open("rb") as f:
            data = f.read(_S32.size)
    except OSError:
        return None
    if len(data) != _S32.size:
        return None
    return int(_S32.unpack(data)[0])
