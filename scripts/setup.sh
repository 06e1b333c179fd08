#!/usr/bin/env bash
# Installs every Debian package the build and the tests need (idempotent), then configures and
# builds into build/. The single place where dependencies are listed: add new ones here.
#
#   scripts/setup.sh [--no-build] [--build-dir DIR] [--portable] [--paraview]
#
#   --portable   build without -march=native (binaries that run on any x86-64)
#   --paraview   also install ParaView with pvpython and a virtual X server (about 1 GB: not
#                needed to build, test or run; for looking at the VTK output, the `long` test
#                that renders it offscreen, and docs/tutorial.md)
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$here/build"
do_build=1
with_paraview=0
cmake_extra=()
while (($#)); do
  case "$1" in
    --no-build) do_build=0 ;;
    --build-dir) build_dir=$2; shift ;;
    --portable) cmake_extra+=(-DAEROELASTIC_NATIVE=OFF) ;;
    --paraview) with_paraview=1 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

packages=(
  cmake g++ make pkg-config
  libeigen3-dev            # dense and sparse linear algebra
  libsuitesparse-dev       # CHOLMOD / UMFPACK sparse factorizations
  libopenblas0-serial      # optimised single-threaded BLAS/LAPACK under CHOLMOD (4x faster than reference BLAS)
  libspectra-dev           # shift-invert Lanczos eigen-solver
  cyclonedds-dev cyclonedds-tools   # DDS C API and idlc
  libddsc0debian           # Cyclone DDS runtime with the DDS Security plugins (libdds_security_auth/_ac/_crypto.so)
  openssl                  # throwaway CA, certificates, signed governance/permissions (scripts/make_security.sh)
  fastddsgen               # a second IDL compiler: the bus IDL is standard IDL (tests/transport/check_idl.sh)
  libtomlplusplus-dev      # TOML case files
  nlohmann-json3-dev       # JSON (summary.json, standalone results)
  libcli11-dev             # command lines of the nodes and tools
  libgtest-dev libgmock-dev libbenchmark-dev
  libgmsh-dev              # unstructured quad meshes of the wing
  gnuplot-nox              # post-processing plots
  jq                       # the scripts read summary.json with a JSON parser (flutter_sweep.sh, bench_coupled.sh)
  python3                  # scripts/lco_table.py, scripts/bench_fluid.sh, scripts/include_root.py
  clang libclang-rt-dev    # libFuzzer targets (tests/fuzz, scripts/fuzz.sh; -fsanitize=fuzzer)
  iproute2 procps          # two-host test (network namespaces), process control
  tcpdump                  # two-host test: the secure run's veth traffic carries no payload in clear
  clang-format             # scripts/format.sh: the C++ style (.clang-format)
  openmpi-bin libopenmpi-dev   # the fluid node over MPI ranks (optional at build time: -DAEROELASTIC_MPI=OFF)
)
# Optional (--paraview): ParaView for the VTK output (flow.pvd, wing.pvd, structure_modes.vtu);
# pvpython renders offscreen under the virtual X server (xvfb-run).
optional_paraview=(paraview python3-paraview xvfb xauth libgl1-mesa-dri)
if ((with_paraview)); then packages+=("${optional_paraview[@]}"); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if ((do_build)); then
  cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${cmake_extra[@]}"
  cmake --build "$build_dir" -j "$(nproc)"
fi
