#!/bin/sh
# `cmake --install` into a fresh prefix, then as a user of the installed package would: a project of
# its own finds sfrdem with find_package and links sfrdem::engine and sfrdem::io (and checks a
# collision's physics), and the installed program, run from elsewhere, finds its plot scripts, the
# Python package they import and its presets under the prefix, with no path into the sources or the
# build folder.
# Usage: check_install.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$work/consumer-configure.log"
cmake --build "$work/consumer" -j 2 > "$work/consumer-build.log"
"$work/consumer/two_spheres" "$work"

cd "$work"
"$prefix/bin/sfrdem" --version | tee "$work/version.txt"
grep -qF "plot scripts: $prefix/share/sfrdem/scripts" "$work/version.txt"
for script in couette/plot_couette.py silo/plot_silo.py studies/plot_speed_accuracy.py; do
  test -f "$prefix/share/sfrdem/scripts/$script"
done
# It plots with them: a second-long silo, with no user site-packages (where tools/setup.sh points at
# the sources), so that the scripts find the package (sfrdem.plotting) only where the program puts it.
if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  cat > "$work/silo.json" << 'EOF'
{"scenario": "silo", "time": {"dt": 2e-4}, "geometry": {"half_width": 5, "depth": 3, "orifice_half_width": 1.5},
 "particles": {"count": 150}, "packing": {"method": "generate", "generate": {"fraction": 0.34}, "settle_ke": 1e-4},
 "drain": {"duration": 3},
 "measure": {"window_start": 1, "window_end": 3, "blocks": 2, "snapshot_every": 0.5, "heights": [1.5, 3],
             "width_heights": [1, 2, 3], "write_snapshots": false}}
EOF
  env -u PYTHONPATH -u SFRDEM_SCRIPTS PYTHONNOUSERSITE=1 "$prefix/bin/sfrdem" run "$work/silo.json" --out "$work/silo" \
    --threads 1 > "$work/silo.log" 2>&1
  test -s "$work/silo/comparison_profiles.png"
  if [ -e "$work/silo/plots.log" ]; then cat "$work/silo/plots.log" >&2; exit 1; fi
fi
# The installed campaigns find their presets by their relative paths, as in the sources.
"$prefix/bin/sfrdem" sweep "$prefix/share/sfrdem/campaigns/friction-sweep-fast.json" --dry-run --throughput 1e7 \
  > "$work/dry-run.txt"
grep -q "every case is valid" "$work/dry-run.txt"
if strings "$prefix/bin/sfrdem" | grep -qF "$source/"; then
  echo "the installed program holds a path into the sources" >&2
  exit 1
fi
echo "install check passed"
