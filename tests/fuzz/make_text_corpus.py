#!/usr/bin/env python3
"""Writes the text cases of the fuzz corpus (tests/fuzz/make-corpus.sh runs it): each a valid seed
damaged in one way, as the issue lists them (NaN/inf, huge and negative sizes, boxes of 1e12 and
1e300, tilts of 1e10, N = 1e9 in a header, duplicated keys, empty and binary files, very long
lines). Truncations and bit flips of every file are made by fuzz_replay itself.

    make_text_corpus.py SEEDS_FOLDER CORPUS_FOLDER
"""
import os
import random
import sys

seeds, out = sys.argv[1], sys.argv[2]
rng = random.Random(11)


def read(name):
    with open(os.path.join(seeds, name), "rb") as f:
        return f.read().decode()


def write(folder, name, text):
    data = text if isinstance(text, bytes) else text.encode()
    with open(os.path.join(out, folder, name), "wb") as f:
        f.write(data)


def common(folder, ext):
    """Cases that are not of any format."""
    write(folder, "empty" + ext, b"")
    write(folder, "binary" + ext, bytes(rng.randrange(256) for _ in range(4096)))
    write(folder, "zeros" + ext, bytes(4096))
    write(folder, "newlines" + ext, b"\n" * 4096)
    # A line just over the 1 MiB limit once (the limit is shared by every text reader), and long
    # lines below it everywhere.
    if folder == "xyz":
        write(folder, "long-line" + ext, b"1" * ((1 << 20) + 16) + b"\n")
    write(folder, "long-lines" + ext, (b"1" * 65536 + b"\n") * 4)
    write(folder, "utf8" + ext, "\u00e9\u4e2d\u0661\n".encode() * 64)


def lines(text):
    return text.split("\n")


# ---- extended XYZ -----------------------------------------------------------------------------
xyz = read("crystal.xyz")
point = read("point.xyz")
write("xyz", "seed-crystal.xyz", xyz)
write("xyz", "seed-point.xyz", point)
write("xyz", "seed-two-frames.xyz", xyz + point)
common("xyz", ".xyz")
L = lines(xyz)
header, comment, disks = L[0], L[1], L[2:]


def with_comment(name, c):
    write("xyz", name + ".xyz", "\n".join([header, c] + disks))


def lattice(lx, ly, tilt):
    return 'Lattice="%s 0 0 %s %s 0 0 0 1"' % (lx, tilt, ly)


for n in ["1000000000", "-5", "0", "1e3", "99999999999999999999", "16 16", "nan"]:
    write("xyz", "n-%s.xyz" % n.replace(" ", "_"), "\n".join([n, comment] + disks))
base = 'Properties=species:S:1:pos:R:3:radius:R:1 pbc="T T F"'
two = ["X 0.1 0.1 0 0.5", "X 0.95 0.1 0 0.5"]
for name, lx, ly, tilt in [("box-1e12", "1e12", "1e12", "0"), ("box-1e300", "1e300", "1e300", "0"),
                           ("box-1e5", "1e5", "1e5", "0"), ("box-1e150", "1e150", "1e150", "0"),
                           ("box-tiny", "1e-300", "1e-300", "0"),
                           ("tilt-1e10", "4", "4", "1e10"), ("tilt-2.6e9", "1", "4", "2.6e9"),
                           ("tilt-2.6e11", "1", "4", "2.6e11"), ("tilt-inf", "4", "4", "inf"),
                           ("box-negative", "-4", "4", "0"), ("box-nan", "nan", "4", "0")]:
    write("xyz", name + ".xyz", "\n".join(["2", lattice(lx, ly, tilt) + " " + base] + two) + "\n")
write("xyz", "two-disks-coincide.xyz",
      "\n".join(["2", lattice(4, 4, 0) + " " + base, "X 1 1 0 0.5", "X 1 1 0 0.5"]) + "\n")
write("xyz", "two-disks-coincide-by-a-period.xyz",
      "\n".join(["2", lattice(4, 4, 0) + " " + base, "X 1 1 0 0.5", "X 5 1 0 0.5"]) + "\n")
write("xyz", "disk-1e300-away.xyz",
      "\n".join(["2", lattice(4, 4, 0) + " " + base, "X 1e300 1 0 0.5", "X 2 1 0 0.5"]) + "\n")
write("xyz", "disk-1e10-periods-away.xyz",
      "\n".join(["2", lattice(4, 4, 0) + " " + base, "X 4e10 1 0 0.5", "X 2 1 0 0.5"]) + "\n")
for key, value in [("seed", "-5"), ("seed", "1e30"), ("seed", "18446744073709551616"),
                   ("alpha", "1"), ("alpha", "nan"), ("alpha", "1e400"), ("eta", "inf"),
                   ("mean_diameter", "-1"), ("precision", "quad"), ("gamma", "nan"),
                   ("pbc", '"F F F"')]:
    with_comment("key-%s-%s" % (key, value.strip('"').replace(" ", "_")), comment + " %s=%s" % (key, value)
                 if key not in comment else comment.replace(" %s=" % key, " %s=%s x=" % (key, value), 1))
with_comment("duplicate-lattice", comment + " " + lattice(9, 9, 0))
with_comment("duplicate-seed", comment + " seed=7")
with_comment("duplicate-properties", comment + " Properties=species:S:1:pos:R:2:radius:R:1")
with_comment("duplicate-key-case", comment + " SEED=7")
for props in ["pos:R:1000000000", "pos:R:0", "pos:R:-1", "pos:I:3", "species:S:1", "pos:R:3:radius",
              "pos:R:3:radius:R:1:radius:R:1"]:
    with_comment("properties-" + props.replace(":", "_"),
                 lattice(4, 4, 0) + ' Properties=%s pbc="T T F"' % props)
with_comment("unterminated-quote", 'Lattice="4 0 0 0 4 0 0 0 1 Properties=pos:R:3')
with_comment("unterminated-brace", 'Lattice={4 0 0 0 4 0 0 0 1 Properties=pos:R:3')
with_comment("no-lattice", 'Properties=species:S:1:pos:R:3:radius:R:1')
nan_disks = list(disks)
nan_disks[0] = "X nan 0.5 0 0.5 0"
write("xyz", "position-nan.xyz", "\n".join([header, comment] + nan_disks))
inf_disks = list(disks)
inf_disks[1] = "X 0.5 -inf 0 0.5 0"
write("xyz", "position-inf.xyz", "\n".join([header, comment] + inf_disks))
big_disks = list(disks)
big_disks[2] = "X 1e308 0.5 0 0.5 0"
write("xyz", "position-1e308.xyz", "\n".join([header, comment] + big_disks))
write("xyz", "missing-disk-lines.xyz", "\n".join([header, comment] + disks[:3]))
write("xyz", "extra-columns.xyz", "\n".join([header, comment] + [d + " 1 2" for d in disks]))
write("xyz", "frames-1e9.xyz", xyz + "1000000000\n" + comment + "\n")

# ---- LAMMPS data ------------------------------------------------------------------------------
data = read("crystal.data")
write("lammps-data", "seed-crystal.data", data)
common("lammps-data", ".data")
D = lines(data)


def data_edit(name, old, new):
    assert old in data, old
    write("lammps-data", name + ".data", data.replace(old, new, 1))


atoms_line = next(l for l in D if l.strip().endswith(" atoms"))
xlo = next(l for l in D if "xlo xhi" in l)
ylo = next(l for l in D if "ylo yhi" in l)
data_edit("atoms-1e9", atoms_line, "1000000000 atoms")
data_edit("atoms-negative", atoms_line, "-5 atoms")
data_edit("atoms-huge", atoms_line, "99999999999999999999999 atoms")
data_edit("box-1e12", xlo, "0 1e12 xlo xhi")
data_edit("box-1e300", xlo, "-1e300 1e300 xlo xhi")
data_edit("box-inverted", xlo, "5 1 xlo xhi")
data_edit("box-nan", ylo, "0 nan ylo yhi")
if "xy xz yz" in data:
    tilt = next(l for l in D if "xy xz yz" in l)
    data_edit("tilt-1e10", tilt, "1e10 0 0 xy xz yz")
else:
    data_edit("tilt-1e10", ylo, ylo + "\n1e10 0 0 xy xz yz")
    data_edit("tilt-2.6e11", ylo, ylo + "\n2.6e11 0 0 xy xz yz")
data_edit("duplicate-atoms-section", "Atoms", "Atoms # twice\n\n1 1 1 1 0.5 0.5 0\n\nAtoms")
first_atom = D[D.index(next(l for l in D if l.startswith("Atoms"))) + 2]
tok = first_atom.split()
data_edit("atom-nan", first_atom, " ".join(tok[:-3] + ["nan"] + tok[-2:]))
data_edit("atom-id-1e9", first_atom, " ".join(["1000000000"] + tok[1:]))
data_edit("atom-id-negative", first_atom, " ".join(["-1"] + tok[1:]))
data_edit("atom-diameter-negative", first_atom, " ".join(tok[:2] + ["-1"] + tok[3:]))
second_atom = D[D.index(first_atom) + 1]
data_edit("atoms-coincide", second_atom,
          " ".join(second_atom.split()[:-5] + first_atom.split()[-5:]) if len(tok) > 5 else second_atom)
data_edit("jamscope-seed-minus-5", "seed=", "seed=-5 old=")

# ---- LAMMPS dump ------------------------------------------------------------------------------
dump = read("crystal.dump")
write("lammps-dump", "seed-crystal.dump", dump)
write("lammps-dump", "seed-two-snapshots.dump", dump + dump.replace("ITEM: TIMESTEP\n0", "ITEM: TIMESTEP\n1"))
common("lammps-dump", ".dump")


def dump_edit(name, old, new):
    assert old in dump, old
    write("lammps-dump", name + ".dump", dump.replace(old, new, 1))


dump_edit("atoms-1e9", "ITEM: NUMBER OF ATOMS\n16", "ITEM: NUMBER OF ATOMS\n1000000000")
dump_edit("atoms-negative", "ITEM: NUMBER OF ATOMS\n16", "ITEM: NUMBER OF ATOMS\n-16")
dump_edit("atoms-zero", "ITEM: NUMBER OF ATOMS\n16", "ITEM: NUMBER OF ATOMS\n0")
bounds = dump.split("ITEM: BOX BOUNDS")[1].split("\n")
dump_edit("box-1e300", bounds[1], "-1e300 1e300")
dump_edit("box-1e12", bounds[1], "0 1e12")
dump_edit("box-nan", bounds[2], "0 nan")
dump_edit("box-missing-line", bounds[2] + "\n", "")
dump_edit("no-atoms-item", "ITEM: ATOMS", "ITEM: ATOM")
dump_edit("columns-1000", "ITEM: ATOMS id", "ITEM: ATOMS " + " ".join("c%d" % k for k in range(1000)) + " id")
dump_edit("duplicate-column", "ITEM: ATOMS id", "ITEM: ATOMS id id")

# ---- presets ----------------------------------------------------------------------------------
preset = read("point.preset")
write("preset", "seed-point.preset", preset)
common("preset", ".preset")


def preset_edit(name, key, value):
    out_lines = [l for l in lines(preset) if not l.startswith(key + " ")]
    write("preset", name + ".preset", "\n".join(out_lines + ["%s = %s" % (key, value)]) + "\n")


for key, value in [("step", "1e-300"), ("step", "1e-15"), ("step", "1e-320"), ("step", "0"),
                   ("step", "-1"), ("step", "nan"), ("to", "-9.2e18"), ("to", "inf"),
                   ("pressure", "1e300"), ("pressure", "-1"), ("protocol", "twist"),
                   ("ensemble", ""), ("packing", "/dev/zero"), ("packing", "../" * 40 + "x"),
                   ("nosuchkey", "1")]:
    preset_edit("%s-%s" % (key, value.replace("/", "_").replace(".", "_")[:24] or "empty"), key, value)
write("preset", "duplicate-step.preset", preset + "step = 1e-2\n")
write("preset", "duplicate-packing.preset", preset + "packing = crystal.xyz\n")
write("preset", "no-equals.preset", preset + "step 1e-3\n")

# ---- command-line numbers ---------------------------------------------------------------------
for k, text in enumerate(["1", "0", "-0", "0.5", "1e-320", "4.9e-324", "1e400", "-1e400", "nan",
                          "NaN", "inf", "-inf", "infinity", "0x10", "1e", "e5", "+", "-", "++1",
                          "+-1", " 1", "1 ", "1,5", "1.5.5", "\u0661", "9" * 400, "0." + "0" * 400 + "1",
                          "1" + "\x00" + "2", "1e-5\n", "100", "100.0000000000000001", "2147483648",
                          "9223372036854775808", "-9223372036854775809", "1000001", "1e6", ""]):
    write("numbers", "case-%02d" % k, text)
