"""A ``BATON_*`` variable no Baton process reads is said at start-up, with the setting it
was likely meant for (an outside trial's misspelt variable was ignored without a word)."""

from __future__ import annotations

import os
import subprocess

from baton.cli.environment import unknown_variables
from tests.zenoh_util import baton_argv


def test_a_misspelt_variable_is_named_with_the_setting_meant() -> None:
    (message,) = unknown_variables({"BATON_CONECT": "tcp/10.0.0.2:7447", "HOME": "/root"})
    assert message.startswith("environment variable BATON_CONECT is no Baton setting")
    assert "did you mean 'BATON_CONNECT'" in message


def test_every_process_s_settings_and_the_scripts_variables_are_known() -> None:
    environ = {
        "BATON_CONNECT": "tcp/10.0.0.2:7447",  # Zenoh's
        "BATON_COSTS": "move=1",  # the planner's
        "BATON_MAX_REPLANS": "2",  # the executor's
        "BATON_SETTINGS": "cell.yaml",
        "BATON_CACHE": "/tmp/cache",  # scripts/build-zenohd.sh
        "BATON_CERT_DAYS": "30",  # scripts/make-certs.sh
    }
    assert unknown_variables(environ) == []
    assert unknown_variables({}) == []


def test_a_command_warns_of_it_and_runs() -> None:
    env = {k: v for k, v in os.environ.items() if not k.startswith("BATON_")}
    done = subprocess.run(
        baton_argv("db", "check", "paper_fig4"),
        env=env | {"BATON_WORKER": "3"},
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "WARNING baton.cli.environment: environment variable BATON_WORKER is no Baton" in (
        done.stderr
    )
    assert "did you mean 'BATON_WORKERS'" in done.stderr
