#!/usr/bin/env bash
# Cold-process figures of `nadir-cli analyze`: each run is a fresh process,
# as an operator's or a script's call is. Alternates the given binaries run
# by run (so a load change on a shared machine hits both alike) and prints
# the medians of timings_ms (total = the analysis stages, load = read +
# parse, both wall clock; total_cpu where the binary reports it).
#   tests/bench/cold_cli.sh CLOUD_FILE RUNS NADIR_CLI [NADIR_CLI ...]
# e.g. a baseline build against this one:
#   tests/bench/cold_cli.sh cloud.ply 9 /tmp/base/build/bin/nadir-cli build/bin/nadir-cli
set -euo pipefail
file=$1 runs=$2
shift 2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for ((k = 0; k < runs; k++)); do
  i=0
  for cli in "$@"; do
    "$cli" analyze "$file" --json - 2>/dev/null |
      python3 -c 'import json,sys; t=json.load(sys.stdin)["timings_ms"]; print(t.get("total",0), t.get("total_cpu",-1), t.get("load",0))' \
        >>"$tmp/$i"
    i=$((i + 1))
  done
done
i=0
for cli in "$@"; do
  python3 - "$tmp/$i" "$cli" <<'EOF'
import statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
med = [statistics.median(c) for c in zip(*rows)]
cpu = f"{med[1]:.2f}" if med[1] >= 0 else "n/a"
print(f"{sys.argv[2]}: {len(rows)} runs, median timings_ms.total {med[0]:.2f} (wall), "
      f"total_cpu {cpu}, load {med[2]:.1f} (wall)")
EOF
  i=$((i + 1))
done
