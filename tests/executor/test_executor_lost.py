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


def _follow_and_kill(*, restart: bool) -> tuple[int, str, float]:
    """``baton plan --execute --wait`` on a cell whose executor is SIGKILLed once the plan
    runs (and, with ``restart``, started again at once with the same id): the follower's
    exit code, its stderr and how long after the kill it ended."""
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
            if restart:
                with running(execute, ready=EXECUTE_READY, timeout=60):
                    follower.wait(30)
            else:
                follower.wait(30)
            waited = time.monotonic() - killed
        finally:
            if follower.poll() is None:
                follower.kill()
        assert follower.stderr is not None
        return follower.returncode, follower.stderr.read(), waited


def test_waiting_for_an_execution_ends_soon_after_its_executor_dies() -> None:
    code, err, waited = _follow_and_kill(restart=False)
    assert code == 1, (code, err)
    assert "executor doomed left" in err and "how far it got is unknown" in err, err
    assert waited < 10.0, waited


def test_waiting_ends_when_the_executor_restarts_with_the_same_id() -> None:
    """Restarted within the 3 s an executor may be missing, its token was back, and the
    follower sat out its whole --wait, then said the execution was still running (outside
    trial): the new executor, idle at home, never ends it."""
    code, err, waited = _follow_and_kill(restart=True)
    assert code == 1, (code, err)
    assert "executor doomed restarted" in err and "does not carry on" in err, err
    assert waited < 20.0, waited
