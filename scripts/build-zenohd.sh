#!/usr/bin/env bash
# Builds the real Zenoh router (zenohd, same version as the Python binding) once into a
# cache outside the repository and prints its path. Reused on later runs.
set -euo pipefail
VERSION="${ZENOHD_VERSION:-1.10.2}"
CACHE="${BATON_CACHE:-$HOME/.cache/baton}/zenohd-$VERSION"
BIN="$CACHE/bin/zenohd"
if [ -x "$BIN" ] && "$BIN" --version 2>/dev/null | grep -q "$VERSION"; then
  echo "$BIN"
  exit 0
fi
mkdir -p "$CACHE"
echo "building zenohd $VERSION into $CACHE (takes several minutes once)" >&2
cargo install zenohd --version "$VERSION" --locked --root "$CACHE" >&2
"$BIN" --version >&2
echo "$BIN"
