#!/usr/bin/env bash
# tests/sweep/test_lco_figures.sh SOURCE_DIR: scripts/lco_figures.py on a synthetic points table
# (NOT solver output) and on the committed docs/data/lco_points.csv.
# Synthetic: von Karman at 4 psi, 100 mm / 40 Hz on the coarse grid (41 x 31 x 45 nodes) and
# 110 mm / 42 Hz on the medium one (71 x 55 x 81), the same settings. Expected, by hand (Roache,
# Annu. Rev. Fluid Mech. 29, 1997, two grids, p = 2, F_s = 3): r = (316305 / 57195)^(1/3) =
# 1.7684, r^2 - 1 = 2.1273; amplitude: Richardson 110 + 10 / 2.1273 = 114.70 mm, GCI
# 3 x 10 / 2.1273 = 14.10 mm; frequency: 42.94 Hz, 2.82 Hz. A point without a coarse partner (other
# settings) gets no row.
# Three grids (Celik et al., J. Fluids Eng. 130, 078001, 2008): co-rotational at 5 psi made from
# f(h) = 60 + 30 h^1.5 mm and g(h) = 40 + 4 h^2 Hz with h = 1, 1/r32, 1/(r32 r21) on the coarse,
# medium and fine grids (r32 = 1.76841, r21 = (2474409 / 316305)^(1/3) = 1.98513), values
# written to 6 decimals: the observed orders must come back as 1.500 and 2.000, the extrapolated
# values as 60.00 mm and 40.00 Hz, GCI_fine = 1.25 |f1 - f2| / (r21^p - 1) = 5.70 mm and 0.41 Hz.
# Von Karman at 3 psi, 20 / 30 / 28 mm (oscillatory: eps32 = -10, eps21 = 2; the fixed point of the
# order equation with s = -1 is p = 2.7386, reported but not used) and 35 / 36 / 36 Hz
# (no change on the finest pair): noted so, with the two-grid values of the finest pair
# (r21^2 - 1 = 2.94074): 28 - 2 / 2.94074 = 27.32 mm, GCI 3 x 2 / 2.94074 = 2.04 mm; 36.00 Hz, 0.
# Co-rotational at 3 psi, 20 / 25 / 40 mm: divergent (|eps21| = 15 >= |eps32| = 5), no order, the
# finest pair's two-grid values (40 + 15 / 2.94074 = 45.10 mm, GCI 45 / 2.94074 = 15.30 mm); and
# 35 / 36 / 36.5 Hz, monotone: the order equation solved by bisection outside the script gives
# p = 1.4171, extrapolated 36.80 Hz, GCI_fine 1.25 x 0.5 / (r21^1.4171 - 1) = 0.38 Hz.
# The paper's baseline grid (the fine grid's nodes, not of the family) gets no row.
# Then: the three figures are PNG files; a wrong header, an unknown grid and
# a missing file end with exit 2 and say what is wrong, leaving no table.
set -uo pipefail
src=$1
dir=$(mktemp -d /tmp/aero_lco_figures_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(kept: $dir)" >&2; exit 1; }
hdr=grid,model,q_psi,amplitude_mm,spread_mm,frequency_hz,settings,dt_ms
cat > "$dir/points.csv" <<CSV
# synthetic
$hdr
coarse,von-karman,1.6,0,0,,default,0.4
coarse,von-karman,4.0,100.0,0.1,40.0,large,0.4
medium,von-karman,4.0,110.0,0.1,42.0,large,0.4
medium,von-karman,5.0,120.0,0.1,44.0,other,0.4
coarse,corotational,5.0,90.0,0.1,44.0,large,0.4
medium,corotational,5.0,72.756962,0.1,41.279071,large,0.4
fine,corotational,5.0,64.561047,0.1,40.324577,large,0.4
coarse,von-karman,3.0,20.0,0.1,35.0,large,0.4
medium,von-karman,3.0,30.0,0.1,36.0,large,0.4
fine,von-karman,3.0,28.0,0.1,36.0,large,0.4
baseline,corotational,5.0,70.0,0.1,40.5,large,0.4
coarse,corotational,3.0,20.0,0.1,35.0,large,0.4
medium,corotational,3.0,25.0,0.1,36.0,large,0.4
fine,corotational,3.0,40.0,0.1,36.5,large,0.4
CSV
"$src/scripts/lco_figures.py" --csv "$dir/points.csv" --out "$dir/img" --table "$dir/gc.csv" --table3 "$dir/gc3.csv" \
  > "$dir/log" 2>&1 || fail "synthetic table: exit $? ($(cat "$dir/log"))"
rows=$(grep -c '^coarse/medium,' "$dir/gc.csv")
[ "$rows" = 4 ] || fail "expected four coarse/medium rows (the 5 psi von Karman point has no coarse partner), got $rows"
rows=$(grep -c '^medium/fine,' "$dir/gc.csv")
[ "$rows" = 3 ] || fail "expected three medium/fine rows, got $rows"
line=$(grep '^corotational,3,' "$dir/gc3.csv") || fail "no three-grid row for 3 psi in $dir/gc3.csv"
expect="corotational,3,large,0.4,1.9851,1.7684,20.00,25.00,40.00,,45.10,15.30,divergent,35.00,36.00,36.50,1.417,36.80,0.38,"
[ "$line" = "$expect" ] || fail "three-grid row '$line', expected '$expect'"
line=$(grep '^coarse/medium,von-karman,4,' "$dir/gc.csv") || fail "no row for 4 psi in $dir/gc.csv"
expect="coarse/medium,von-karman,4,large,0.4,1.7684,100.00,110.00,114.70,14.10,40.00,42.00,42.94,2.82"
[ "$line" = "$expect" ] || fail "row '$line', expected '$expect'"
line=$(grep '^corotational,5,' "$dir/gc3.csv") || fail "no three-grid row for 5 psi in $dir/gc3.csv"
expect="corotational,5,large,0.4,1.9851,1.7684,90.00,72.76,64.56,1.500,60.00,5.70,,44.00,41.28,40.32,2.000,40.00,0.41,"
[ "$line" = "$expect" ] || fail "three-grid row '$line', expected '$expect'"
line=$(grep '^von-karman,3,' "$dir/gc3.csv") || fail "no three-grid row for 3 psi in $dir/gc3.csv"
expect="von-karman,3,large,0.4,1.9851,1.7684,20.00,30.00,28.00,2.739,27.32,2.04,oscillatory,35.00,36.00,36.00,,36.00,0.00,no change"
[ "$line" = "$expect" ] || fail "three-grid row '$line', expected '$expect'"
for f in lco_amplitude lco_frequency lco_amplitude_onset; do
  [ -s "$dir/img/$f.png" ] || fail "$f.png not written"
  head -c 8 "$dir/img/$f.png" | od -An -c | grep -q 'P   N   G' || fail "$f.png is not a PNG"
done
# The committed table of docs/results.md's runs gives its figures too.
"$src/scripts/lco_figures.py" --csv "$src/docs/data/lco_points.csv" --out "$dir/docs_img" --table "$dir/docs_gc.csv" \
  --table3 "$dir/docs_gc3.csv" \
  > "$dir/docs.log" 2>&1 || fail "docs/data/lco_points.csv: exit $? ($(cat "$dir/docs.log"))"
[ -s "$dir/docs_img/lco_amplitude.png" ] || fail "docs table: no amplitude figure"
# Bad input.
bad() {  # bad NAME CONTENT EXPECTED_MESSAGE
  printf '%b' "$2" > "$dir/$1.csv"
  rm -f "$dir/$1_gc.csv" "$dir/$1_gc3.csv"
  "$src/scripts/lco_figures.py" --csv "$dir/$1.csv" --out "$dir/img_$1" --table "$dir/$1_gc.csv" \
    --table3 "$dir/$1_gc3.csv" > "$dir/$1.log" 2>&1
  rc=$?
  [ $rc = 2 ] || fail "$1: exit $rc, expected 2 ($(cat "$dir/$1.log"))"
  grep -q "$3" "$dir/$1.log" || fail "$1: message '$(cat "$dir/$1.log")' lacks '$3'"
  [ ! -e "$dir/$1_gc.csv" ] && [ ! -e "$dir/$1_gc3.csv" ] || fail "$1: a table was written"
}
bad header "grid,model,q,amplitude_mm\\ncoarse,von-karman,4,1\\n" "expected grid,model,q_psi"
bad grid "$hdr\\nfinest,von-karman,4.0,1,0,40,large,0.4\\n" "grid 'finest'"
bad number "$hdr\\ncoarse,von-karman,four,1,0,40,large,0.4\\n" "data line 2"
"$src/scripts/lco_figures.py" --csv "$dir/nonexistent.csv" --table "$dir/m_gc.csv" --table3 "$dir/m_gc3.csv" \
  > "$dir/missing.log" 2>&1
[ $? = 2 ] && grep -q "no such file" "$dir/missing.log" || fail "a missing table: $(cat "$dir/missing.log")"
rm -rf "$dir"
echo "lco_figures: grid-convergence row as by hand, figures written, bad tables refused"
