#!/usr/bin/env bash
# Builds the real Zenoh router (zenohd, same version as the Python binding) once into a
# cache outside the repository and prints its path. Reused on later runs.
# Only the tests and a routed deployment need it (`scripts/bootstrap.sh --with-router`);
# `baton demo` uses embedded peers. cargo's own progress goes to stderr.
set -euo pipefail
VERSION="${ZENOHD_VERSION:-1.10.2}"
CACHE="${BATON_CACHE:-$HOME/.cache/baton}/zenohd-$VERSION"
BIN="$CACHE/bin/zenohd"
if [ -x "$BIN" ] && "$BIN" --version 2>/dev/null | grep -q "$VERSION"; then
  echo "$BIN"
  exit 0
fi
command -v cargo >/dev/null 2>&1 || {
  echo "build-zenohd: cargo is not installed (https://rustup.rs); it builds zenohd $VERSION" >&2
  exit 1
}
mkdir -p "$CACHE"
echo "build-zenohd: building zenohd $VERSION into $CACHE with cargo (about 6 minutes on 2 cores, once)" >&2
cargo install zenohd --version "$VERSION" --locked --root "$CACHE" --color never >&2
"$BIN" --version >&2
echo "$BIN"
