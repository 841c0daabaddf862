"""TLS plus Zenoh user/password authentication, the alternative to mutual TLS: the real
zenohd with a TLS listener (server certificate only) and a dictionary of users; a `baton`
process connects with ``username`` + ``password_file``, a wrong or missing password cannot."""

from __future__ import annotations

from pathlib import Path

import pytest
import zenoh

from baton.settings import ZenohSettings
from baton.zenoh_config import build_config
from tests.secure_util import make_certs
from tests.zenoh_util import free_port, zenohd

pytestmark = pytest.mark.zenohd


def test_user_password_over_tls(tmp_path: Path) -> None:
    certs = make_certs(tmp_path / "certs", "router")
    (tmp_path / "users.txt").write_text("planner:s3cret\n", encoding="utf-8")
    port = free_port()
    endpoint = f"tls/127.0.0.1:{port}"
    config = tmp_path / "router.json5"
    config.write_text(
        f"""{{
  mode: "router",
  listen: {{ endpoints: ["{endpoint}"] }},
  scouting: {{ multicast: {{ enabled: false }} }},
  transport: {{
    link: {{ protocols: ["tls"], tls: {{
      root_ca_certificate: "{certs}/ca.pem",
      listen_certificate: "{certs}/router.pem",
      listen_private_key: "{certs}/router.key",
    }} }},
    auth: {{ usrpwd: {{ dictionary_file: "{tmp_path}/users.txt" }} }},
  }},
}}""",
        encoding="utf-8",
    )
    good, bad = tmp_path / "good", tmp_path / "bad"
    good.write_text("s3cret\n", encoding="utf-8")
    bad.write_text("guess\n", encoding="utf-8")

    def settings(**auth: object) -> ZenohSettings:
        return ZenohSettings.model_validate(
            {"mode": "client", "connect": [endpoint], "tls_root_ca": certs / "ca.pem", **auth}
        )

    with zenohd(port, config=config):
        with zenoh.open(build_config(settings(username="planner", password_file=good))) as s:
            assert s.info.routers_zid()
        for auth in ({"username": "planner", "password_file": bad}, {}):
            with pytest.raises(zenoh.ZError):
                zenoh.open(build_config(settings(**auth)))
