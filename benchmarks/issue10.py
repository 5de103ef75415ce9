#!/usr/bin/env python3
"""The side-by-side benchmarks of issue 10 (docs/benchmarks.md): the same runs of jamscope-cli on
two builds (the baseline and this branch) and, where a peer exists, of LAMMPS. Every run times the
command from outside (wall clock and the child's CPU time) and parses what the command prints;
nothing depends on the library API, so both builds run the same benchmark.

Usage: issue10.py --old BIN --old-resources DIR --new BIN --work DIR [--repeat K] TABLE ...
TABLE: inputs, stepping, generate, generate16k, fire, aqs (run in that order; "all" is every one
but generate16k). BIN holds jamscope-cli; DIR is the baseline's resources (for its presets).
Each table is printed as Markdown to stdout, with the load average (uptime) of each row.
"""
import argparse
import json
import os
import re
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
LAMMPS = os.path.join(HERE, "lammps")
TOOL = os.path.join(LAMMPS, "jamscope_lammps.py")


def load():
    return open("/proc/loadavg").read().split()[0]


def run(cmd, env=None, timeout=None):
    """Runs cmd; returns (stdout, stderr, wall seconds, child CPU seconds, exit code)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.stdout, p.stderr, wall, cpu, p.returncode


class Build:
    def __init__(self, name, bindir, resources):
        self.name, self.cli = name, os.path.join(bindir, "jamscope-cli")
        self.env = dict(os.environ)
        if resources:
            self.env["JAMSCOPE_RESOURCES"] = resources

    def __call__(self, *args, timeout=None):
        return run([self.cli] + list(args), env=self.env, timeout=timeout)


def path(work, name):
    return os.path.join(work, name)


# ---- inputs -------------------------------------------------------------------------------------
# Made once with the OLD build, so that both builds start from the same files.

def inputs(a, old, new):
    w = a.work
    for n in (1024, 4096):
        subprocess.run([sys.executable, TOOL, "random", str(n), "0.86", "1",
                        path(w, "random%d.xyz" % n)], check=True)
    subprocess.run([sys.executable, TOOL, "table", path(w, "harmonic.table")], check=True)
    # The bidisperse packing at phi = 0.86, minimized in long double to 1e-14.
    out = old("minimize", path(w, "random1024.xyz"), "-o", path(w, "bidisperse1024.xyz"),
              "--precision", "long", "--json")
    print("bidisperse1024.xyz:", json.loads(out[0])["status"])
    subprocess.run([sys.executable, TOOL, "data", path(w, "bidisperse1024.xyz"),
                    path(w, "bidisperse1024.data")], check=True)
    # The engine's own packing: polydisperse (eta = 0.2), p = 1e-4, seed 1.
    out = old("generate", "--n", "1024", "--seed", "1", "--pressure", "1e-4", "--precision",
              "long", "-o", path(w, "poly1024.h5"), "--json")
    print("poly1024.h5:", json.loads(out[0])["status"])


# ---- (a) stepping -------------------------------------------------------------------------------

STEPPING = [
    # name, file, ensemble, to
    ("bidisperse phi = 0.86, shear at fixed phi", "bidisperse1024.xyz", "phi", 1e-3),
    ("bidisperse phi = 0.86, shear at fixed p", "bidisperse1024.xyz", "pressure", 1e-3),
    ("polydisperse p = 1e-4, shear at fixed phi", "poly1024.h5", "phi", 2e-4),
    ("polydisperse p = 1e-4, shear at fixed p", "poly1024.h5", "pressure", 2e-4),
    # Through the bidisperse packing's first jump only (gamma = 3.53e-4): after it, which basin
    # the jump ends in is decided below the bracket (docs/benchmarks.md), and the two builds may
    # go on along different paths with different numbers of events.
    ("bidisperse phi = 0.86, shear at fixed phi, to the first jump", "bidisperse1024.xyz", "phi",
     3.6e-4),
    ("bidisperse phi = 0.86, shear at fixed p, to the first jump", "bidisperse1024.xyz",
     "pressure", 3.6e-4),
]


def strain_run(build, a, file, ensemble, to, tag):
    ev = path(a.work, "events-%s.json" % tag)
    args = [path(a.work, file), "--protocol", "shear", "--ensemble", ensemble, "--to", str(to),
            "--step", "1e-5", "--refine", "1e-9", "--precision", "long",
            "-o", path(a.work, "traj-%s.h5" % tag), "--events", ev]
    out, err, wall, cpu, code = build("strain", *args)
    m = re.search(r"(\d+) steps, (\d+) minimizations, (\d+) point and (\d+) jump", out)
    if code != 0 or not m:
        raise RuntimeError("%s strain failed (%d): %s %s" % (build.name, code, out, err[-500:]))
    events = json.load(open(ev))
    # The fixed cost (reading, the first minimization, writing): the same command to strain 0,
    # into files of its own (it must not overwrite the run's events).
    zero_args = args[:6] + ["0"] + args[7:]
    zero_args[zero_args.index("-o") + 1] = path(a.work, "traj-%s-zero.h5" % tag)
    zero_args[zero_args.index("--events") + 1] = path(a.work, "events-%s-zero.json" % tag)
    zero = build("strain", *zero_args)
    if zero[4] != 0:
        raise RuntimeError("%s strain to 0 failed: %s" % (build.name, zero[1][-500:]))
    return dict(wall=wall, cpu=cpu, steps=int(m.group(1)), minimizations=int(m.group(2)),
                events=events, fixed=zero[3])


def same_events(x, y):
    """Identical events: same count, and pairwise the same type, added and removed contacts, with
    strains within the wider of the two brackets."""
    if len(x) != len(y):
        return "no: %d against %d events" % (len(x), len(y))
    for k, (e, f) in enumerate(zip(x, y)):
        width = max(e["bracket"][1] - e["bracket"][0], f["bracket"][1] - f["bracket"][0])
        if (e["type"], e["added"], e["removed"], e.get("added_images"), e.get("removed_images")) != \
                (f["type"], f["added"], f["removed"], f.get("added_images"),
                 f.get("removed_images")):
            return "no: event %d differs" % k
        if abs(e["strain"] - f["strain"]) > width:
            return "no: event %d at %.12g against %.12g" % (k, e["strain"], f["strain"])
    return "yes (%d)" % len(x)


def stepping(a, old, new):
    print("\n| system (N = 1024, long double, steps 1e-5, refine 1e-9) | build | load | "
          "steps | minimizations | events (point + jump) | minimizations per event | "
          "CPU s (fixed cost) | wall s | steps per CPU s | ratio new/old | events identical |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for k, (name, file, ensemble, to) in enumerate(STEPPING):
        if a.only and a.only not in name:
            continue
        for rep in range(a.repeat):
            runs = []
            for b in (old, new):
                l = load()
                r = strain_run(b, a, file, ensemble, to, "%s-%d" % (b.name, k))
                runs.append((b, l, r))
            rate = []
            for b, l, r in runs:
                cpu = r["cpu"] - r["fixed"]
                rate.append(r["steps"] / cpu)
                jumps = sum(e["type"] == "jump" for e in r["events"])
                n = len(r["events"])
                per = (r["minimizations"] - r["steps"]) / n if n else 0
                print("| %s | %s | %s | %d | %d | %d + %d | %.1f | %.2f (%.2f) | %.2f | %.2f | %s "
                      "| %s |" % (name, b.name, l, r["steps"], r["minimizations"], n - jumps,
                                  jumps, per, r["cpu"], r["fixed"], r["wall"], rate[-1],
                                  "%.1f" % (rate[-1] / rate[0]) if b is new else "",
                                  same_events(runs[0][2]["events"], r["events"])
                                  if b is new else ""))
            sys.stdout.flush()


# ---- (c) generation -----------------------------------------------------------------------------

def generate_row(b, a, n, reference=None):
    """One generate run; prints its row, with reference / this CPU time if a reference is given."""
    l = load()
    out, err, wall, cpu, code = b("generate", "--n", str(n), "--seed", "1", "--pressure", "1e-4",
                                  "--precision", "long", "--tol", "1e-14",
                                  "-o", path(a.work, "gen-%s-%d.h5" % (b.name, n)), "--json")
    j = json.loads(out)
    print("| %d | %s | %s | %s | %.3g | %d | %.1f | %.1f | %s |" % (
        n, b.name, l, j["status"], j["force_balance"], j["compression_steps"], cpu, wall,
        "%.1f" % (reference / cpu) if reference else ""))
    sys.stdout.flush()
    return cpu


def generate(a, old, new):
    print("\n| N | build | load | status | sum\\|f\\| | compression steps | CPU s | wall s | "
          "ratio old/new (CPU) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in (1024, 4096):
        for rep in range(a.repeat):
            generate_row(new, a, n, generate_row(old, a, n))


def generate16k(a, old, new):
    print("\n| N | build | load | status | sum\\|f\\| | compression steps | CPU s | wall s | |")
    print("|---|---|---|---|---|---|---|---|---|")
    generate_row(new, a, 16384)


# ---- (d) minimization from a random start, against LAMMPS ----------------------------------------

def lammps_min(a, n, style, dt, ftol):
    log, dump = path(a.work, "lmp-min.log"), path(a.work, "lmp-min.dump")
    l = load()
    out, err, wall, cpu, code = run(
        ["lmp", "-nocite", "-log", log, "-screen", "none", "-var", "data",
         path(a.work, "random%d.data" % n), "-var", "table", path(a.work, "harmonic.table"),
         "-var", "style", style, "-var", "dt", str(dt), "-var", "ftol", "%.17g" % ftol,
         "-var", "dump", dump, "-in", os.path.join(LAMMPS, "in.minimize")], timeout=600)
    text = open(log).read()
    loop = float(re.search(r"Loop time of (\S+)", text).group(1))
    iters = re.search(r"Iterations, force evaluations = (\d+) (\d+)", text)
    sums = subprocess.run([sys.executable, TOOL, "sumf", dump], capture_output=True,
                          text=True).stdout.split()
    return dict(load=l, loop=loop, steps=int(iters.group(1)), evals=int(iters.group(2)),
                sumf=float(sums[1]), norm2=float(sums[3]))


def fire(a, old, new):
    tol = 1e-10
    print("\nJamscope stops at sum_i |f_i| < %g (its norm); LAMMPS at ||F||_2 < ftol with ftol = "
          "%g / sqrt(N), which guarantees sum_i |f_i| <= sqrt(N) ||F||_2 < %g (Cauchy-Schwarz); "
          "the sum_i |f_i| each reached is given.\n" % (tol, tol, tol))
    print("| N | code | settings | load | steps (force evaluations) | sum\\|f_i\\| reached | "
          "\\|\\|F\\|\\|_2 reached | time (s) | time / best LAMMPS |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in (1024, 4096):
        data = path(a.work, "random%d.data" % n)
        subprocess.run([sys.executable, TOOL, "data", path(a.work, "random%d.xyz" % n), data],
                       check=True)
        best = None
        rows = []
        for style, dt in (("fire", 0.02), ("fire", 0.05), ("fire", 0.1), ("cg", 0.05)):
            try:
                r = lammps_min(a, n, style, dt, tol / n ** 0.5)
            except subprocess.TimeoutExpired:
                rows.append("| %d | LAMMPS | min_style %s, dt %g | | did not finish in 600 s |"
                            " | | | |" % (n, style, dt))
                continue
            best = r["loop"] if best is None else min(best, r["loop"])
            rows.append((r, style, dt))
        for row in rows:
            if isinstance(row, str):
                print(row)
                continue
            r, style, dt = row
            print("| %d | LAMMPS 29 Sep 2021 | min_style %s%s, ftol %.3g (Loop time) | %s | %d (%d) "
                  "| %.3g | %.3g | %.3f | %.2f |" % (
                      n, style, ", dt %g" % dt if style == "fire" else "", tol / n ** 0.5,
                      r["load"], r["steps"], r["evals"], r["sumf"], r["norm2"], r["loop"],
                      r["loop"] / best))
        for b in (old, new):
            for rep in range(a.repeat):
                l = load()
                out, err, wall, cpu, code = b(
                    "minimize", path(a.work, "random%d.xyz" % n), "-o",
                    path(a.work, "min-%s-%d.xyz" % (b.name, n)), "--tol", "%g" % tol,
                    "--precision", "double", "--json")
                j = json.loads(out)
                print("| %d | Jamscope %s | double, --tol %g (reported seconds) | %s | %d FIRE + %d "
                      "Newton | %.3g | | %.3f | %.2f |" % (
                          n, b.name, tol, l, j["fire_steps"], j["newton_steps"],
                          j["force_balance"], j["seconds"], j["seconds"] / best))
        sys.stdout.flush()


# ---- (e) LAMMPS's uniform AQS loop ---------------------------------------------------------------

def aqs(a, old, new):
    print("\n| system | code | settings | load | steps | loop time (s) |")
    print("|---|---|---|---|---|---|")
    for style, dt in (("fire", 0.02), ("fire", 0.05), ("cg", 0.05)):
        log = path(a.work, "lmp-aqs.log")
        l = load()
        run(["lmp", "-nocite", "-log", log, "-screen", "none", "-var", "data",
             path(a.work, "bidisperse1024.data"), "-var", "table", path(a.work, "harmonic.table"),
             "-var", "style", style, "-var", "dt", str(dt), "-var", "ftol", "1e-10",
             "-var", "dgamma", "1e-5", "-var", "steps", "100",
             "-in", os.path.join(LAMMPS, "in.aqs")], timeout=900)
        total, steps = subprocess.run([sys.executable, TOOL, "loop", log], capture_output=True,
                                      text=True).stdout.split()
        print("| bidisperse phi = 0.86, gamma 0 -> 1e-3 | LAMMPS | min_style %s%s, ftol 1e-10 | "
              "%s | %s | %.2f |" % (style, ", dt %g" % dt if style == "fire" else "", l, steps,
                                    float(total)))
        sys.stdout.flush()
    # At fixed pressure: the box relaxes in every minimization (fix box/relax, which needs a
    # line-search minimizer), at the packing's own pressure as Jamscope's fixed-p run takes it.
    out = new("measure", path(a.work, "bidisperse1024.xyz"), "--json")
    pressure = json.loads(out[0])["pressure"]
    log = path(a.work, "lmp-aqs-pressure.log")
    l = load()
    run(["lmp", "-nocite", "-log", log, "-screen", "none", "-var", "data",
         path(a.work, "bidisperse1024.data"), "-var", "table", path(a.work, "harmonic.table"),
         "-var", "style", "cg", "-var", "ftol", "1e-10", "-var", "pressure", "%.17g" % pressure,
         "-var", "dgamma", "1e-5", "-var", "steps", "100",
         "-in", os.path.join(LAMMPS, "in.aqs-pressure")], timeout=3600)
    total, steps = subprocess.run([sys.executable, TOOL, "loop", log], capture_output=True,
                                  text=True).stdout.split()
    print("| bidisperse phi = 0.86, gamma 0 -> 1e-3, fixed p = %.6g | LAMMPS | min_style cg, "
          "fix box/relax, ftol 1e-10 | %s | %s | %.2f |" % (pressure, l, steps, float(total)))
    sys.stdout.flush()


TABLES = [("inputs", inputs), ("stepping", stepping), ("generate", generate),
          ("generate16k", generate16k), ("fire", fire), ("aqs", aqs)]

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old", required=True)
    ap.add_argument("--old-resources", default="")
    ap.add_argument("--new", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--only", default="", help="stepping: only the rows whose name contains this")
    ap.add_argument("tables", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    old, new = Build("old", a.old, a.old_resources), Build("new", a.new, "")
    wanted = set(a.tables)
    if "all" in wanted:
        wanted |= {name for name, _ in TABLES if name != "generate16k"}
    for name, f in TABLES:
        if name in wanted:
            print("\n## %s (%s, load %s)" % (name, time.strftime("%Y-%m-%d %H:%M UTC",
                                                                  time.gmtime()), load()))
            f(a, old, new)
