#!/usr/bin/env python3
"""Instructions per cycle of each kernel of the sloshing step: is a kernel bound by its
instructions or by memory?

Runs bench_slosh_kernels twice on the same grid: once timed (fastest of the repeats, with the
cores' clock measured in the same run), once under callgrind (valgrind), which counts the
instructions of one call of each kernel on one thread. Instructions per cycle per core is then
count / (threads x time x clock), with the clock measured just after each kernel's timing. The
count is the kernel's own work, without what a waiting thread spins. A kernel that retires 4 or
more per cycle on a current x86 core is bound by its instructions; one that retires 1-2 waits
on memory, or on its launches and barriers.

    benchmarks/kernel_ipc.py [NX NY NZ] [--repeats R] [--bench PATH]

Needs valgrind (Debian package `valgrind`) and a bench_slosh_kernels built with its header
<valgrind/callgrind.h> present. Prints a Markdown table for docs/benchmarks.md.
"""
import argparse
import os
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def timed_run(bench, grid, repeats):
    env = dict(os.environ)
    env.setdefault("OMP_PROC_BIND", "false")
    out = subprocess.run([bench, *grid, str(repeats)], env=env, check=True, capture_output=True,
                         text=True).stdout
    threads = int(re.search(r"cells, (\d+) threads", out).group(1))
    rows = {}  # kernel: (fastest microseconds, clock GHz)
    for line in out.splitlines():
        match = re.match(r"\s+(\S.*?)\s+([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)$", line)
        if match:
            rows[match.group(1)] = (float(match.group(2)), float(match.group(4)))
    return threads, rows


def counted_run(bench, grid):
    with tempfile.TemporaryDirectory() as directory:
        out_file = pathlib.Path(directory) / "callgrind.out"
        env = dict(os.environ, OMP_NUM_THREADS="1")
        subprocess.run(["valgrind", "--tool=callgrind", "--instr-atstart=no",
                        f"--callgrind-out-file={out_file}", bench, *grid], env=env, check=True,
                       capture_output=True, text=True)
        counts = {}
        for dump in pathlib.Path(directory).glob("callgrind.out.*"):
            text = dump.read_text(errors="replace")
            name = re.search(r"^desc: Trigger: Client Request: (.*)$", text, re.M)
            total = re.search(r"^summary: (\d+)$", text, re.M)
            if name and total:
                counts[name.group(1)] = int(total.group(1))
    if not counts:
        sys.exit("kernel_ipc: callgrind wrote no dumps per kernel: was bench_slosh_kernels built "
                 "with <valgrind/callgrind.h>?")
    return counts


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("grid", nargs="*", default=["64", "64", "64"], help="NX NY NZ")
    parser.add_argument("--repeats", type=int, default=40)
    default_bench = ROOT / "build/openmp/benchmarks/bench_slosh_kernels"
    parser.add_argument("--bench", default=str(default_bench))
    args = parser.parse_args()
    if len(args.grid) != 3:
        parser.error("the grid is three numbers, NX NY NZ")
    cells = int(args.grid[0]) * int(args.grid[1]) * int(args.grid[2])
    threads, rows = timed_run(args.bench, args.grid, args.repeats)
    counts = counted_run(args.bench, args.grid)
    print(f"{'x'.join(args.grid)} cells, {threads} threads")
    print()
    print("| kernel | fastest (µs) | clock (GHz) | instructions per call | per cell | "
          "instructions per cycle per core |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, (microseconds, clock) in rows.items():
        if name not in counts or microseconds < 1:
            continue
        instructions = counts[name]
        per_cycle = instructions / (threads * microseconds * 1e-6 * clock * 1e9)
        print(f"| {name} | {microseconds:.1f} | {clock:.2f} | {instructions / 1e6:.2f} M | "
              f"{instructions / cells:.0f} | {per_cycle:.2f} |")


if __name__ == "__main__":
    main()
