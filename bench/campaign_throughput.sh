#!/usr/bin/env bash
# Campaign throughput (bench/README.md): the same two-case campaign run as 1 case x 2 threads and as
# 2 cases x 1 thread, alternating, REPEATS times each; prints each campaign's wall time. Run it on an
# idle machine from the repository root: bench/campaign_throughput.sh [REPEATS] [SFRDEM]
set -euo pipefail
repeats=${1:-3}
sfrdem=${2:-build/sfrdem}
work=results/campaign-throughput
mkdir -p "$work"
# examples/couette-small.json, 12 tau of shear, nothing written but the results, seeds 1 and 2.
/usr/bin/python3 - "$work/campaign.json" <<'PY'
import json, sys
base = json.load(open("examples/couette-small.json"))
base["shear"]["duration"] = 12
base["measure"].update({"window_start": 4, "window_end": 12, "write_snapshots": False})
base["output"] = {"checkpoint_every": 0, "dump_every": 0, "vtk_every": 0}
json.dump({"campaign": "throughput", "description": "two small Couette wedges, 2 x 1 against 1 x 2",
           "base": base, "vary": {"seed": [1, 2]}}, open(sys.argv[1], "w"), indent=1)
PY
for rep in $(seq "$repeats"); do
  for form in "1 2" "2 1"; do
    set -- $form
    out="$work/jobs$1-threads$2-repeat$rep"
    rm -rf "$out"
    start=$(date +%s.%N)
    SFRDEM_SCRIPTS=/nonexistent "$sfrdem" sweep "$work/campaign.json" --jobs "$1" --threads "$2" --throughput 1e7 \
      --out "$out" > "$out.log" 2>&1
    end=$(date +%s.%N)
    echo "--jobs $1 --threads $2, repeat $rep: $(/usr/bin/python3 -c "print(f'{$end - $start:.1f}')") s"
  done
done
