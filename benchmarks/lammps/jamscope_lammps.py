#!/usr/bin/env python3
"""Side-by-side inputs for Jamscope and LAMMPS (docs/benchmarks.md, issue 10).

Subcommands
  random N PHI SEED OUT.xyz   a bidisperse 50:50 packing, diameter ratio 1.4, mean diameter 1, at
                              packing fraction PHI in a square box, disks placed uniformly at random
                              (seeded). Jamscope's extended XYZ: delta = -1/2 (small) or +1/2
                              (large), eta = 1/3, so sigma = 1 + eta delta = 5/6 or 7/6.
  data IN.xyz OUT.data        the same packing as a LAMMPS data file (atom_style sphere, 2d,
                              triclinic cell with tilt xy = gamma Lx), type 1 = small, 2 = large,
                              positions wrapped into the cell.
  table OUT.table             the pair tables of U(r) = (1/2)(1 - r/s)^2 for s = 5/6, 1, 7/6
                              (Jamscope's alpha = 2 with eps = 1), sections SS, SL, LL.
  sumf DUMP                   sum_i |f_i| (Jamscope's norm) and ||F||_2 (LAMMPS's default
                              "min_modify norm two") of the forces in a LAMMPS dump with fx fy.
  loop LOG                    the sum of LAMMPS's "Loop time" lines in a log after the first.
Only the Python standard library is used.
"""
import math
import random
import sys

SMALL, LARGE = 5.0 / 6.0, 7.0 / 6.0  # sigma = 1 -/+ eta/2 with eta = 1/3: ratio 1.4, mean 1
ETA = 1.0 / 3.0


def write_random(n, phi, seed, out):
    rng = random.Random(seed)
    deltas = [-0.5 if i < n // 2 else 0.5 for i in range(n)]
    area = sum(math.pi * (1 + ETA * d) ** 2 / 4 for d in deltas) / phi
    length = math.sqrt(area)
    with open(out, "w") as f:
        f.write("%d\n" % n)
        f.write('Lattice="%.17g 0 0 0 %.17g 0 0 0 1" Properties=species:S:1:pos:R:3:radius:R:1:'
                'delta:R:1 pbc="T T F" gamma=0 alpha=2 eta=%.17g mean_diameter=1 seed=%d '
                'precision=double\n' % (length, length, ETA, seed))
        for d in deltas:
            x, y = rng.random() * length, rng.random() * length
            f.write("X %.17g %.17g 0 %.17g %.17g\n" % (x, y, (1 + ETA * d) / 2, d))


def read_xyz(path):
    with open(path) as f:
        n = int(f.readline())
        header = f.readline()
        lattice = header.split('Lattice="')[1].split('"')[0].split()
        lx, gl, ly = float(lattice[0]), float(lattice[3]), float(lattice[4])
        disks = []
        for _ in range(n):
            tok = f.readline().split()
            disks.append((float(tok[1]), float(tok[2]), 2 * float(tok[4])))
    return lx, ly, gl, disks


def write_data(xyz, out):
    lx, ly, gl, disks = read_xyz(xyz)
    with open(out, "w") as f:
        f.write("Jamscope packing %s\n\n%d atoms\n2 atom types\n\n" % (xyz, len(disks)))
        f.write("0 %.17g xlo xhi\n0 %.17g ylo yhi\n-0.5 0.5 zlo zhi\n%.17g 0 0 xy xz yz\n\n"
                % (lx, ly, gl))
        f.write("Atoms # sphere\n\n")
        for k, (x, y, sigma) in enumerate(disks):
            # Fractional coordinates in the (a1, a2) basis, wrapped into [0, 1).
            s2 = y / ly
            s1 = (x - gl * s2) / lx
            s1 -= math.floor(s1)
            s2 -= math.floor(s2)
            kind = 1 if sigma < 1 else 2
            # id type diameter density x y z; the density is replaced by "set ... mass 1".
            f.write("%d %d %.17g 1 %.17g %.17g 0\n"
                    % (k + 1, kind, sigma, lx * (s1 + (gl / lx) * s2), ly * s2))


def write_table(out, points=20000):
    with open(out, "w") as f:
        f.write("# U(r) = (1/2)(1 - r/s)^2 for r < s: Jamscope's harmonic repulsion (alpha = 2)\n")
        for name, s in (("SS", SMALL), ("SL", 0.5 * (SMALL + LARGE)), ("LL", LARGE)):
            lo = 1e-3 * s
            f.write("\n%s\nN %d R %.17g %.17g\n\n" % (name, points, lo, s))
            for k in range(points):
                r = lo + (s - lo) * k / (points - 1)
                x = 1 - r / s
                f.write("%d %.17g %.17g %.17g\n" % (k + 1, r, 0.5 * x * x, x / s))


def sum_forces(dump):
    with open(dump) as f:
        lines = f.read().split("\n")
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    fx, fy = cols.index("fx"), cols.index("fy")
    l1 = l2 = 0.0
    for l in lines[k + 1:]:
        t = l.split()
        if len(t) == len(cols):
            a, b = float(t[fx]), float(t[fy])
            l1 += math.hypot(a, b)
            l2 += a * a + b * b
    print("sum|f_i| %.6g  ||F||_2 %.6g" % (l1, math.sqrt(l2)))


def loop_times(log):
    times = [float(l.split()[3]) for l in open(log) if l.startswith("Loop time of")]
    print("%.6g %d" % (sum(times[1:]), len(times) - 1))


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "random":
        write_random(int(args[0]), float(args[1]), int(args[2]), args[3])
    elif cmd == "data":
        write_data(args[0], args[1])
    elif cmd == "table":
        write_table(args[0])
    elif cmd == "sumf":
        sum_forces(args[0])
    elif cmd == "loop":
        loop_times(args[0])
    else:
        sys.exit(__doc__)
