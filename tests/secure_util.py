"""Helpers of the secure-cell tests and benchmark: certificates from scripts/make-certs.sh,
the shipped router config (deploy/zenohd.json5) mapped to a test's folder and port, and the
ZenohSettings of a role."""

from __future__ import annotations

import subprocess
from pathlib import Path

from baton.settings import ZenohSettings
from tests.zenoh_util import ROOT

ROUTER_CONFIG = ROOT / "deploy" / "zenohd.json5"


def make_certs(directory: Path, *roles: str) -> Path:
    """A CA and role certificates in ``directory`` (every role when none is named)."""
    subprocess.run(
        ["bash", str(ROOT / "scripts" / "make-certs.sh"), str(directory), *roles],
        check=True,
        capture_output=True,
        timeout=60,
    )
    return directory


def router_config(certs: Path, port: int, out: Path) -> Path:
    """deploy/zenohd.json5 with its certificate paths and port mapped to this test."""
    text = ROUTER_CONFIG.read_text(encoding="utf-8")
    assert "tls/0.0.0.0:7447" in text and "/etc/baton/certs/" in text
    text = text.replace("tls/0.0.0.0:7447", f"tls/127.0.0.1:{port}")
    text = text.replace("/etc/baton/certs/", f"{certs}/")
    out.write_text(text, encoding="utf-8")
    return out


def role_settings(certs: Path, endpoint: str, role: str | None) -> ZenohSettings:
    """A Zenoh client of the router at ``endpoint`` with ``role``'s certificate (``None``:
    TLS with the cell's CA but no certificate of its own)."""
    values: dict[str, object] = {
        "mode": "client",
        "connect": [endpoint],
        "tls_root_ca": certs / "ca.pem",
    }
    if role is not None:
        values |= {
            "tls_certificate": certs / f"{role}.pem",
            "tls_private_key": certs / f"{role}.key",
        }
    return ZenohSettings.model_validate(values)


def role_flags(certs: Path, role: str) -> list[str]:
    """The `baton` TLS flags of ``role``."""
    return [
        "--tls-root-ca", str(certs / "ca.pem"),
        "--tls-certificate", str(certs / f"{role}.pem"),
        "--tls-private-key", str(certs / f"{role}.key"),
    ]  # fmt: skip
