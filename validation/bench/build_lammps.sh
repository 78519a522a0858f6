#!/usr/bin/env bash
# Builds a LAMMPS with pair_style dpd for `make bench LAMMPS=DIR/build/lmp`:
# Debian's `lammps` package lacks DPD-BASIC, its source package builds with it.
# usage: validation/bench/build_lammps.sh [DIR]   (default /tmp/biofsi-lammps; needs root for apt)
# Adds a deb-src entry in its own file (/etc/apt/sources.list.d/biofsi-src.sources), installs the
# build's missing packages (libopenmpi-dev among them), fetches the
# source with apt-get source, configures DPD-BASIC + OPENMP + MPI at -O3 -march=native and builds lmp.
# Rerunning skips the steps already done. On Debian 12 the source package is LAMMPS 20220106.
# It prints the path to pass as LAMMPS=.
set -euo pipefail
dir=${1:-/tmp/biofsi-lammps}
mkdir -p "$dir"
cd "$dir"
sources=/etc/apt/sources.list.d/biofsi-src.sources
if [[ ! -f $sources ]]; then
  cat > "$sources" <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  apt-get update -qq
fi
# The packages the build needs, installed when missing (as .ci/deps.sh does). Checked by
# package, not by `command -v mpicxx`: an mpicxx without libopenmpi-dev's headers makes CMake's
# FindMPI fail. dpkg-dev: apt-get source unpacks with dpkg-source.
pkgs=(cmake g++ make dpkg-dev libopenmpi-dev openmpi-bin)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "build_lammps.sh: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi
src=$(find . -maxdepth 1 -type d -name 'lammps-*' | head -1)
if [[ -z $src ]]; then
  apt-get source -qq lammps
  src=$(find . -maxdepth 1 -type d -name 'lammps-*' | head -1)
fi
mkdir -p build
cd build
# Configured means a Makefile: a failed configure also leaves CMakeCache.txt, with FindMPI's
# NOTFOUND results cached, so that cache is dropped and the configure rerun.
if [[ ! -f Makefile ]]; then
  rm -f CMakeCache.txt
  cmake "../$src/cmake" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O3 -march=native -DNDEBUG" -DBUILD_MPI=yes -DBUILD_OMP=yes \
    -DPKG_DPD-BASIC=yes -DPKG_OPENMP=yes -DBUILD_SHARED_LIBS=no -DWITH_JPEG=no -DWITH_PNG=no \
    -DWITH_FFMPEG=no -DWITH_GZIP=no > cmake.log 2>&1 \
    || { tail -20 cmake.log; echo "build_lammps.sh: configure failed (see $(pwd)/cmake.log)" >&2; exit 1; }
fi
make -j"$(nproc)" lmp > make.log
echo "build_lammps.sh: built $(pwd)/lmp (make bench LAMMPS=$(pwd)/lmp)"
