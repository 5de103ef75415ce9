#!/usr/bin/env python3
"""The scaling table and plot of docs/benchmarks.md ("Scaling"; issue 10, target 6).

Runs build/bin/jamscope-bench-scaling once per N, each in a fresh process (so that its peak memory
is that N's alone), after making the packings once (kept in --fixtures, reused by later runs).
Prints a Markdown table of the CPU time per force call, per Newton step, per quasistatic state and
per located event, and the peak memory, with the exponents of a least-squares fit of log t
against log N, and writes the plot as an SVG (no plotting library needed).

    python3 benchmarks/scaling.py --bin build/bin --png docs/scaling.png

Sizes in --cheap (default 16384) measure only the force call, the Newton step and the response;
sizes in --tile (default 16384) are the 2 x 2 tiling of the N/4 packing (its generation takes
half an hour and more on a loaded 2-core machine). The load
average (of the whole machine) is printed with each row, since the machine may be shared.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

QUANTITIES = [
    # key, label, unit scale (to ms), colour
    ("force", "force call", 1e3, "#1f77b4"),
    ("newton", "Newton step", 1e3, "#ff7f0e"),
    ("respond", "motion field + moduli", 1e3, "#8c564b"),
    ("state", "quasistatic state", 1e3, "#2ca02c"),
    ("event", "located event", 1e3, "#d62728"),
]


def seconds(row, key):
    """The CPU seconds of one quantity in a row, or None: the best batch of the repeated calls,
    the median state of the run, the cost per located change."""
    if key not in row:
        return None
    if key == "event":
        return row["event"]["per_event"] if row["event"]["events"] > 0 else None
    return row[key]["median" if key == "state" else "best"]


def fit(points):
    """Least squares of log t = a + b log N: returns (b, a), or None below two points."""
    pts = [(math.log(n), math.log(t)) for n, t in points if t and t > 0]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    b = sum((x - mx) * (y - my) for x, y in pts) / sxx
    return b, my - b * mx


def fmt(t):
    """A time in seconds, three significant digits, in a readable unit."""
    if t is None:
        return "-"
    for unit, scale in (("s", 1), ("ms", 1e-3), ("µs", 1e-6)):
        if t >= scale:
            return f"{t / scale:.3g} {unit}"
    return f"{t / 1e-9:.3g} ns"


def run(binary, args, env):
    out = subprocess.run([binary] + args, env=env, check=True, stdout=subprocess.PIPE,
                         stderr=sys.stderr, text=True).stdout
    return json.loads(out.strip().splitlines()[-1]) if out.strip() else None


def table(rows, fits, mem_fit):
    lines = ["| N | force call | Newton step | motion field + moduli | state | located event "
             "| events (minimizations) | peak memory (VmHWM) | load (1 min) |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        e = r.get("event")
        ev = f"{e['events']} ({e['minimizations']})" if e else "-"
        lines.append(f"| {r['n']}{' (tiled)' if r.get('tiled') else ''} | {fmt(seconds(r, 'force'))} | {fmt(seconds(r, 'newton'))} | "
                     f"{fmt(seconds(r, 'respond'))} | {fmt(seconds(r, 'state'))} | {fmt(seconds(r, 'event'))} | {ev} | "
                     f"{r['vmhwm_kb'] / 1024:.1f} MB | {r['load']:.1f} |")
    cells = []
    for key, *_ in QUANTITIES:
        f = fits.get(key)
        cells.append(f"N^{f[0]:.2f}" if f else "-")
    lines.append(f"| fitted exponent | {' | '.join(cells)} | | "
                 f"{'N^%.2f' % mem_fit[0] if mem_fit else '-'} | |")
    return "\n".join(lines)


def svg(rows, fits, mem_fit, path):
    """Two log-log panels: time per operation and peak memory against N."""
    W, H, pad = 980, 560, 60
    pw = (W - 3 * pad) / 2
    ph = H - 2 * pad - 110  # room for the legend under each panel
    ns = [r["n"] for r in rows]
    lo_n, hi_n = math.log10(min(ns)) - 0.1, math.log10(max(ns)) + 0.1
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>']

    def panel(x0, title, ylabel, series, ylo, yhi):
        def X(n):
            return x0 + (math.log10(n) - lo_n) / (hi_n - lo_n) * pw

        def Y(v):
            return pad + ph - (math.log10(v) - ylo) / (yhi - ylo) * ph

        out.append(f'<rect x="{x0}" y="{pad}" width="{pw}" height="{ph}" fill="none" '
                   f'stroke="black"/>')
        out.append(f'<text x="{x0 + pw / 2}" y="{pad - 20}" text-anchor="middle" '
                   f'font-size="14">{title}</text>')
        out.append(f'<text x="{x0 + pw / 2}" y="{pad + ph + 36}" text-anchor="middle">N</text>')
        out.append(f'<text x="{x0 - 45}" y="{pad + ph / 2}" text-anchor="middle" '
                   f'transform="rotate(-90 {x0 - 45} {pad + ph / 2})">{ylabel}</text>')
        for n in ns:
            out.append(f'<line x1="{X(n):.1f}" y1="{pad + ph}" x2="{X(n):.1f}" '
                       f'y2="{pad + ph + 5}" stroke="black"/>')
            out.append(f'<text x="{X(n):.1f}" y="{pad + ph + 18}" text-anchor="middle">{n}</text>')
        for d in range(math.floor(ylo), math.ceil(yhi) + 1):
            if ylo <= d <= yhi:
                out.append(f'<line x1="{x0}" y1="{Y(10 ** d):.1f}" x2="{x0 + pw}" '
                           f'y2="{Y(10 ** d):.1f}" stroke="#ddd"/>')
                out.append(f'<text x="{x0 - 5}" y="{Y(10 ** d) + 4:.1f}" text-anchor="end">'
                           f'1e{d}</text>')
        for k, (label, colour, points, f, scale) in enumerate(series):
            for n, v in points:
                out.append(f'<circle cx="{X(n):.1f}" cy="{Y(v):.1f}" r="4" fill="{colour}"/>')
            if f:
                b, a = f
                n0, n1 = min(p[0] for p in points), max(p[0] for p in points)
                y0, y1 = scale * math.exp(a) * n0 ** b, scale * math.exp(a) * n1 ** b
                out.append(f'<line x1="{X(n0):.1f}" y1="{Y(y0):.1f}" x2="{X(n1):.1f}" '
                           f'y2="{Y(y1):.1f}" stroke="{colour}" stroke-width="1.5"/>')
            ly = pad + ph + 60 + 16 * k
            out.append(f'<circle cx="{x0 + 12}" cy="{ly - 4}" r="4" fill="{colour}"/>')
            text = f"{label}: fitted N^{f[0]:.2f}" if f else label
            out.append(f'<text x="{x0 + 22}" y="{ly}">{text}</text>')

    def bounds(values):
        vs = [v for v in values if v > 0]
        return math.floor(math.log10(min(vs))), math.ceil(math.log10(max(vs)))

    series = []
    for key, label, scale, colour in QUANTITIES:
        pts = [(r["n"], seconds(r, key) * scale) for r in rows if seconds(r, key)]
        if pts:
            series.append((label, colour, pts, fits.get(key), scale))
    ylo, yhi = bounds([v for s in series for _, v in s[2]])
    panel(pad, "CPU time per operation (long double)", "ms", series, ylo, yhi)
    mem = [(r["n"], r["vmhwm_kb"] / 1024) for r in rows]
    mlo, mhi = bounds([v for _, v in mem])
    panel(2 * pad + pw, "Peak memory of the process", "MB (VmHWM)",
          [("peak memory", "#9467bd", mem, mem_fit, 1 / 1024)], mlo, mhi)
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default="build/bin", help="folder of jamscope-bench-scaling")
    ap.add_argument("--fixtures", default="/tmp/jamscope-scaling",
                    help="where the packings are kept between runs")
    ap.add_argument("--sizes", default="64,256,1024,4096,16384")
    ap.add_argument("--cheap", default="16384",
                    help="sizes that measure only the force call and the Newton step")
    ap.add_argument("--tile", default="16384",
                    help="sizes made as the 2 x 2 tiling of the N/4 packing (cheap ones only), "
                         "since generating them takes long")
    ap.add_argument("--repeat", type=int, default=5, help="batches per measurement")
    ap.add_argument("--events", type=int, default=4, help="located changes per event run")
    ap.add_argument("--svg", help="write the plot here")
    ap.add_argument("--png", help="also write the plot as a PNG (rsvg-convert, Debian librsvg2-bin)")
    ap.add_argument("--json", help="write the raw results here")
    ap.add_argument("--merge", help="also the rows of an earlier --json file, for sizes not run now")
    a = ap.parse_args()
    binary = os.path.join(a.bin, "jamscope-bench-scaling")
    env = dict(os.environ, JAMSCOPE_BENCH_FIXTURES=a.fixtures)
    sizes = [int(s) for s in a.sizes.split(",") if s]
    cheap = {int(s) for s in a.cheap.split(",") if s}
    tile = {int(s) for s in a.tile.split(",") if s}
    start = time.time()
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load {os.getloadavg()[0]:.1f}",
          file=sys.stderr)
    for n in sizes:
        t0 = time.time()
        run(binary, [str(n), "--generate"] + (["--tiled"] if n in tile else []), env)
        print(f"# packing N={n}: {time.time() - t0:.1f} s", file=sys.stderr)
    rows = []
    for n in sizes:
        load0 = os.getloadavg()[0]
        args = [str(n), "--repeat", str(a.repeat), "--events", str(a.events)]
        if n in cheap:
            args += ["--only", "force,newton,respond"]
        if n in tile:
            args += ["--tiled"]
        row = run(binary, args, env)
        row["load"] = (load0 + os.getloadavg()[0]) / 2
        rows.append(row)
        print(f"# N={n}: {json.dumps(row)}", file=sys.stderr)
    if a.merge:
        with open(a.merge) as f:
            rows += [r for r in json.load(f) if r["n"] not in sizes]
        rows.sort(key=lambda r: r["n"])
    fits = {}
    for key, *_ in QUANTITIES:
        f = fit([(r["n"], seconds(r, key)) for r in rows if seconds(r, key)])
        if f:
            fits[key] = f
    mem_fit = fit([(r["n"], r["vmhwm_kb"]) for r in rows])
    print(table(rows, fits, mem_fit))
    print(f"\n(measured in {time.time() - start:.0f} s of wall time)", file=sys.stderr)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    if a.svg or a.png:
        path = a.svg or a.png + ".svg"
        svg(rows, fits, mem_fit, path)
        if a.png:
            subprocess.run(["rsvg-convert", "-o", a.png, path], check=True)
            if not a.svg:
                os.remove(path)


if __name__ == "__main__":
    main()
