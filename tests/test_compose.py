"""compose.yaml, two ways: validated by docker-compose, and run as local processes.

No container engine runs here. The second test reads compose.yaml and starts every service
of the default profile as a local process in the same topology, translating only what a
container provides: the `eclipse/zenoh` image becomes the local zenohd, the Baton image
becomes `python -m baton.cli`, container paths (`/app/...`, mounted volumes) become
repository paths, the certificates of ./certs are made by scripts/make-certs.sh into the
test's folder, service host names become 127.0.0.1, and every published port (the
router's 7447, the viewer's) a free port. Services start in `depends_on` order, each dependency's healthcheck (the compose one,
translated the same way) passing first. Then a plan request goes through the router.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import pytest
import yaml

from baton.schemas.wire import PlanReply
from tests.zenoh_util import ROOT, Proc, free_port, require_zenohd, running

COMPOSE = ROOT / "compose.yaml"
ROUTER_PORT = 7447
ROLES = ("planner", "executor", "viewer")


def _compose() -> dict[str, Any]:
    return yaml.safe_load(COMPOSE.read_text(encoding="utf-8"))


def test_compose_file_is_valid_for_docker_compose():
    tool = shutil.which("docker-compose")
    if tool is None:
        pytest.skip("docker-compose is not installed (scripts/bootstrap.sh installs it)")
    result = subprocess.run(
        [tool, "-f", str(COMPOSE), "config", "-q"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 0, result.stderr
    profiles = subprocess.run(
        [tool, "-f", str(COMPOSE), "config", "--services"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert sorted(profiles.stdout.split()) == ["executor", "planner", "router", "viewer"]


def test_compose_topology_and_healthchecks():
    from baton.zenoh_config import ROUTER_RUNTIME

    services = _compose()["services"]
    assert services["router"]["image"] == "eclipse/zenoh:1.10.2"
    # the router runs with the threads it is measured and tested with (tests/zenoh_util.zenohd)
    assert services["router"]["environment"]["ZENOH_RUNTIME"] == ROUTER_RUNTIME
    assert (ROOT / "Dockerfile").is_file() and services["planner"]["build"] == "."
    for name, service in services.items():  # a cell runs for months: logs are rotated
        options = service["logging"]["options"]
        assert service["logging"]["driver"] == "json-file", name
        assert options["max-size"].endswith("m") and int(options["max-file"]) >= 2, name
    for name in ROLES:
        assert services[name]["image"] == "baton:latest"
        env = services[name]["environment"]
        assert env["BATON_CONNECT"] == "tls/router:7447"
        assert env["BATON_TLS_CERTIFICATE"] == f"/etc/baton/certs/{name}.pem"
        # Each service mounts the CA and its own key pair, no other role's key.
        keys = [v for v in services[name].get("volumes", []) if ".key:" in v]
        assert keys == [f"./certs/{name}.key:/etc/baton/certs/{name}.key:ro"]
    for service in services.values():
        for mapping in service.get("ports", []):
            assert str(mapping).startswith("127.0.0.1:"), f"{mapping} is published beyond loopback"
    assert services["planner"]["healthcheck"]["test"][:3] == ["CMD", "baton", "info"]
    assert _subcommand(services["planner"]) == "serve"
    assert _subcommand(services["executor"]) == "execute"
    assert _subcommand(services["viewer"]) == "viewer"
    assert services["planner"]["depends_on"]["router"]["condition"] == "service_healthy"
    for name in ("executor", "viewer"):
        assert services[name]["depends_on"]["planner"]["condition"] == "service_healthy"
    assert not any("profiles" in service for service in services.values())
    config = (ROOT / "deploy" / "zenohd.json5").read_text(encoding="utf-8")
    assert re.search(r"multicast:\s*{\s*enabled:\s*false", config)
    assert "tls/0.0.0.0:7447" in config and "tcp/" not in config
    assert re.search(r"enable_mtls:\s*true", config)
    assert re.search(r'default_permission:\s*"deny"', config)


# ---------------------------------------------------------------- compose as local processes
class Translation:
    """Container paths, host names and published ports, mapped to this machine."""

    def __init__(self, services: dict[str, Any], tmp: Path) -> None:
        self.tmp = tmp
        self.certs = tmp / "certs"
        self.hosts = set(services)
        published = {ROUTER_PORT}
        self.paths: dict[str, Path] = {"/app": ROOT}  # the Dockerfile's WORKDIR holds the repo
        for service in services.values():
            for volume in service.get("volumes", []):
                host, container = volume.split(":")[:2]
                if host.startswith("./certs/"):
                    self.paths[container] = self.certs / host.removeprefix("./certs/")
                else:
                    self.paths[container] = (ROOT / host).resolve()
            for mapping in service.get("ports", []):
                published.add(int(str(mapping).rsplit(":", 1)[-1].split("/")[0]))
        self.ports = {port: free_port() for port in published}
        self.port = self.ports[ROUTER_PORT]

    def text(self, value: str) -> str:
        if value.isdigit() and int(value) in self.ports:
            return str(self.ports[int(value)])
        for old, new in self.ports.items():
            for host in self.hosts:
                value = re.sub(rf"\b{host}:{old}\b", f"127.0.0.1:{new}", value)
            value = value.replace(f"0.0.0.0:{old}", f"127.0.0.1:{new}")
            value = value.replace(f"127.0.0.1 {old}", f"127.0.0.1 {new}")
        for container, host in sorted(self.paths.items(), key=lambda kv: -len(kv[0])):
            if value == container or value.startswith(container + "/"):
                path = host / value[len(container) :].lstrip("/")
                return str(self._file(path) if path.suffix == ".json5" else path)
        return value

    def _file(self, path: Path) -> Path:
        """A mounted config file, with its contents translated too."""
        copy = self.tmp / path.name
        text = self.text(path.read_text(encoding="utf-8"))
        for container, host in self.paths.items():
            text = text.replace(f'"{container}"', json.dumps(str(host)))
        copy.write_text(text, encoding="utf-8")
        return copy

    def client_flags(self) -> list[str]:
        """`baton` flags of a process on this host with the client certificate."""
        return [
            "--mode", "client", "--connect", f"tls/127.0.0.1:{self.port}",
            "--tls-root-ca", str(self.certs / "ca.pem"),
            "--tls-certificate", str(self.certs / "client.pem"),
            "--tls-private-key", str(self.certs / "client.key"),
        ]  # fmt: skip

    def argv(self, service: dict[str, Any], args: list[str]) -> list[str]:
        args = [self.text(str(a)) for a in args]
        if service["image"].startswith("eclipse/zenoh"):
            return [str(require_zenohd()), *args]
        return [sys.executable, "-m", "baton.cli", *args]

    def env(self, service: dict[str, Any]) -> dict[str, str]:
        return {k: self.text(str(v)) for k, v in service.get("environment", {}).items()}


def _start_order(services: dict[str, Any]) -> list[str]:
    order: list[str] = []

    def visit(name: str) -> None:
        if name not in order:
            for dep in services[name].get("depends_on", {}):
                visit(dep)
            order.append(name)

    for name in services:
        visit(name)
    return order


def _healthy(tr: Translation, service: dict[str, Any]) -> None:
    check = service["healthcheck"]
    kind, *test = check["test"]
    retries = int(check.get("retries", 3)) + 5
    for _ in range(retries):
        if kind == "CMD-SHELL" and test[0].startswith("nc -z"):
            host, port = tr.text(test[0]).split()[2:4]
            with socket.socket() as s:
                if s.connect_ex((host, int(port))) == 0:
                    return
        elif kind == "CMD" and test[0] == "baton":
            result = subprocess.run(
                tr.argv(service, test[1:]),
                cwd=ROOT,
                env={**_base_env(), **tr.env(service)},
                capture_output=True,
                text=True,
                timeout=30,
            )
            if result.returncode == 0:
                return
        else:
            raise AssertionError(f"no local translation for healthcheck {check['test']}")
        time.sleep(0.5)
    raise AssertionError(f"healthcheck {check['test']} never passed")


def _base_env() -> dict[str, str]:
    import os

    return {k: v for k, v in os.environ.items() if not k.startswith("BATON_")}


def _subcommand(service: dict[str, Any]) -> str:
    """The `baton` subcommand of a service's command (after global options)."""
    args = list(service["command"])
    while args and args[0].startswith("--"):
        args = args[2:]  # global options take one value (--log-level LEVEL)
    return args[0] if args else ""


def _baton_commands() -> set[str]:
    from baton.cli.main import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return set(sub.choices)


@pytest.fixture
def compose_up(tmp_path: Path) -> Iterator[tuple[Translation, dict[str, Proc]]]:
    require_zenohd()
    services = _compose()["services"]
    tr = Translation(services, tmp_path)
    subprocess.run(
        ["bash", str(ROOT / "scripts" / "make-certs.sh"), str(tr.certs)],
        check=True,
        capture_output=True,
        timeout=60,
    )
    commands = _baton_commands()
    started: dict[str, Proc] = {}
    with ExitStack() as stack:
        for name in _start_order(services):
            service = services[name]
            is_baton = service["image"].startswith("baton")
            if "profiles" in service and not (is_baton and _subcommand(service) in commands):
                continue  # a later service whose command has not landed yet
            for dep in service.get("depends_on", {}):
                if dep in started:
                    _healthy(tr, services[dep])
            proc = stack.enter_context(
                running(tr.argv(service, service["command"]), env=tr.env(service))
            )
            started[name] = proc
        _healthy(tr, services["planner"])
        yield tr, started


@pytest.mark.zenohd
def test_compose_services_run_as_local_processes_and_plan(compose_up):
    tr, started = compose_up
    assert {"router", "planner"} <= set(started)
    result = subprocess.run(
        [sys.executable, "-m", "baton.cli", "plan", *tr.client_flags(),
         "--object", "cylinder", "--start", "table:table_upright:right",
         "--target", "table:table_upright:left", "--json"],
        cwd=ROOT, env=_base_env(), capture_output=True, text=True, timeout=30,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    reply = PlanReply.model_validate_json(result.stdout)
    assert reply.ok and reply.plan.cost == 8.0
    info = subprocess.run(
        [sys.executable, "-m", "baton.cli", "info", "--json"],
        cwd=ROOT,
        env={**_base_env(), **tr.env(_compose()["services"]["planner"])},
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert json.loads(info.stdout)["database"] == "vito_cylinder"
    assert json.loads(info.stdout)["scene"] == "vito"  # the executor's: execute can run
    for name, proc in started.items():
        assert proc.popen.poll() is None, f"{name} exited:\n{proc.output}"
