"""The planner's CPU latency request (``cpu_latency_us``): held on the kernel's real PM QoS
device while ``baton serve`` runs, withdrawn when it stops, and a clear error that serves
nothing when it cannot be held."""

from __future__ import annotations

import os
import signal
import threading
from pathlib import Path

import pytest

from baton.service.node import NodeSettings, cpu_latency, serve
from baton.service.node.cpu_latency import CpuLatencyError, current_us, hold
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.zenoh_util import SERVE_READY, free_port, running, serve_argv

FIG4 = DATABASES / "paper_fig4.yaml"

needs_device = pytest.mark.skipif(
    current_us() is None or not os.access(cpu_latency.DEVICE, os.W_OK),
    reason=f"{cpu_latency.DEVICE} cannot be read and written here (it is root's)",
)


@needs_device
def test_a_request_is_held_for_the_block_and_withdrawn_after():
    before = current_us()
    assert before is not None
    with hold(7):
        assert current_us() == min(before, 7)
        with hold(3):  # the kernel keeps the least of the requests held
            assert current_us() == min(before, 3)
        assert current_us() == min(before, 7)
    assert current_us() == before


@needs_device
def test_baton_serve_holds_its_request_while_serving_and_not_after():
    before = current_us()
    assert before is not None
    port = free_port()
    argv = serve_argv(FIG4, port=port, cpu_latency_us=9)
    with running(argv, ready=SERVE_READY) as proc:
        assert current_us() == min(before, 9)
        proc.popen.send_signal(signal.SIGTERM)
        assert proc.popen.wait(timeout=20) == 0
    assert current_us() == before


@pytest.mark.parametrize("kind", ["missing", "directory"])
def test_a_request_that_cannot_be_held_is_a_clear_error(tmp_path: Path, kind: str):
    device = tmp_path / "cpu_dma_latency"
    if kind == "directory":
        device.mkdir()
    with pytest.raises(CpuLatencyError) as caught, hold(5, device):
        pytest.fail("the block ran without the request")
    message = caught.value.message
    assert message.startswith(f"cpu_latency_us is set but {device} ")
    if kind == "missing":
        assert "does not exist" in message and f"devices: [{device}]" in message
        assert "unset cpu_latency_us to serve without it" in message
    else:
        assert "cannot be opened: Is a directory" in message


def test_a_request_out_of_range_is_refused_before_the_device_is_opened(tmp_path: Path):
    with pytest.raises(CpuLatencyError, match="0 to 1000000 microseconds, got 1000001"):
        with hold(1_000_001, tmp_path / "never-opened"):
            pass


def test_serve_without_the_device_serves_nothing(tmp_path: Path, monkeypatch):
    monkeypatch.setattr(cpu_latency, "DEVICE", tmp_path / "missing")
    settings = NodeSettings(db=FIG4, cpu_latency_us=0, reload=False)
    opened: list[object] = []
    monkeypatch.setattr("baton.service.node.node.open_waiting", lambda *a, **k: opened.append(a))
    with pytest.raises(CpuLatencyError, match="does not exist"):
        serve(loopback_config(listen=[f"tcp/127.0.0.1:{free_port()}"]), settings, threading.Event())
    assert opened == []  # no Zenoh session was opened


def test_baton_serve_refuses_a_negative_latency_as_a_usage_error():
    import subprocess

    from tests.zenoh_util import ROOT, baton_argv

    done = subprocess.run(
        baton_argv("serve", "--db", str(FIG4), "--cpu-latency-us", "-1"),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert done.returncode == 2
    assert "cpu_latency_us=-1 from flag --cpu-latency-us" in done.stderr
