"""Screenshot of the real web viewer for the README (headless Chromium against ``--serve``).

    python scripts/viewer_screenshot.py [--out docs/viewer.png] [--level cartesian]
        [--execute] [--experiments 1,2]

Runs ``baton serve`` (the Vito cylinder database) and ``baton viewer --serve`` on loopback,
sends the paper's experiments as plan requests (with ``--execute``, also ``baton execute``:
the world is reset to each experiment's start, the plan is cartesian and executed, as
``baton demo`` does), opens the served web viewer in headless
Chromium (Debian: ``apt-get install -y chromium``) and saves what it shows. The viewer
needs a few seconds to load its WebAssembly; Chromium takes its screenshot when the page has
loaded, so the page it opens holds the viewer in a frame plus an image that a local server
answers only after ``--wait`` seconds.
"""

from __future__ import annotations

import argparse
import http.server
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.parse
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import zenoh

    from baton.demo.experiments import Experiment
    from baton.schemas.wire import Level

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def baton(*args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "baton.cli", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def wait_for_line(proc: subprocess.Popen[str], text: str, timeout: float = 60.0) -> str:
    assert proc.stdout is not None
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        line = proc.stdout.readline()
        if text in line:
            return line
        if not line and proc.poll() is not None:
            break
    raise RuntimeError(f"no line with {text!r} from {proc.args!r}")


def stop(proc: subprocess.Popen[str]) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)


def delayed_page(viewer_url: str, wait_s: float) -> http.server.ThreadingHTTPServer:
    """A page showing ``viewer_url`` whose load event fires after ``wait_s`` seconds."""
    page = (
        '<html><body style="margin:0;background:#0d1011">'
        f'<iframe src="{viewer_url}" style="border:0;width:100vw;height:100vh"></iframe>'
        '<img src="/delay" style="display:none"></body></html>'
    ).encode()

    class Handler(http.server.BaseHTTPRequestHandler):
        def log_message(self, *args: object) -> None:
            pass

        def do_GET(self) -> None:
            if self.path.startswith("/delay"):
                time.sleep(wait_s)
                body, kind = b"GIF89a\x01\x00\x01\x00\x00\x00\x00;", "image/gif"
            else:
                body, kind = page, "text/html"
            self.send_response(200)
            self.send_header("Content-Type", kind)
            self.end_headers()
            self.wfile.write(body)

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def run_planned(
    session: zenoh.Session, prefix: str, experiments: list[Experiment], level: Level
) -> None:
    from baton.client import PlannerClient
    from baton.schemas.wire import Endpoint, PlanRequest

    with PlannerClient(session, prefix=prefix) as client:
        client.wait_for_planner(30.0)
        time.sleep(1.0)  # the viewer's subscriptions reach the planner's session
        for exp in experiments:
            request = PlanRequest(
                request_id=exp.name,
                object=exp.object,
                start=Endpoint(pose=exp.start_pose),
                target=Endpoint(pose=exp.target_pose),
                level=level,
            )
            reply = client.plan(request, timeout=120.0)
            print(
                f"{request.request_id}: ok={reply.ok} {reply.error.message if reply.error else ''}"
            )


def run_executed(session: zenoh.Session, prefix: str, experiments: list[Experiment]) -> None:
    from baton.demo.runner import ExperimentClient

    with ExperimentClient(session, prefix=prefix, plan_timeout_s=120.0) as client:
        client.wait_ready(30.0)
        time.sleep(1.0)
        for exp in experiments:
            result = client.run(exp, seed=1)
            print(f"{result.name}: {result.outcome} {result.message}")
    time.sleep(2.0)  # the last state frames reach the viewer


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "viewer.png")
    parser.add_argument("--level", choices=["semantic", "cartesian"], default="semantic")
    parser.add_argument("--execute", action="store_true", help="also run baton execute")
    parser.add_argument("--experiments", default="1,2", help="which experiments, e.g. 1")
    parser.add_argument("--wait", type=float, default=25.0, help="seconds for the viewer to load")
    parser.add_argument("--size", default="1600,1000", help="window size W,H")
    args = parser.parse_args()
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("needs chromium (apt-get install -y chromium)", file=sys.stderr)
        return 2

    import zenoh

    from baton.demo.experiments import paper_experiments
    from baton.zenoh_config import loopback_config

    prefix, port, web, grpc = "screenshot", free_port(), free_port(), free_port()
    endpoint = f"tcp/127.0.0.1:{port}"
    if args.execute:
        args.level = "cartesian"
    chosen = [int(k) - 1 for k in args.experiments.split(",")]
    scene = ["--scene", "vito"] if args.level == "cartesian" else []
    serve = baton(
        "serve", "--db", "vito_cylinder", *scene,
        "--prefix", prefix, "--listen", endpoint,
    )  # fmt: skip
    viewer = executor = None
    try:
        wait_for_line(serve, "serving database")
        if args.execute:
            executor = baton("execute", "--prefix", prefix, "--connect", endpoint)
            wait_for_line(executor, "simulating scene")
        viewer = baton(
            "viewer", "--serve", "--web-port", str(web), "--grpc-port", str(grpc),
            "--scene", "vito", "--prefix", prefix, "--connect", endpoint,
        )  # fmt: skip
        wait_for_line(viewer, "serving")
        experiments = [paper_experiments()[k] for k in chosen]
        with zenoh.open(loopback_config(connect=[endpoint])) as session:
            if args.execute:
                run_executed(session, prefix, experiments)
            else:
                run_planned(session, prefix, experiments, args.level)
        grpc_url = f"rerun+http://127.0.0.1:{grpc}/proxy"
        viewer_url = f"http://127.0.0.1:{web}/?url={urllib.parse.quote(grpc_url, safe='')}"
        server = delayed_page(viewer_url, args.wait)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        done = subprocess.run(
            [
                chromium, "--headless=new", "--no-sandbox", "--enable-unsafe-swiftshader",
                f"--window-size={args.size}", f"--screenshot={args.out.resolve()}",
                f"http://127.0.0.1:{server.server_address[1]}/",
            ],
            capture_output=True,
            text=True,
            timeout=args.wait + 300,
        )  # fmt: skip
        server.shutdown()
        if done.returncode != 0 or not args.out.is_file():
            print(done.stderr[-2000:], file=sys.stderr)
            return 1
        print(f"wrote {args.out}")
        return 0
    finally:
        for proc in (viewer, executor):
            if proc is not None:
                stop(proc)
        stop(serve)


if __name__ == "__main__":
    sys.exit(main())
