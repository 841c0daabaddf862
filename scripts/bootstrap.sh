#!/usr/bin/env bash
# Sets Baton up on a fresh machine (idempotent, fast when already done):
#   graphviz (Debian package, for `baton db graph`) and a virtual environment .venv with
#   Baton and its dev tools: all that `baton demo` (embedded Zenoh peers) needs.
# --with-router adds what the tests need on top: docker-compose (to validate compose.yaml),
#   openssl (the secure cell's certificates)
#   and the real zenohd router (built once with cargo into ~/.cache/baton, reused afterwards).
# Each long step prints a line first; pip's and cargo's own progress go to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."

with_router=0
for arg in "$@"; do
  case "$arg" in
    --with-router) with_router=1 ;;
    -h | --help)
      echo "usage: scripts/bootstrap.sh [--with-router]" >&2
      exit 0
      ;;
    *)
      echo "bootstrap: unknown option '$arg' (valid: --with-router)" >&2
      exit 2
      ;;
  esac
done

need_apt=()
command -v dot >/dev/null 2>&1 || need_apt+=(graphviz)
if [ "$with_router" = 1 ]; then
  command -v docker-compose >/dev/null 2>&1 || need_apt+=(docker-compose)
  # scripts/make-certs.sh (the secure cell's certificates, made by its tests) uses openssl
  command -v openssl >/dev/null 2>&1 || need_apt+=(openssl)
fi
if [ ${#need_apt[@]} -gt 0 ]; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    echo "bootstrap: installing ${need_apt[*]} (apt-get)" >&2
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}" >/dev/null
  else
    echo "bootstrap: please install ${need_apt[*]} (graphviz is needed for 'baton db graph')" >&2
  fi
fi

PY="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  echo "bootstrap: creating .venv with $("$PY" --version 2>&1)" >&2
  "$PY" -m venv .venv
fi
stamp=.venv/.baton-installed
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
  echo "bootstrap: installing Baton and its dev tools into .venv (pip, ~1 GB the first time)" >&2
  .venv/bin/python -m pip install -q --upgrade pip >&2
  .venv/bin/python -m pip install --progress-bar on -e '.[dev]' >&2
  touch "$stamp"
fi

if [ "$with_router" = 1 ]; then
  echo "bootstrap: the zenohd router (scripts/build-zenohd.sh)" >&2
  scripts/build-zenohd.sh >/dev/null
fi
echo "bootstrap: done" >&2
