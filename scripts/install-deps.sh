#!/usr/bin/env bash
# Install the Debian packages catana needs that are missing; nothing else.
# Usage: scripts/install-deps.sh [extra-package ...]
set -euo pipefail
packages=(cmake make gcc pkg-config libgsl-dev liblapacke-dev libopenblas-dev libcjson-dev libcmocka-dev "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing missing Debian packages: ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
