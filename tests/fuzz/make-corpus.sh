#!/usr/bin/env bash
# Regenerates the fuzz corpus in tests/fuzz/corpus from a build tree: valid seeds written by
# jamscope-cli, each damaged in the ways the issue lists (text cases: make_text_corpus.py; HDF5
# cases: fuzz_make_corpus), and the inputs fuzzing found (found-*, kept as they are). The corpus is
# committed; run this only to change it.
#
#   tests/fuzz/make-corpus.sh build
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "$1" && pwd)
cli=$build/bin/jamscope-cli
out=$here/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export JAMSCOPE_RESOURCES=$here/../../resources

# Inputs that fuzzing found (found-*) are kept; everything else is written anew.
find "$out" -type f ! -name 'found-*' -delete 2>/dev/null || true
mkdir -p "$out"/{xyz,h5md,trajectory,lammps-data,lammps-dump,preset,numbers}
"$cli" generate --crystal --nx 4 --ny 4 --phi 0.9 --seed 2 -o "$tmp/crystal.xyz" >/dev/null
"$cli" convert "$tmp/crystal.xyz" "$tmp/crystal.h5" >/dev/null
"$cli" convert "$tmp/crystal.xyz" "$tmp/crystal.data" >/dev/null
cp "$JAMSCOPE_RESOURCES/presets/point.xyz" "$JAMSCOPE_RESOURCES/presets/point.preset" "$tmp/"
# A trajectory with one event (the point preset's contact forms near eta = 0.7267).
"$cli" strain "$tmp/point.xyz" --protocol poly --ensemble pressure --pressure 1e-4 --to 0.728 \
  --step 2e-3 -o "$tmp/point-run.h5" >/dev/null
# A LAMMPS text dump of the crystal (jamscope-cli reads dumps but does not write them).
python3 - "$tmp/crystal.xyz" "$tmp/crystal.dump" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
n = int(lines[0])
lattice = lines[1].split('Lattice="')[1].split('"')[0].split()
out = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(n), "ITEM: BOX BOUNDS pp pp pp",
       "0 " + lattice[0], "0 " + lattice[4], "-0.5 0.5", "ITEM: ATOMS id type x y z radius"]
for i, line in enumerate(lines[2:2 + n]):
    t = line.split()
    out.append("%d 1 %s %s 0 %s" % (i + 1, t[1], t[2], t[4]))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
python3 "$here/make_text_corpus.py" "$tmp" "$out"
cp "$tmp/crystal.h5" "$out/h5md/seed-crystal.h5"
cp "$tmp/point-run.h5" "$out/trajectory/seed-point-run.h5"
for folder in h5md trajectory; do
  printf '' >"$out/$folder/empty.h5"
  python3 -c "import random, sys; r = random.Random(5); sys.stdout.buffer.write(b'\x89HDF\r\n\x1a\n' * (sys.argv[1] == 'sig') + bytes(r.randrange(256) for _ in range(4096)))" sig >"$out/$folder/binary-hdf5-signature.h5"
  python3 -c "import random, sys; r = random.Random(6); sys.stdout.buffer.write(bytes(r.randrange(256) for _ in range(4096)))" >"$out/$folder/binary.h5"
  head -c 2048 "$tmp/crystal.h5" >"$out/$folder/truncated-2048.h5"
done
"$build/bin/fuzz_make_corpus" "$tmp/crystal.h5" "$tmp/point-run.h5" "$out/h5md" "$out/trajectory"
du -sh "$out"
for folder in "$out"/*; do echo "$(ls "$folder" | wc -l) $(basename "$folder")"; done
