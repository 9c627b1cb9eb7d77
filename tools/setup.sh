#!/usr/bin/env bash
# Sets up sfrdem on a fresh Debian 12 machine and runs the small default scene:
#   1. installs every package the build, tests, benchmarks and plots need (apt; needs root or sudo;
#      Slurm and munge for the test that runs a campaign on a single-node cluster of its own);
#   2. makes the Python package importable (`import sfrdem`), builds the oneTBB that the
#      ThreadSanitizer tests link (tools/build-onetbb-tsan.sh), then configures a Release build into
#      build/ and builds it;
#   3. runs examples/couette-small.json (a 30 degree wedge of a small shear cell, about a minute on
#      2 cores; unless --no-run) and prints where its results are.
set -euo pipefail
cd "$(dirname "$0")/.."

run_scene=1
for arg in "$@"; do
  case "$arg" in
    --no-run) run_scene=0 ;;
    *) echo "usage: tools/setup.sh [--no-run]" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake git ca-certificates pkg-config
  libeigen3-dev libtbb-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libcli11-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy
  lammps
  slurmctld slurmd slurm-client munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# `import sfrdem` (python/sfrdem, the readers of results folders) for this user's Debian python3, and
# for the python3 first on PATH when that is another: a .pth file in the user's site-packages names
# the folder, so the package follows this checkout (nothing is copied).
for python in /usr/bin/python3 "$(command -v python3)"; do
  [ -x "$python" ] || continue
  # Exit status 1..3: the user's site-packages is switched off for this interpreter.
  site=$("$python" -m site --user-site) || { echo "note: $python reads no user site-packages; add $PWD/python to PYTHONPATH"; continue; }
  mkdir -p "$site"
  echo "$PWD/python" > "$site/sfrdem.pth"
done

# The oneTBB the ThreadSanitizer tests link (built from the installed version's source, fetched with
# apt: the tests then need no network). Without it everything but that test pass works, so a failure
# here is a warning; tools/run-tests.sh tries again and stops there with the reason.
tools/build-onetbb-tsan.sh > /dev/null || echo "warning: the ThreadSanitizer tests' oneTBB is not built (above); tools/run-tests.sh will try again" >&2

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"

if [ "$run_scene" -eq 1 ]; then
  ./build/sfrdem run examples/couette-small.json --out results/couette-small --force --threads "$jobs"
fi
