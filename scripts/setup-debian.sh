#!/usr/bin/env bash
# Installs the Debian 12 packages rumex builds against, only those that are missing,
# so that on a prepared machine this takes well under a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  coinor-libipopt-dev   # Ipopt 3.11.9 with MUMPS: the NLP solver
  libeigen3-dev         # dense linear algebra in tests and the runtime
  libsuitesparse-dev    # AMD + LDL: rumex's sparse LDL^T under Ipopt (runtime/linsolve)
  libfmt-dev            # formatting of generated C and reports
  catch2                # unit tests (single header catch2/catch.hpp)
  libcli11-dev          # the rumex command line: subcommands, typed options, --help
  nlohmann-json3-dev    # plan.json / metrics.json / GeoJSON
  libproj-dev           # GeoJSON lon/lat <-> local metres (UTM zone of the field)
)
# Optional tools, after the packages: scripts that want them add them here.
packages+=("$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: missing packages and not root; run as root or install: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
