#!/usr/bin/env python3
"""Issue 10 targets 4 and 7 (docs/benchmarks.md, "Generation" and "Threads"): minimization from a
random start against LAMMPS, and generating packings, on two builds of jamscope-cli.

Usage: generation.py --old BIN [--old-resources DIR] --new BIN --work DIR [--repeat K]
                     [--sizes N ...] TABLE ...
TABLE: inputs (the random starts, once), lammps, minimize, generate, generate16k.
BIN holds jamscope-cli. Every Jamscope row is timed from outside: the child's CPU time (user +
system, from getrusage), since the shared machine's wall time mostly measures the other jobs.
LAMMPS reports its own "Loop time" (wall) and "% CPU use"; their product is its CPU time.
Each table is printed as Markdown, with the load average (/proc/loadavg) at the start of each row.
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from issue10 import Build, load, run as timed_run  # noqa: E402 (the same runner and builds)
LAMMPS = os.path.join(HERE, "lammps")
TOOL = os.path.join(LAMMPS, "jamscope_lammps.py")
TOL = 1e-10  # on sum_i |f_i| (Jamscope's norm); LAMMPS stops at ||F||_2 < TOL / sqrt(N)


def run(cmd, env=None, timeout=None):
    """Runs cmd; returns (stdout, stderr, child CPU seconds, exit code)."""
    out, err, wall, cpu, code = timed_run(cmd, env=env, timeout=timeout)
    return out, err, cpu, code


def inputs(a, old, new):
    for n in (1024, 4096):
        xyz, data = (os.path.join(a.work, "random%d.%s" % (n, e)) for e in ("xyz", "data"))
        subprocess.run([sys.executable, TOOL, "random", str(n), "0.86", "1", xyz], check=True)
        subprocess.run([sys.executable, TOOL, "data", xyz, data], check=True)
    subprocess.run([sys.executable, TOOL, "table", os.path.join(a.work, "harmonic.table")],
                   check=True)


def lammps(a, old, new):
    print("\n| N | LAMMPS settings | load | steps (force evaluations) | sum\\|f_i\\| reached | "
          "Loop time (s, wall) | CPU use | CPU s (Loop time x CPU use) | CPU µs per force "
          "evaluation |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in a.sizes:
        # dt = 0.1 takes 7x the steps of 0.05 at N = 1024 (61249 against 8503); not repeated at
        # larger N, where it does not finish in 900 s on the shared machine.
        styles = [("fire", 0.02), ("fire", 0.05), ("cg", 0.05)]
        if n <= 1024:
            styles.insert(2, ("fire", 0.1))
        for style, dt in styles:
            for rep in range(a.repeat):
                log, dump = (os.path.join(a.work, "lmp." + e) for e in ("log", "dump"))
                l = load()
                try:
                    run(["lmp", "-nocite", "-log", log, "-screen", "none",
                         "-var", "data", os.path.join(a.work, "random%d.data" % n),
                         "-var", "table", os.path.join(a.work, "harmonic.table"),
                         "-var", "style", style, "-var", "dt", str(dt),
                         "-var", "ftol", "%.17g" % (TOL / n ** 0.5), "-var", "dump", dump,
                         "-in", os.path.join(LAMMPS, "in.minimize")], timeout=900)
                except subprocess.TimeoutExpired:
                    print("| %d | min_style %s, dt %g | %s | did not finish in 900 s |||||" %
                          (n, style, dt, l))
                    continue
                text = open(log).read()
                loop = float(re.search(r"Loop time of (\S+)", text).group(1))
                share = float(re.search(r"([\d.]+)% CPU use", text).group(1)) / 100
                it = re.search(r"Iterations, force evaluations = (\d+) (\d+)", text)
                sumf = subprocess.run([sys.executable, TOOL, "sumf", dump], capture_output=True,
                                      text=True).stdout.split()[1]
                evals = int(it.group(2))
                print("| %d | min_style %s%s | %s | %s (%d) | %s | %.2f | %.0f %% | %.2f | %.0f |" %
                      (n, style, ", dt %g" % dt if style == "fire" else "", l, it.group(1), evals,
                       sumf, loop, 100 * share, loop * share, 1e6 * loop * share / evals))
                sys.stdout.flush()


MINIMIZE = [  # build, options
    ("old", []),
    ("new", []),
    ("new", ["--fire2", "--newton-switch", "1e-3"]),
    ("new", ["--fire2", "--newton-switch", "1e-2"]),
]


def minimize(a, old, new):
    print("\n| N | build | options | load | status | FIRE + Newton steps | sum\\|f_i\\| reached | "
          "CPU s | CPU µs per FIRE step (upper bound) |")
    print("|---|---|---|---|---|---|---|---|---|")
    builds = {"old": old, "new": new}
    for n in a.sizes:
        for name, options in MINIMIZE:
            for rep in range(a.repeat):
                l = load()
                out, err, wall, cpu, code = builds[name](
                    "minimize", os.path.join(a.work, "random%d.xyz" % n), "-o",
                    os.path.join(a.work, "min-%s-%d.xyz" % (name, n)), "--tol", "%g" % TOL,
                    "--precision", "double", "--json", *options)
                j = json.loads(out)
                print("| %d | %s | %s | %s | %s | %d + %d | %.3g | %.2f | %.0f |" %
                      (n, name, " ".join(options) or "defaults", l, j["status"], j["fire_steps"],
                       j["newton_steps"], j["force_balance"], cpu, 1e6 * cpu / j["fire_steps"]))
                sys.stdout.flush()


def generate_row(b, a, n):
    l = load()
    out_file = os.path.join(a.work, "gen-%s-%d.h5" % (b.name, n))
    out, err, wall, cpu, code = b("generate", "--n", str(n), "--seed", "1", "--pressure", "1e-4",
                            "--precision", "long", "--tol", "1e-14", "-o", out_file, "--json")
    j = json.loads(out)
    print("| %d | %s | %s | %s | %.3g | %d | %.1f |" % (
        n, b.name, l, j["status"], j["force_balance"], j["compression_steps"], cpu))
    sys.stdout.flush()
    return out_file


def same_files(x, y):
    return subprocess.run(["h5diff", "-q", x, y]).returncode == 0


def generate(a, old, new):
    print("\n| N | build | load | status | sum\\|f\\| | compression steps | CPU s |")
    print("|---|---|---|---|---|---|---|")
    for n in a.sizes:
        for rep in range(a.repeat):
            x = generate_row(old, a, n)
            y = generate_row(new, a, n)
            print("| %d | | | files identical (h5diff): %s | | | |" %
                  (n, "yes" if same_files(x, y) else "no"))


def generate16k(a, old, new):
    print("\n| N | build | load | status | sum\\|f\\| | compression steps | CPU s |")
    print("|---|---|---|---|---|---|---|")
    generate_row(new, a, 16384)


TABLES = [("inputs", inputs), ("lammps", lammps), ("minimize", minimize), ("generate", generate),
          ("generate16k", generate16k)]

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    for flag, options in (("--old", dict(required=True)), ("--old-resources", dict(default="")),
                          ("--new", dict(required=True)), ("--work", dict(required=True)),
                          ("--repeat", dict(type=int, default=1)),
                          ("--sizes", dict(type=int, nargs="+", default=[1024, 4096])),
                          ("tables", dict(nargs="+"))):
        ap.add_argument(flag, **options)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    old, new = Build("old", a.old, a.old_resources), Build("new", a.new, "")
    for name, f in TABLES:
        if name in a.tables:
            print("\n## %s (load %s)" % (name, load()))
            f(a, old, new)
