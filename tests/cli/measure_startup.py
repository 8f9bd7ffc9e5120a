#!/usr/bin/env python3
"""Startup cost of a command: CPU time (user + system, wait4's per-child
rusage), peak RSS (GNU time's %M: a child forked from this Python would carry
Python's own resident set into ru_maxrss) and the shared libraries the
process initialises (LD_DEBUG=files). Prints the median of N runs.

  tests/cli/measure_startup.py [-n 15] -- build/bin/nadir-cli --help
"""
import argparse
import os
import statistics
import subprocess
import sys


def one_run(argv):
    # posix_spawn (vfork): the child does not copy this Python's page tables,
    # so its CPU time is the command's own.
    devnull = os.open(os.devnull, os.O_WRONLY)
    pid = os.posix_spawnp(argv[0], argv, os.environ,
                          file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1),
                                        (os.POSIX_SPAWN_DUP2, devnull, 2)])
    os.close(devnull)
    _, status, usage = os.wait4(pid, 0)
    return (usage.ru_utime + usage.ru_stime) * 1000.0, status


def peak_rss_mb(argv):
    out = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", "/dev/stdout"] + argv,
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    return int(out.strip().splitlines()[-1]) / 1024.0


def shared_libraries(argv):
    env = dict(os.environ, LD_DEBUG="files")
    err = subprocess.run(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         text=True, errors="replace").stderr
    libs = set()
    for line in err.splitlines():
        if "calling init:" in line:
            libs.add(line.split("calling init:")[1].strip())
    return sorted(libs)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("-n", type=int, default=15)
    parser.add_argument("--list", action="store_true", help="print the libraries too")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    argv = [a for a in args.command if a != "--"] if args.command[:1] == ["--"] else args.command
    if not argv:
        parser.error("no command")
    runs = [one_run(argv) for _ in range(args.n)]
    cpu = statistics.median(r[0] for r in runs)
    rss = statistics.median(peak_rss_mb(argv) for _ in range(5))
    libs = shared_libraries(argv)
    # In a process tree (a dispatcher exec()s the command) wait4 still sees one child.
    print(f"{' '.join(argv)}: CPU {cpu:.1f} ms (median of {args.n}; min "
          f"{min(r[0] for r in runs):.1f}), RSS {rss:.1f} MB, {len(libs)} shared libraries")
    if args.list:
        for lib in libs:
            print("  " + lib)
    return 0


if __name__ == "__main__":
    sys.exit(main())
