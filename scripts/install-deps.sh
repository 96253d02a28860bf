#!/usr/bin/env bash
# Installs the Debian packages the build needs. Idempotent: it asks apt only for
# what is missing, and runs `apt-get update` only when something is missing.
set -euo pipefail

PACKAGES=(
  cmake g++ make pkg-config ccache
  libboost-dev libcgal-dev libgmp-dev libmpfr-dev
  libcli11-dev nlohmann-json3-dev libstb-dev libpolyclipping-dev libglpk-dev
  libgtest-dev libgmock-dev libbenchmark-dev libgeos-dev
  chromium
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  python3-skbuild python3-setuptools python3-wheel python3-pip python3-venv
  python3-shapely python3-pil parallel
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
