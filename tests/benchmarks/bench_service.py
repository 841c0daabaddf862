"""Planner service benchmark (issue 3): semantic requests over Zenoh on loopback.

    python -m tests.benchmarks.bench_service [--dbs fig4,large] [--paths peer,zenohd,tls]
                                             [--runtimes baton,zenoh] [--requests 2000]
                                             [--cpu-latency-us none,0]
                                             [--seconds 3] [--check]

The planner is a `baton serve` subprocess, as deployed; the clients are threads of this
process, each with its own Zenoh session and PlannerClient. Two topologies: `peer` (the
clients connect straight to the planner's listener) and `zenohd` (planner and clients are
Zenoh clients of the real router), and `tls`: the same through the router of a secure
cell (deploy/zenohd.json5: mutual TLS and access control, certificates made by
scripts/make-certs.sh; the planner with its planner certificate, the clients with client
certificates), so the cost of TLS + ACL is the `tls` row minus the `zenohd` row, measured in
the same run. For each database and topology it prints the round trip
p50/p99 of one client sending requests one after another, and the throughput of 1, 4 and 16
clients in parallel; next to it the in-process `Planner.plan` p50 of the same requests, so
the service overhead is a measured difference (the in-process figure is taken just before
and just after the round trips, on the same requests, to see the same machine load). It
also prints the in-process p50 with an idle gap as long as a round trip before each plan:
a process that idles between requests runs each plan with cooled caches (on this 2-core VM
1.2 to 2 times as slow on the large database, from run to run), a share of the overhead
that is the plan's own, not the node's or the network's. The floors keep the back-to-back
figure. After each row, a bare Zenoh echo (``zenoh_echo.py``: the planner's flags and
threads, no validation, no planning) takes the planner's place on the same path and answers
queries of the requests' size with replies of the replies' size: the transport's own round
trip, and the overhead minus it is Baton's own share. Requests are state-to-state pairs drawn with
a fixed seed from the object's graph; every reply is checked (ok, matching request id).
Figures are over ALL requests (warm: the planner has loaded the database and built the graph).

Runtimes: ``baton`` runs the planner and the router with the Zenoh threads they ship with
(``baton.zenoh_config.SERVICE_RUNTIME`` / ``ROUTER_RUNTIME``), ``zenoh`` with Zenoh's
default threads; with both, each topology runs once per runtime, one right after the other,
and the ratios are printed. The clients (this process) keep Zenoh's default threads, as a
user's program does, unless ``--client-runtime baton`` gives them the service's (a program
whose Zenoh callbacks never block may set ``ZENOH_RUNTIME`` so). Floors are read from the
``baton`` rows.

Idle CPUs: the header prints how this machine's idle CPUs sleep (cpuidle driver and
governor, a virtual machine's ``guest_halt_poll_ns``, the CPU latency request held now). On
an idle cell the wake-ups of sleeping CPUs are most of a round trip; ``--cpu-latency-us
none,0`` runs every row twice, one right after the other, as the machine has them and with
the planner (and the echo in its place) holding ``baton serve --cpu-latency-us 0`` (root),
and prints the ratios. Floors are read from every ``baton`` row, each condition named.

Floors set the exit code, for the rows run (issue 3, tightened by issue 12): overhead p50 <=
1 ms on every row and <= 0.5 ms on the large database; Fig. 4 with 4 clients >= 2,000 plans/s
over a peer connection and >= 4,000/s through zenohd; no errors. ``--check``: Fig. 4, peer,
300 requests, 1 s of throughput.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import zenoh

from baton.cli.progress import progress
from tests.benchmarks.floors import Floor, report_floors

ROOT = Path(__file__).resolve().parents[2]
LARGE = dict(arms=4, surfaces=2, grid=(8, 8), grasps_per_end_effector=100, transition_density=0.05)
CLIENTS = (1, 4, 16)


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def _requests(db_path: Path, n: int, seed: int = 7):
    import numpy as np

    from baton.schemas.common import State
    from baton.schemas.wire import Endpoint, PlanRequest
    from baton.service.planner import Planner

    planner = Planner.from_path(db_path)
    obj = planner.database.objects[0].id
    graph = planner.graph_of(obj)
    rng = np.random.default_rng(seed)
    requests = []
    for _ in range(n):
        s, t = (int(x) for x in rng.integers(graph.num_states, size=2))
        requests.append(
            PlanRequest(
                object=obj,
                start=Endpoint(state=State.model_validate(graph.state(s).model_dump())),
                target=Endpoint(state=State.model_validate(graph.state(t).model_dump())),
            )
        )
    return planner, requests


def in_process_times(planner, requests, gap_s: float = 0.0) -> list[float]:
    """``Planner.plan`` of each request in turn; ``gap_s``: idle seconds before each (as a
    service idles between requests, and caches cool meanwhile)."""
    planner.plan(requests[0])
    times = []
    for r in requests:
        if gap_s:
            time.sleep(gap_s)
        t0 = time.perf_counter()
        planner.plan(r)
        times.append(time.perf_counter() - t0)
    return times


RUNTIMES = ("baton", "zenoh")
DEFAULT_RUNTIME = "(app: (worker_threads: 1))"
"""Zenoh's own default threads, spelt out: the ``zenoh`` rows (a blank ``ZENOH_RUNTIME``
does not parse, and would let ``baton serve`` choose its own)."""


@contextmanager
def topology(
    path: str,
    db: Path,
    runtime: str = "baton",
    *,
    echo_bytes: int | None = None,
    cpu_latency_us: int | None = None,
) -> Iterator[tuple[Callable[[], zenoh.Config], dict[str, int]]]:
    """Start the planner (and the router); yields a factory of client configs and the
    process ids of ``planner`` (and ``router``). With ``echo_bytes``, a bare Zenoh echo
    (``zenoh_echo.py``, replies of that many bytes) stands in for the planner, with the
    planner's Zenoh flags and threads. ``cpu_latency_us``: the planner (or the echo) holds
    that CPU latency request (``--cpu-latency-us``)."""
    from baton.zenoh_config import ROUTER_RUNTIME, RUNTIME_ENV, build_config, loopback_config
    from tests.benchmarks.zenoh_echo import ECHO_READY
    from tests.secure_util import make_certs, role_flags, role_settings, router_config
    from tests.zenoh_util import (
        SERVE_READY,
        endpoint,
        free_port,
        running,
        serve_argv,
        zenohd,
    )

    def server(flags: list[str]) -> tuple[list[str], str]:
        if cpu_latency_us is not None:
            flags = [*flags, "--cpu-latency-us", str(cpu_latency_us)]
        if echo_bytes is None:
            return [*serve_argv(db), "--no-reload", *flags], SERVE_READY
        echo = [sys.executable, "-m", "tests.benchmarks.zenoh_echo", "--reply-bytes"]
        return [*echo, str(echo_bytes), *flags], ECHO_READY

    # the service sets its own runtime when the variable is blank; Zenoh's default spelt out
    env = {RUNTIME_ENV: "" if runtime == "baton" else DEFAULT_RUNTIME}
    router = ROUTER_RUNTIME if runtime == "baton" else DEFAULT_RUNTIME
    port = free_port()
    if path == "peer":
        argv, ready = server(["--listen", endpoint(port)])
        with running(argv, ready=ready, env=env) as planner:
            pids = {"planner": planner.popen.pid}
            yield lambda: loopback_config(connect=[endpoint(port)], mode="peer"), pids
    elif path == "zenohd":
        with zenohd(port, runtime=router) as routing:
            argv, ready = server(["--connect", endpoint(port), "--mode", "client"])
            with running(argv, ready=ready, env=env) as planner:
                pids = {"planner": planner.popen.pid, "router": routing.popen.pid}
                yield lambda: loopback_config(connect=[endpoint(port)], mode="client"), pids
    else:
        with tempfile.TemporaryDirectory() as tmp:
            certs = make_certs(Path(tmp) / "certs", "router", "planner", "client")
            tls = f"tls/127.0.0.1:{port}"
            config = router_config(certs, port, Path(tmp) / "zenohd.json5")
            with zenohd(port, config=config, runtime=router) as routing:
                flags = ["--mode", "client", "--connect", tls, *role_flags(certs, "planner")]
                argv, ready = server(flags)
                with running(argv, ready=ready, env=env) as planner:
                    pids = {"planner": planner.popen.pid, "router": routing.popen.pid}
                    yield lambda: build_config(role_settings(certs, tls, "client")), pids


def round_trips(client, requests) -> tuple[list[float], int, list[int]]:
    """Each request in turn: the round trip times, the errors, the replies' sizes in JSON."""
    times, errors, sizes = [], 0, []
    for k, r in enumerate(requests):
        rid = f"rt{k}"
        t0 = time.perf_counter()
        reply = client.plan(r.model_copy(update={"request_id": rid}), timeout=10)
        times.append(time.perf_counter() - t0)
        errors += reply.request_id != rid or (not reply.ok and reply.error.code != "no_plan")
        sizes.append(len(reply.model_dump_json()))
    return times, errors, sizes


def echo_round_trips(config: zenoh.Config, request_bytes: int, n: int) -> list[float]:
    """``n`` round trips to the bare echo (``zenoh_echo.py``), each a query with a payload
    of ``request_bytes`` answered by its first reply, as ``PlannerClient`` asks (after
    the echo answers, and 200 not timed)."""
    import zenoh

    from baton.settings import ZenohSettings
    from tests.benchmarks.zenoh_echo import KEY_SUFFIX

    key = f"{ZenohSettings().prefix}/{KEY_SUFFIX}"
    body = b"{" + b"x" * max(0, request_bytes - 2) + b"}"

    def one() -> bool:
        replies = zenoh_session.get(
            key, payload=body, timeout=5, consolidation=zenoh.ConsolidationMode.NONE
        )
        for reply in replies:
            if reply.ok is not None:
                reply.ok.payload.to_bytes()
                return True
        return False

    with zenoh.open(config) as zenoh_session:
        deadline = time.monotonic() + 10
        while not one():
            if time.monotonic() > deadline:
                raise RuntimeError(f"the echo never answered on {key}")
            time.sleep(0.05)
        times = []
        for k in range(200 + n):
            t0 = time.perf_counter()
            if not one():
                raise RuntimeError(f"the echo did not answer query {k} on {key}")
            times.append(time.perf_counter() - t0)
    return times[200:]


def cpu_seconds(pid: int | None) -> float:
    """User + system CPU seconds used so far by process ``pid`` (None: this process)."""
    if pid is None:
        t = os.times()
        return t.user + t.system
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def throughput(clients, requests, seconds: float) -> tuple[float, int, int]:
    stop = time.monotonic() + seconds
    counts = [0] * len(clients)
    errors = [0] * len(clients)

    def run(i: int) -> None:
        client = clients[i]
        k = i
        while time.monotonic() < stop:
            r = requests[k % len(requests)]
            rid = f"t{i}-{k}"
            reply = client.plan(r.model_copy(update={"request_id": rid}), timeout=10)
            if reply.request_id != rid or (not reply.ok and reply.error.code != "no_plan"):
                errors[i] += 1
            counts[i] += 1
            k += len(clients)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(clients))]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return sum(counts) / (time.monotonic() - t0), sum(errors), sum(counts)


def bench(
    db_name: str,
    db: Path,
    paths: list[str],
    runtimes: list[str],
    n: int,
    seconds: float,
    latencies: list[int | None],
) -> list[dict]:
    from baton.client import PlannerClient

    planner, requests = _requests(db, n)
    request_bytes = round(statistics.median(wire_request_bytes(r) for r in requests))
    rows = []
    for path, runtime, latency in ((p, r, q) for p in paths for r in runtimes for q in latencies):
        with topology(path, db, runtime, cpu_latency_us=latency) as (client_config, pids):
            clients = [PlannerClient.open(client_config()) for _ in range(max(CLIENTS))]
            try:
                for c in clients:
                    c.wait_for_planner(10)
                round_trips(clients[0], requests[: min(200, n)])  # warm up
                # in-process just before and just after, so both see the same machine load
                local_times = in_process_times(planner, requests)
                times, rt_errors, sizes = round_trips(clients[0], requests)
                local_times += in_process_times(planner, requests)
                local = statistics.median(local_times) * 1e3
                # the same plans, each after an idle gap as long as a round trip
                gapped = in_process_times(planner, requests[:500], statistics.median(times))
                row: dict[str, Any] = {
                    "db": db_name,
                    "path": path,
                    "runtime": runtime,
                    "cpu_latency_us": latency,
                    "in_process_p50_ms": local,
                    "in_process_gap_p50_ms": statistics.median(gapped) * 1e3,
                    "p50_ms": statistics.median(times) * 1e3,
                    "p99_ms": _percentile(times, 0.99) * 1e3,
                    "errors": rt_errors,
                }
                for k in CLIENTS:
                    watched = {**pids, "clients": None}
                    before = {name: cpu_seconds(pid) for name, pid in watched.items()}
                    rate, errors, count = throughput(clients[:k], requests, seconds)
                    row[f"rate_{k}"] = rate
                    row["errors"] += errors
                    if k == 4:  # CPU per plan of each process: less swayed by load than rates
                        row["cpu_us"] = {
                            name: (cpu_seconds(pid) - before[name]) / max(count, 1) * 1e6
                            for name, pid in watched.items()
                        }
                rows.append(row)
            finally:
                for c in clients:
                    c.close()
        # the transport's own round trip on the same path, with the same sizes
        reply_bytes = round(statistics.median(sizes))
        echo_topology = topology(path, db, runtime, echo_bytes=reply_bytes, cpu_latency_us=latency)
        with echo_topology as (echo_config, _pids):
            echo = echo_round_trips(echo_config(), request_bytes, n)
        row |= {
            "echo_p50_ms": statistics.median(echo) * 1e3,
            "request_bytes": request_bytes,
            "reply_bytes": reply_bytes,
        }
    return rows


def wire_request_bytes(request) -> int:
    """The size of ``request`` as ``PlannerClient.plan`` sends it in a round trip here (its id
    set, the time left spliced in)."""
    body = request.model_copy(update={"request_id": "rt1000"}).model_dump_json(exclude_none=True)
    return len(body) + len('"timeout_s":9.900000,')


def _wake_suffix(row: dict) -> str:  # type: ignore[type-arg]
    """How the row's idle CPUs woke: '' as the machine has them, else the request held."""
    q = row["cpu_latency_us"]
    return "" if q is None else f" cpu_latency_us={q}"


def _wake(row: dict) -> str:  # type: ignore[type-arg]
    q = row["cpu_latency_us"]
    return "idle" if q is None else f"q={q}"


def _label(row: dict) -> str:  # type: ignore[type-arg]
    return f"{row['db']} {row['path']} {row['runtime']}{_wake_suffix(row)}"


def _latencies(text: str) -> list[int | None]:
    """``--cpu-latency-us`` values: 'none' (the machine's idle states) or microseconds."""
    return [None if v == "none" else int(v) for v in text.split(",")]


def idle_states() -> str:
    """The machine's CPU idle configuration: how long an idle CPU takes to wake is most of
    a round trip on an idle cell (``baton.service.node.cpu_latency``)."""
    from baton.service.node.cpu_latency import current_us

    def read(path: str) -> str:
        try:
            return Path(path).read_text().strip()
        except OSError:
            return "?"

    cpuidle = "/sys/devices/system/cpu/cpuidle"
    parts = [
        f"cpuidle driver {read(f'{cpuidle}/current_driver')}",
        f"governor {read(f'{cpuidle}/current_governor_ro')}",
    ]
    poll = Path("/sys/module/haltpoll/parameters/guest_halt_poll_ns")
    if poll.exists():
        parts.append(f"guest_halt_poll_ns {read(str(poll))}")
    held = current_us()
    parts.append("cpu_dma_latency " + ("unreadable" if held is None else f"{held} us"))
    return ", ".join(parts)


def floors(rows: list[dict]) -> list[Floor]:  # type: ignore[type-arg]
    out: list[Floor] = []
    for r in rows:
        if r["runtime"] != "baton":
            continue  # the comparison rows
        name = f"{r['db']} {r['path']}{_wake_suffix(r)}"
        overhead = r["p50_ms"] - r["in_process_p50_ms"]
        bound, issue = (0.5, 12) if r["db"] == "large" else (1.0, 3)
        out.append(
            Floor(f"{name} overhead p50 ms (issue {issue})", overhead, "<=", bound, "{:.3f}")
        )
        if r["db"] == "fig4":
            rate, issue = (4000.0, 12) if r["path"] == "zenohd" else (2000.0, 3)
            out.append(
                Floor(
                    f"{name} 4 clients plans/s (issue {issue})", r["rate_4"], ">=", rate, "{:.0f}"
                )
            )
        out.append(Floor(f"{name} errors", r["errors"], "<=", 0, "{:.0f}"))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--dbs", default="fig4,large")
    parser.add_argument("--paths", default="peer,zenohd,tls")
    parser.add_argument(
        "--runtimes", default="baton,zenoh", help="the Zenoh threads of planner and router"
    )
    parser.add_argument(
        "--client-runtime",
        choices=RUNTIMES,
        default="zenoh",
        help="the Zenoh threads of this process's clients (default: Zenoh's own)",
    )
    parser.add_argument(
        "--cpu-latency-us",
        default="none",
        help=(
            "comma list: 'none' (the machine's idle states) and/or microseconds the planner "
            "and the echo hold as a CPU latency request (baton serve --cpu-latency-us; root); "
            "each row runs once per value, side by side (e.g. none,0)"
        ),
    )
    parser.add_argument("--requests", type=int, default=2000)
    parser.add_argument("--seconds", type=float, default=3.0)
    parser.add_argument("--check", action="store_true", help="fig4, peer, 300 requests; floors")
    args = parser.parse_args(argv)
    if args.check:
        args.dbs, args.paths, args.requests, args.seconds = "fig4", "peer", 300, 1.0
        args.runtimes = "baton"
    sys.path.insert(0, str(ROOT))
    from baton.service.database import write_sqlite
    from baton.service.database.synth import synthesize
    from tests.zenoh_util import zenohd_binary

    paths = args.paths.split(",")
    if zenohd_binary() is None:
        print("zenohd is not built (scripts/build-zenohd.sh): skipping the zenohd and tls rows")
        paths = [p for p in paths if p not in ("zenohd", "tls")]
    runtimes = args.runtimes.split(",")
    unknown = sorted(set(runtimes) - set(RUNTIMES))
    if unknown or "baton" not in runtimes:
        parser.error(
            f"--runtimes: {unknown or runtimes} (known: {', '.join(RUNTIMES)}; baton needed)"
        )
    if args.client_runtime == "baton":  # before this process opens its first session
        from baton.zenoh_config import RUNTIME_ENV, SERVICE_RUNTIME

        os.environ[RUNTIME_ENV] = SERVICE_RUNTIME
    try:
        latencies = _latencies(args.cpu_latency_us)
    except ValueError:
        parser.error(f"--cpu-latency-us: {args.cpu_latency_us!r} (comma list of none or integers)")
    print(f"clients: {args.client_runtime}'s Zenoh threads; planner and router: {runtimes}")
    print(f"idle CPUs: {idle_states()}; rows run with cpu_latency_us {args.cpu_latency_us}")
    rows = []
    dbs = args.dbs.split(",")
    with tempfile.TemporaryDirectory() as tmp, progress("bench_service databases", len(dbs)) as bar:
        for name in dbs:
            if name == "fig4":
                db = ROOT / "baton" / "databases" / "paper_fig4.yaml"
            else:
                db = Path(tmp) / "large.db"
                write_sqlite(synthesize(seed=1, **LARGE), db)  # type: ignore[arg-type]
            rows += bench(name, db, paths, runtimes, args.requests, args.seconds, latencies)
            bar.advance(1, name)
    header = (
        f"{'db':<6} {'path':<7} {'runtime':<7} {'wake':<6} {'in-proc p50':>11} {'rtt p50':>8} {'rtt p99':>8} "
        f"{'overhead':>9} " + " ".join(f"{f'{k} cl/s':>8}" for k in CLIENTS) + f" {'errors':>6}"
    )
    print(header)
    for r in rows:
        print(
            f"{r['db']:<6} {r['path']:<7} {r['runtime']:<7} {_wake(r):<6} "
            f"{r['in_process_p50_ms']:>8.3f} ms "
            f"{r['p50_ms']:>5.3f} ms {r['p99_ms']:>5.3f} ms "
            f"{r['p50_ms'] - r['in_process_p50_ms']:>6.3f} ms "
            + " ".join(f"{r[f'rate_{k}']:>8.0f}" for k in CLIENTS)
            + f" {r['errors']:>6}"
        )
    for r in rows:
        cpu = r.get("cpu_us", {})
        print(
            f"  {_label(r)}: CPU per plan with 4 clients: "
            + ", ".join(f"{name} {us:.0f} us" for name, us in cpu.items())
            + f", all {sum(cpu.values()):.0f} us"
        )
    for r in rows:
        print(
            f"  {_label(r)}: in-process p50 after idle gaps as long as "
            f"a round trip {r['in_process_gap_p50_ms']:.3f} ms (back to back "
            f"{r['in_process_p50_ms']:.3f} ms): the plan's own slowdown after idling is "
            f"{r['in_process_gap_p50_ms'] - r['in_process_p50_ms']:+.3f} ms of the overhead"
        )
    for r in rows:
        own = r["p50_ms"] - r["in_process_p50_ms"] - r["echo_p50_ms"]
        print(
            f"  {_label(r)}: a bare Zenoh echo on the same path, same "
            f"sizes (request {r['request_bytes']} B, reply {r['reply_bytes']} B): rtt p50 "
            f"{r['echo_p50_ms']:.3f} ms, so {own:+.3f} ms of the overhead is Baton's own "
            "(decoding, validating, encoding, the plan's slowdown in the service)"
        )
    print(
        f"(rtt: one client, {args.requests} requests one after another; N cl/s: semantic plans "
        f"per second with N clients in parallel for {args.seconds:g} s; overhead = rtt p50 - "
        "in-process p50; wake: idle CPUs as the machine has them, or q=N: the planner held a "
        "CPU latency request of N us)"
    )
    by_runtime = {(r["db"], r["path"], r["runtime"], r["cpu_latency_us"]): r for r in rows}
    for (db_name, path, runtime, latency), r in by_runtime.items():
        other = by_runtime.get((db_name, path, "zenoh", latency))
        if runtime == "baton" and other is not None:
            print(
                f"  {db_name} {path}{_wake_suffix(r)}: baton's Zenoh threads against Zenoh's default, side by "
                f"side: rtt p50 {other['p50_ms']:.3f} -> {r['p50_ms']:.3f} ms "
                f"(x{r['p50_ms'] / other['p50_ms']:.2f}), 4 clients {other['rate_4']:.0f} -> "
                f"{r['rate_4']:.0f} plans/s (x{r['rate_4'] / other['rate_4']:.2f}), CPU per plan "
                f"{sum(other['cpu_us'].values()):.0f} -> {sum(r['cpu_us'].values()):.0f} us"
            )
    for (db_name, path, runtime, latency), r in by_runtime.items():
        idle = by_runtime.get((db_name, path, runtime, None))
        if latency is not None and idle is not None:
            print(
                f"  {db_name} {path} {runtime}: CPU latency request of {latency} us against the "
                f"machine's idle states, side by side: rtt p50 {idle['p50_ms']:.3f} -> "
                f"{r['p50_ms']:.3f} ms (x{r['p50_ms'] / idle['p50_ms']:.2f}), echo "
                f"{idle['echo_p50_ms']:.3f} -> {r['echo_p50_ms']:.3f} ms, overhead "
                f"{idle['p50_ms'] - idle['in_process_p50_ms']:.3f} -> "
                f"{r['p50_ms'] - r['in_process_p50_ms']:.3f} ms, 4 clients {idle['rate_4']:.0f} "
                f"-> {r['rate_4']:.0f} plans/s, CPU per plan {sum(idle['cpu_us'].values()):.0f} "
                f"-> {sum(r['cpu_us'].values()):.0f} us"
            )
    by_path = {
        (r["db"], r["path"], r["cpu_latency_us"]): r for r in rows if r["runtime"] == "baton"
    }
    for (db_name, path, latency), r in by_path.items():
        plain = by_path.get((db_name, "zenohd", latency))
        if path == "tls" and plain is not None:
            print(
                f"  {db_name}{_wake_suffix(r)}: TLS + ACL cost {r['p50_ms'] - plain['p50_ms']:+.3f} ms per plan "
                f"(rtt p50 {plain['p50_ms']:.3f} -> {r['p50_ms']:.3f} ms), 4 clients "
                f"{plain['rate_4']:.0f} -> {r['rate_4']:.0f} plans/s"
            )
    return report_floors(floors(rows))


if __name__ == "__main__":
    sys.exit(main())
