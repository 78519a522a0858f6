#!/usr/bin/env bash
# Installs the Debian 12 packages biofsi needs, and only those missing.
# Idempotent and quiet when nothing is missing. Usage: deps.sh [demo|bench]
#   demo   what building and plotting need (make demo): no formatter, no VTK reader for the tests
#   bench  everything, plus the reference codes of make bench (Palabos, MPI)
set -euo pipefail
pkgs=(cmake g++ make git libeigen3-dev libgsl-dev libboost-math-dev libboost-program-options-dev
      libgtest-dev libfccp-dev libfmt-dev python3 python3-matplotlib python3-numpy)
# make test's own tools: the style check (architecture.format) and the VTK cross-check (tests/io).
[[ "${1:-}" == demo ]] || pkgs+=(clang-format-14 python3-vtk9)
[[ "${1:-}" == bench ]] && pkgs+=(libplb-dev libopenmpi-dev openmpi-bin libtinyxml-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0
echo "make deps: installing ${missing[*]}"
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
echo "make deps: reading the package lists (apt-get update)"
$sudo apt-get update -qq
# One progress line: the count of packages set up so far (with their dependencies);
# pipefail (above) still stops on a failed install.
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}" |
  awk '/^Setting up/ { n++; printf "\rmake deps: %d packages set up", n; fflush() } END { if (n) print "" }'
