#!/usr/bin/env bash
# Startup cost of a CLI command in fresh processes: CPU ms (user + system,
# from the kernel's accounting of each child) and peak RSS. Alternates the
# given binaries run by run, so a load change on a shared machine hits all
# alike, and prints medians.
#   tests/bench/startup.sh RUNS NADIR_CLI [NADIR_CLI ...] [-- ARGS]   (ARGS: --help)
# e.g. tests/bench/startup.sh 21 /tmp/base/nadir-cli build/bin/nadir-cli
set -euo pipefail
exec python3 - "$@" <<'EOF_PY'
import os, statistics, subprocess, sys
runs, rest = int(sys.argv[1]), sys.argv[2:]
args = ["--help"]
if "--" in rest:
    i = rest.index("--")
    rest, args = rest[:i], rest[i + 1:]
cpu = {b: [] for b in rest}
rss = {b: [] for b in rest}
for _ in range(runs):
    for b in rest:
        p = subprocess.Popen([b] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, ru = os.wait4(p.pid, 0)
        if status != 0:
            sys.exit(f"{b}: exit status {status}")
        cpu[b].append((ru.ru_utime + ru.ru_stime) * 1e3)
        rss[b].append(ru.ru_maxrss / 1024)  # KiB -> MiB
load = os.getloadavg()[0]
for b in rest:
    libs = subprocess.run(["ldd", b], capture_output=True, text=True).stdout.count("=>")
    print(f"{b} {' '.join(args)}: {runs} runs, median {statistics.median(cpu[b]):.1f} ms CPU, "
          f"{statistics.median(rss[b]):.1f} MiB RSS, {libs} shared libraries (load average {load:.1f})")
EOF_PY
