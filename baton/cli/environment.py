"""``BATON_*`` environment variables that no Baton process reads: said, not silently ignored.

A setting comes from a flag, a ``BATON_<FIELD>`` variable or the settings file
(``baton/settings.py``); a misspelt variable (``BATON_CONECT``) was ignored without a word,
and the process ran with the default (outside trial). Every command warns of such a
variable at start-up. A variable is Baton's when it names a field of any process's settings
(the planner's, the executor's, Zenoh's: one environment may serve them all, as in
``compose.yaml``) or one the scripts read.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping

from baton.schemas.known import did_you_mean
from baton.settings import ENV_PREFIX, SETTINGS_FILE_ENV

__all__ = ["OTHER_VARIABLES", "unknown_variables", "warn_unknown_variables"]

log = logging.getLogger(__name__)

OTHER_VARIABLES = frozenset(
    {
        SETTINGS_FILE_ENV,
        "BATON_CACHE",  # scripts/build-zenohd.sh: where zenohd is built
        "BATON_CERT_DAYS",  # scripts/make-certs.sh
        "BATON_CERT_HOSTS",
    }
)
"""``BATON_*`` variables read by something other than a settings model."""


def _setting_variables() -> set[str]:
    # imported only when a BATON_ variable is set: most runs have none, and a command's
    # start-up (``baton plan``'s whole process is a benchmark floor) pays nothing
    from baton.executor.settings import ExecutorSettings
    from baton.service.node.settings import NodeSettings
    from baton.settings import ZenohSettings

    return {
        ENV_PREFIX + name.upper()
        for model in (ZenohSettings, NodeSettings, ExecutorSettings)
        for name in model.model_fields
    }


def unknown_variables(environ: Mapping[str, str]) -> list[str]:
    """A message per ``BATON_*`` variable of ``environ`` that no Baton process reads."""
    given = sorted(k for k in environ if k.startswith(ENV_PREFIX))
    if not given:
        return []
    known = _setting_variables() | OTHER_VARIABLES
    return [
        f"environment variable {name} is no Baton setting and is ignored; "
        + did_you_mean(name, known)
        + "settings: BATON_ and a setting's name in capitals (baton serve --help lists them)"
        for name in given
        if name not in known
    ]


def warn_unknown_variables(environ: Mapping[str, str]) -> None:
    for message in unknown_variables(environ):
        log.warning("%s", message)
