#!/usr/bin/env bash
# Installs bogie's build and test dependencies from Debian 12 packages (as root).
# The package list lives in scripts/deps.txt; README and .ci/run both use this script.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
pkgs=$(grep -v '^\s*#' "$here/deps.txt" | grep -v '^\s*$' | tr '\n' ' ')
missing=""
for p in $pkgs; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  echo "install-deps: installing$missing" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi
echo "install-deps: all $(echo $pkgs | wc -w) packages present" >&2
