#!/usr/bin/env bash
# `cosk render` and `cosk skeleton --cg` like a user: PNG and SVG written, labels and skeletons
# accepted, bad arguments exit 2, bad files exit 3.
#   cli_render_test.sh COSK WORK_DIR
set -euo pipefail
cosk=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
"$cosk" synth --family quadruped --count 1 --seed 3 --out "$work/s" --threads 1 >/dev/null
mesh=$(ls "$work"/s/*.off | head -1)
seg=${mesh%.off}.seg
"$cosk" skeleton "$mesh" --out "$work/k.ply" --cg "$work/k.cg" --threads 1 >/dev/null
head -1 "$work/k.cg" | grep -qE '^# D:3 NV:[0-9]+ NE:[0-9]+$' || { echo "bad .cg header"; exit 1; }
grep -q '^e 1 ' "$work/k.cg" || grep -qE '^e [0-9]+ 1$' "$work/k.cg" || { echo ".cg edges not 1-based"; exit 1; }
"$cosk" render "$mesh" --labels "$seg" --skeleton "$work/k.ply" --view front --size 96 --out "$work/a.png"
"$cosk" render "$mesh" --skeleton "$work/k.cg" --view side --out "$work/b.svg" --threads 1
"$cosk" render "$mesh" --out "$work/c.png" --view auto
[[ $(head -c 4 "$work/a.png" | tail -c 3) == PNG ]] || { echo "a.png is not a PNG"; exit 1; }
grep -q '<svg' "$work/b.svg" && grep -q 'data:image/png;base64,' "$work/b.svg" || { echo "bad SVG"; exit 1; }
[[ $(head -c 4 "$work/c.png" | tail -c 3) == PNG ]] || { echo "c.png is not a PNG"; exit 1; }
expect() {
  local want=$1; shift
  set +e
  "$cosk" "$@" >/dev/null 2>"$work/err"
  local rc=$?
  set -e
  [[ $rc == "$want" ]] || { echo "cosk $*: exit $rc, expected $want"; cat "$work/err"; exit 1; }
}
expect 2 render "$mesh" --out "$work/x.jpg"
expect 2 render "$mesh" --out "$work/x.png" --view diagonal
expect 2 render "$mesh"
echo 0 > "$work/short.seg"
expect 3 render "$mesh" --labels "$work/short.seg" --out "$work/x.png"
echo "garbage" > "$work/bad.cg"
expect 3 render "$mesh" --skeleton "$work/bad.cg" --out "$work/x.png"
expect 3 render "$work/missing.off" --out "$work/x.png"
echo ok
