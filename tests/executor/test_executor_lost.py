"""``baton plan --execute --wait`` when the executor running the plan dies (ops trial: it
waited out its whole --wait, 600 s by default, while the planner had seen the executor go)."""

from __future__ import annotations

import signal
import subprocess
import threading
import time

from baton.demo.experiments import paper_experiments
from tests.conftest import DATABASES
from tests.zenoh_util import SERVE_READY, baton_argv, endpoint, free_port, running

EXECUTE_READY = r"executor (\S+) simulating scene"


def _pose(p) -> str:
    return ",".join(map(str, [*p.position, *p.quaternion_wxyz]))


def test_waiting_for_an_execution_ends_soon_after_its_executor_dies() -> None:
    p_port = free_port()
    serve = baton_argv(
        "serve", "--db", str(DATABASES / "vito_cylinder.yaml"), "--scene", "vito",
        "--listen", endpoint(p_port), "--no-reload",
    )  # fmt: skip
    execute = baton_argv(
        "execute", "--scene", "vito", "--executor-id", "doomed", "--realtime",
        "--connect", endpoint(p_port),
    )  # fmt: skip
    exp = paper_experiments()[0]
    plan = baton_argv(
        "plan", "--object", exp.object, "--level", "cartesian", "--execute", "--wait", "120",
        "--connect", endpoint(p_port), "--timeout", "60", "--target-pose", _pose(exp.target_pose),
    )  # fmt: skip  # from where the executor's cylinder is
    with (
        running(serve, ready=SERVE_READY, timeout=120),
        running(execute, ready=EXECUTE_READY, timeout=60) as executor,
    ):
        follower = subprocess.Popen(plan, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        lines: list[str] = []
        started = threading.Event()

        def read() -> None:
            assert follower.stdout is not None
            for line in follower.stdout:
                lines.append(line)
                if "step_started" in line:
                    started.set()
            started.set()  # the command ended: the assertion below says how

        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        try:
            started.wait(90)
            if follower.poll() is not None:
                assert follower.stderr is not None
                raise AssertionError("".join(lines)[-2000:] + follower.stderr.read()[-2000:])
            executor.popen.send_signal(signal.SIGKILL)
            killed = time.monotonic()
            follower.wait(30)
            waited = time.monotonic() - killed
        finally:
            if follower.poll() is None:
                follower.kill()
        assert follower.stderr is not None
        err = follower.stderr.read()
    assert follower.returncode == 1, (follower.returncode, err)
    assert "executor doomed left" in err and "how far it got is unknown" in err, err
    assert waited < 10.0, waited
