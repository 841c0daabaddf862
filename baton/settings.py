"""Settings of Baton processes: validated pydantic models filled from flags, environment and a file.

Every process is configured the same way, in this order of precedence (highest first):

1. command-line flags that were actually given;
2. environment variables ``BATON_<FIELD>`` (``BATON_CONNECT=tcp/10.0.0.2:7447``; list fields
   take a comma-separated list or a JSON array);
3. a settings file (YAML or JSON, one flat mapping of field names), named by ``--settings FILE``
   or ``BATON_SETTINGS``;
4. the model's defaults.

The values are validated once, at start-up: a wrong type, an unknown key in the file or an
impossible value stops the process with a :class:`SettingsError` naming the field, the value
and where it came from. Environment variables that match no field are ignored (other tools
share the ``BATON_`` prefix, e.g. ``BATON_CACHE``; every ``baton`` command warns of a variable
no Baton process reads: ``baton.cli.environment``).
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar, get_origin

import yaml
from pydantic import AfterValidator, BaseModel, ConfigDict, Field, ValidationError, model_validator

from baton.schemas.errors import BatonError
from baton.schemas.keys import Prefix

ENV_PREFIX = "BATON_"
SETTINGS_FILE_ENV = "BATON_SETTINGS"

Mode = Literal["peer", "client", "router"]

DEFAULT_SCENE = "vito"
"""The scene a command uses when none is given (``--scene``, ``BATON_SCENE``, the settings
file): the one shipped scene, which binds the shipped databases. A grasp database names no
scene (``contracts/db-yaml.md``), so this is the one place the default is written.
``baton serve`` without a scene plans semantically only."""


class SettingsError(BatonError):
    """Settings that fail validation at start-up (flag, environment variable or file)."""

    code = "invalid_request"


_PORTED = ("tcp", "udp", "tls", "quic", "ws")
"""Protocols whose address is HOST:PORT."""


def _endpoint(endpoint: str) -> str:
    proto, sep, address = endpoint.partition("/")
    if not sep or not proto or not address:
        raise ValueError(f"endpoint {endpoint!r} must be PROTOCOL/ADDRESS, e.g. tcp/127.0.0.1:7447")
    if proto in _PORTED:
        # Zenoh's metadata and config (?... #...) follow the address
        host, colon, port = address.split("?", 1)[0].split("#", 1)[0].rpartition(":")
        if not colon or not host or not port.isdigit() or int(port) > 65535:
            raise ValueError(
                f"endpoint {endpoint!r}: a {proto} address is HOST:PORT with a port from 0 to "
                f"65535, e.g. {proto}/127.0.0.1:7447 (it read {port!r} as the port)"
            )
    return endpoint


Endpoint = Annotated[str, AfterValidator(_endpoint)]


class SettingsModel(BaseModel):
    """Base of settings models: unknown keys are errors, values are immutable once loaded."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class ZenohSettings(SettingsModel):
    """How a Baton process joins Zenoh; shared by every ``baton`` command that talks to Zenoh."""

    mode: Mode | None = None
    """``peer``, ``client`` or ``router``; unset keeps the config file's (Zenoh's default: peer)."""
    listen: list[Endpoint] = Field(default_factory=list)
    connect: list[Endpoint] = Field(default_factory=list)
    config: Path | None = None
    """A Zenoh JSON5 configuration file, applied first; the other settings override it."""
    prefix: Prefix = "baton"
    """Key prefix of one robot cell: ``PREFIX/plan``, ``PREFIX/plans/semantic``, ..."""
    multicast: bool = False
    """Multicast scouting; off unless asked for (explicit endpoints are the norm)."""
    tls_root_ca: Path | None = None
    """PEM file of the CA that signed the router's (and every peer's) certificate; needed for
    ``tls/...`` endpoints. Unset: no TLS settings are written (loopback peers, the demo)."""
    tls_certificate: Path | None = None
    """PEM certificate of this process (mutual TLS); its common name is the role the router's
    access control grants rights to (``deploy/zenohd.json5``)."""
    tls_private_key: Path | None = None
    """PEM (PKCS#8) private key of ``tls_certificate``."""
    tls_verify_name: bool = True
    """Check that the router's certificate names the host dialled (``verify_name_on_connect``)."""
    username: str | None = Field(default=None, min_length=1, max_length=128)
    """Zenoh user/password authentication (``transport/auth/usrpwd``), with ``password_file``."""
    password_file: Path | None = None
    """A file holding the password of ``username`` (never the password itself in a flag)."""
    router_wait_s: Annotated[float, Field(ge=0.0, le=1e9)] = 0.0
    """Long-running commands (``serve``, ``execute``, ``viewer``) in client mode: how long to
    wait at start for a router that is not up yet, retrying (0: fail at once, exit 1, as a
    process under compose's ``restart`` may)."""

    @model_validator(mode="after")
    def _security_files(self) -> ZenohSettings:
        if (self.tls_certificate is None) != (self.tls_private_key is None):
            raise ValueError("tls_certificate and tls_private_key must be given together")
        if self.tls_certificate is not None and self.tls_root_ca is None:
            raise ValueError("tls_certificate needs tls_root_ca (the CA that signs the cell)")
        if (self.username is None) != (self.password_file is None):
            raise ValueError("username and password_file must be given together")
        for name in ("tls_root_ca", "tls_certificate", "tls_private_key", "password_file"):
            path = getattr(self, name)
            if path is None:
                continue
            if not Path(path).is_file():
                raise ValueError(f"{name} {str(path)!r} is not a file")
            if not os.access(path, os.R_OK):  # a key owned by another user, mode 0600
                raise ValueError(
                    f"{name} {str(path)!r} is not readable by this process's user (uid "
                    f"{os.getuid()}): give that user read access (e.g. chown the key to it)"
                )
        return self


M = TypeVar("M", bound=BaseModel)


def _is_list_field(model: type[BaseModel], name: str) -> bool:
    annotation = model.model_fields[name].annotation
    return get_origin(annotation) in (list, tuple, set)


def _parse_env_value(raw: str, as_list: bool) -> Any:
    if not as_list:
        return raw
    text = raw.strip()
    if text.startswith("["):
        try:
            return json.loads(text)
        except json.JSONDecodeError as exc:
            raise SettingsError(f"cannot parse JSON list {raw!r}: {exc}") from exc
    return [part.strip() for part in text.split(",") if part.strip()]


def read_settings_file(path: Path) -> dict[str, Any]:
    """The flat mapping of a YAML/JSON settings file (empty file: empty mapping)."""
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise SettingsError(f"cannot read settings file {path}: {exc.strerror}") from exc
    except yaml.YAMLError as exc:
        raise SettingsError(f"settings file {path} is not valid YAML/JSON: {exc}") from exc
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise SettingsError(f"settings file {path} must hold a mapping of setting names to values")
    return {str(k): v for k, v in data.items()}


def load_settings(
    models: Sequence[type[BaseModel]],
    *,
    flags: Mapping[str, Any] | None = None,
    environ: Mapping[str, str] | None = None,
    settings_file: Path | None = None,
    ignore_unknown_file_keys: bool = False,
) -> list[BaseModel]:
    """Build one instance of each model from flags, environment and file (see module doc).

    ``flags`` holds only the options the user gave (``None`` values are dropped). A key goes
    to every model that declares a field of that name; a file key that no model declares is
    an error listing the valid keys, unless ``ignore_unknown_file_keys`` (a command reading a
    file written for another, e.g. ``baton plan`` with ``baton serve``'s file).
    """
    environ = os.environ if environ is None else environ
    fields = {name for model in models for name in model.model_fields}
    sources: dict[str, tuple[Any, str]] = {}

    if settings_file is None and environ.get(SETTINGS_FILE_ENV):
        settings_file = Path(environ[SETTINGS_FILE_ENV])
    if settings_file is not None:
        data = read_settings_file(settings_file)
        unknown = sorted(set(data) - fields)
        if ignore_unknown_file_keys:
            data = {k: v for k, v in data.items() if k in fields}
        elif unknown:
            raise SettingsError(
                f"settings file {settings_file}: unknown setting(s) {', '.join(unknown)}; "
                f"known: {', '.join(sorted(fields))}"
            )
        for key, value in data.items():
            sources[key] = (value, f"settings file {settings_file}")

    for model in models:
        for name in model.model_fields:
            env_name = ENV_PREFIX + name.upper()
            if env_name in environ:
                value = _parse_env_value(environ[env_name], _is_list_field(model, name))
                sources[name] = (value, f"environment variable {env_name}")

    for key, value in (flags or {}).items():
        if value is None:
            continue
        if key not in fields:
            raise SettingsError(f"unknown setting {key!r}; known: {', '.join(sorted(fields))}")
        sources[key] = (value, f"flag --{key.replace('_', '-')}")

    built: list[BaseModel] = []
    for model in models:
        values = {k: v for k, (v, _) in sources.items() if k in model.model_fields}
        try:
            built.append(model.model_validate(values))
        except ValidationError as exc:
            problems = []
            for err in exc.errors():
                if not err["loc"]:  # a model validator: a rule across fields
                    problems.append(f"{model.__name__}: {err['msg']}")
                    continue
                name = str(err["loc"][0])
                origin = sources.get(name, (None, "default"))[1]
                shown = sources[name][0] if name in sources else "(missing)"
                problems.append(f"{name}={shown!r} from {origin}: {err['msg']}")
            raise SettingsError("invalid settings: " + "; ".join(problems)) from exc
    return built


def load_one(model: type[M], **kwargs: Any) -> M:
    """:func:`load_settings` for a single model."""
    (built,) = load_settings([model], **kwargs)
    assert isinstance(built, model)
    return built
