"""TLS and user/password settings: from flags, BATON_* variables and a file, validated at
start-up, written into the Zenoh config only when given (loopback peers need none)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from baton.cli.zenoh_args import add_zenoh_arguments, zenoh_settings_from_args
from baton.settings import SettingsError, ZenohSettings, load_one
from baton.zenoh_config import build_config, loopback_config

TLS = "transport/link/tls/"


def _get(config, key: str):  # type: ignore[no-untyped-def]
    return json.loads(config.get_json(key))


@pytest.fixture
def pems(tmp_path: Path) -> dict[str, Path]:
    files = {name: tmp_path / f"{name}.pem" for name in ("ca", "cert", "key")}
    for path in files.values():
        path.write_text("-----BEGIN PLACEHOLDER-----\n", encoding="utf-8")
    return files


def test_no_security_settings_write_nothing() -> None:
    for config in (build_config(ZenohSettings()), loopback_config(listen=["tcp/127.0.0.1:0"])):
        assert _get(config, TLS + "root_ca_certificate") is None
        assert _get(config, TLS + "enable_mtls") in (None, False)
        assert _get(config, "transport/auth/usrpwd/user") is None


def test_mutual_tls_settings_fill_both_sides(pems: dict[str, Path]) -> None:
    settings = ZenohSettings(
        connect=["tls/router:7447"],
        tls_root_ca=pems["ca"],
        tls_certificate=pems["cert"],
        tls_private_key=pems["key"],
    )
    config = build_config(settings)
    assert _get(config, TLS + "root_ca_certificate") == str(pems["ca"])
    for side in ("connect", "listen"):
        assert _get(config, f"{TLS}{side}_certificate") == str(pems["cert"])
        assert _get(config, f"{TLS}{side}_private_key") == str(pems["key"])
    assert _get(config, TLS + "enable_mtls") is True
    assert _get(config, TLS + "verify_name_on_connect") is True


def test_user_password_comes_from_a_file(tmp_path: Path) -> None:
    secret = tmp_path / "password"
    secret.write_text("s3cret\n", encoding="utf-8")
    config = build_config(ZenohSettings(username="planner", password_file=secret))
    assert _get(config, "transport/auth/usrpwd/user") == "planner"
    assert _get(config, "transport/auth/usrpwd/password") == "s3cret"
    secret.write_text("\n", encoding="utf-8")
    with pytest.raises(SettingsError, match="is empty"):
        build_config(ZenohSettings(username="planner", password_file=secret))


@pytest.mark.parametrize(
    "values, message",
    [
        ({"tls_certificate": "cert"}, "must be given together"),
        ({"tls_certificate": "cert", "tls_private_key": "key"}, "needs tls_root_ca"),
        ({"tls_root_ca": "missing"}, "is not a file"),
        ({"username": "u"}, "must be given together"),
    ],
)
def test_incomplete_or_missing_security_settings_are_refused(
    pems: dict[str, Path], values: dict[str, str], message: str
) -> None:
    resolved = {k: str(pems.get(v, v)) for k, v in values.items()}
    with pytest.raises(SettingsError, match=message):
        load_one(ZenohSettings, environ={}, flags=resolved)


def test_every_source_sets_tls(pems: dict[str, Path], tmp_path: Path) -> None:
    parser = argparse.ArgumentParser()
    add_zenoh_arguments(parser)
    args = parser.parse_args(
        ["--tls-root-ca", str(pems["ca"]), "--tls-certificate", str(pems["cert"]),
         "--tls-private-key", str(pems["key"]), "--no-tls-verify-name"]
    )  # fmt: skip
    from_flags = zenoh_settings_from_args(args)
    assert from_flags.tls_certificate == pems["cert"] and from_flags.tls_verify_name is False
    environ = {
        "BATON_TLS_ROOT_CA": str(pems["ca"]),
        "BATON_TLS_CERTIFICATE": str(pems["cert"]),
        "BATON_TLS_PRIVATE_KEY": str(pems["key"]),
    }
    assert load_one(ZenohSettings, environ=environ).tls_private_key == pems["key"]
    file = tmp_path / "settings.yaml"
    file.write_text(f"tls_root_ca: {pems['ca']}\n", encoding="utf-8")
    assert load_one(ZenohSettings, environ={}, settings_file=file).tls_root_ca == pems["ca"]


def test_a_key_another_user_owns_is_said_to_be_unreadable(pems: dict[str, Path]) -> None:
    """A root-owned 0600 key read by the image's own user (the compose situation) passed the
    check and failed as 'cannot open a Zenoh session ... a refused certificate' (operator
    trial): the settings say whose read access is missing. Run as another user for real."""
    import os
    import shutil
    import subprocess
    import sys

    if os.getuid() != 0 or shutil.which("setpriv") is None:
        pytest.skip("needs root and setpriv to read the key as another user")
    pems["key"].chmod(0o600)
    for path in (pems["ca"], pems["cert"]):
        path.chmod(0o644)
    for folder in (pems["key"].parent, *pems["key"].parents):
        if folder == Path("/"):
            break
        folder.chmod(folder.stat().st_mode | 0o005)  # the other user may walk to the files
    code = (
        "from baton.settings import ZenohSettings, load_one\n"
        f"load_one(ZenohSettings, environ={{}}, flags={{'tls_root_ca': {str(pems['ca'])!r}, "
        f"'tls_certificate': {str(pems['cert'])!r}, 'tls_private_key': {str(pems['key'])!r}}})\n"
    )
    done = subprocess.run(
        ["setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups", sys.executable, "-c", code],
        capture_output=True, text=True, timeout=60, check=False, cwd=Path(__file__).parents[1],
        env={**os.environ, "PYTHONPATH": str(Path(__file__).parents[1])},
    )  # fmt: skip
    assert done.returncode != 0
    assert "is not readable by this process's user (uid" in done.stderr, done.stderr
