"""Settings from flags, BATON_* variables and a file; the Zenoh config they build."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from baton.service.node import NodeSettings
from baton.settings import SettingsError, ZenohSettings, load_one, load_settings
from baton.zenoh_config import build_config


def _get(config, key: str):
    return json.loads(config.get_json(key))


def test_precedence_flags_over_environment_over_file_over_defaults(tmp_path: Path, fig4_path):
    settings_file = tmp_path / "baton.yaml"
    settings_file.write_text(
        f"db: {fig4_path}\nprefix: from-file\nworkers: 2\nconnect: [tcp/10.0.0.1:7447]\n"
    )
    environ = {"BATON_PREFIX": "from-env", "BATON_CONNECT": "tcp/a:1, tcp/b:2", "BATON_CACHE": "x"}
    zs, ns = load_settings(
        [ZenohSettings, NodeSettings],
        flags={"prefix": "from-flag", "mode": None},
        environ=environ,
        settings_file=settings_file,
    )
    assert zs.prefix == ns.prefix == "from-flag"
    assert zs.connect == ["tcp/a:1", "tcp/b:2"]
    assert ns.workers == 2 and ns.db == fig4_path
    assert zs.mode is None and zs.multicast is False and ns.cartesian_workers == 1


def test_settings_file_from_the_environment_and_json_lists(tmp_path: Path, fig4_path):
    settings_file = tmp_path / "baton.json"
    settings_file.write_text(json.dumps({"db": str(fig4_path), "reload": False}))
    environ = {"BATON_SETTINGS": str(settings_file), "BATON_LISTEN": '["tcp/127.0.0.1:1"]'}
    zs, ns = load_settings([ZenohSettings, NodeSettings], environ=environ)
    assert zs.listen == ["tcp/127.0.0.1:1"] and ns.reload is False


def test_unknown_file_key_lists_the_known_ones(tmp_path: Path):
    settings_file = tmp_path / "baton.yaml"
    settings_file.write_text("prefx: baton\n")
    with pytest.raises(SettingsError, match=r"unknown setting\(s\) prefx; known: .*prefix"):
        load_one(ZenohSettings, environ={}, settings_file=settings_file)
    zs = load_settings(
        [ZenohSettings], environ={}, settings_file=settings_file, ignore_unknown_file_keys=True
    )[0]
    assert zs == ZenohSettings()


@pytest.mark.parametrize(
    ("environ", "match"),
    [
        ({"BATON_WORKERS": "zero"}, r"workers='zero' from environment variable BATON_WORKERS"),
        ({"BATON_WORKERS": "0"}, r"workers='0' .* greater than or equal to 1"),
        ({"BATON_DB": "/no/such.db"}, r"db='/no/such.db' .* does not point to a file"),
        ({"BATON_PREFIX": "a/*/b"}, r"prefix .*no wildcards"),
        ({"BATON_MODE": "hub"}, r"mode='hub'"),
        ({"BATON_CONNECT": "localhost:7447"}, r"must be PROTOCOL/ADDRESS"),
        ({}, r"db='\(missing\)'"),
    ],
)
def test_invalid_values_name_field_value_and_source(environ, match):
    with pytest.raises(SettingsError, match=match):
        load_settings([ZenohSettings, NodeSettings], environ=environ)


def test_bad_settings_files(tmp_path: Path):
    for text, match in [("[1, 2]", "must hold a mapping"), ("a: [", "not valid YAML")]:
        path = tmp_path / "s.yaml"
        path.write_text(text)
        with pytest.raises(SettingsError, match=match):
            load_one(ZenohSettings, environ={}, settings_file=path)
    with pytest.raises(SettingsError, match="cannot read settings file"):
        load_one(ZenohSettings, environ={}, settings_file=tmp_path / "missing.yaml")


def test_build_config_sets_endpoints_mode_and_turns_multicast_off(tmp_path: Path):
    config = build_config(
        ZenohSettings(mode="client", connect=["tcp/127.0.0.1:7447"], listen=["tcp/127.0.0.1:0"])
    )
    assert _get(config, "mode") == "client"
    assert _get(config, "connect/endpoints") == ["tcp/127.0.0.1:7447"]
    assert _get(config, "listen/endpoints") == ["tcp/127.0.0.1:0"]
    assert _get(config, "scouting/multicast/enabled") is False
    assert _get(build_config(ZenohSettings(multicast=True)), "scouting/multicast/enabled")


def test_build_config_applies_the_file_first(tmp_path: Path):
    path = tmp_path / "zenoh.json5"
    path.write_text(
        '{ mode: "router", listen: { endpoints: ["tcp/127.0.0.1:7999"] },'
        " scouting: { multicast: { enabled: true } } }"
    )
    config = build_config(ZenohSettings(config=path))
    assert _get(config, "mode") == "router"
    assert _get(config, "listen/endpoints") == ["tcp/127.0.0.1:7999"]
    assert _get(config, "scouting/multicast/enabled") is False
    config = build_config(ZenohSettings(config=path, mode="peer", listen=["tcp/127.0.0.1:1"]))
    assert _get(config, "mode") == "peer"
    assert _get(config, "listen/endpoints") == ["tcp/127.0.0.1:1"]
    bad = tmp_path / "bad.json5"
    bad.write_text("{ mode: ")
    with pytest.raises(SettingsError, match="cannot load Zenoh config"):
        build_config(ZenohSettings(config=bad))
