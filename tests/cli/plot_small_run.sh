#!/usr/bin/env bash
# Test of scripts/sweep and scripts/plot (issue #5), the ctest entry plot_small_run:
#
#   plot_small_run.sh --mpiexec MPIEXEC --wetdem WETDEM --out DIR
#
#  1. unit checks of the helpers of scripts/plot and scripts/sweep (bridge-volume PDF integrates to
#     1, bin edges, Fr and Bo, grouping of runs, --set value text, variant names);
#  2. scripts/plot on synthetic runs that follow the output contract (tests/cli/fake_run.py: the
#     paper's three sweeps): every figure is written;
#  3. a 2-variant sweep of tests/cli/drum_tiny.toml (dry and wet, --np 1 --jobs 2) with the real
#     executable, then scripts/plot on it: every expected PNG exists, is a PNG of sensible size and
#     is not blank; a second invocation of the sweep skips both variants; a variant without
#     summary.json is resumed from its checkpoint;
#  4. a sweep file with a bad key (top level, and a case key) exits non-zero with one clear line.
# Prints "plot_small_run.sh: OK" at the end on success (matched by the ctest entry).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
py=/usr/bin/python3
mpiexec=mpirun
wetdem=$repo/build/wetdem
out=
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec=$2; shift 2 ;;
        --wetdem) wetdem=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        *) echo "plot_small_run.sh: unknown argument $1" >&2; exit 2 ;;
    esac
done
[ -n "$out" ] || { echo "usage: plot_small_run.sh [--mpiexec M] [--wetdem W] --out DIR" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$out"
mkdir -p "$out"
fail() { echo "plot_small_run.sh: FAILED: $*" >&2; exit 1; }

# checks that every PNG named on stdin exists, is a PNG of at least 300x200 pixels and not blank
check_pngs() {
    "$py" - "$@" <<'EOF'
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import numpy as np
bad = []
for p in sys.argv[1:]:
    try:
        with open(p, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                bad.append("%s: not a PNG" % p); continue
        img = mpimg.imread(p)
    except OSError as e:
        bad.append("%s: %s" % (p, e)); continue
    h, w = img.shape[:2]
    rgb = img[..., :3].astype(float)
    if h < 200 or w < 300:
        bad.append("%s: only %dx%d pixels" % (p, w, h))
    elif rgb.std() < 0.03:
        bad.append("%s: blank (pixel std %.4f)" % (p, rgb.std()))
    # something drawn besides text and axes: at least 0.2 % of the pixels coloured (not grey)
    elif np.mean((rgb.max(axis=2) - rgb.min(axis=2)) > 0.1) < 0.002:
        bad.append("%s: hardly any colour (%.3f of the pixels)" % (p, np.mean((rgb.max(axis=2) - rgb.min(axis=2)) > 0.1)))
    else:
        print("  ok %dx%d std %.3f %s" % (w, h, rgb.std(), p))
if bad:
    print("\n".join(bad), file=sys.stderr)
    sys.exit(1)
EOF
}

# --- 1. unit checks of the helpers ------------------------------------------------------------
echo "plot_small_run.sh: 1. helper checks"
"$py" - "$repo" <<'EOF' || fail "helper checks"
import importlib.util, importlib.machinery, math, sys, os
import numpy as np
repo = sys.argv[1]
def load(name, path):
    loader = importlib.machinery.SourceFileLoader(name, path)
    spec = importlib.util.spec_from_loader(name, loader)
    m = importlib.util.module_from_spec(spec)
    loader.exec_module(m)
    return m
plot = load("wetdem_plot", os.path.join(repo, "scripts", "plot"))
sweep = load("wetdem_sweep", os.path.join(repo, "scripts", "sweep"))

# bridge-volume PDF: integrates to 1 over the bins, uses the rows of the last 0.3 s only
edges = np.linspace(0, 1, 41)
rng = np.random.default_rng(3)
times = np.arange(0, 1.0001, 0.01)
counts = rng.integers(0, 50, size=(len(times), 40)).astype(float)
counts[times < 0.69] = 1e6          # rows outside the window must not count
pdf, mean_n, rows = plot.bridge_pdf(times, counts, edges)
assert abs(np.sum(pdf * np.diff(edges)) - 1.0) < 1e-12, np.sum(pdf * np.diff(edges))
assert rows == 31, rows
assert abs(mean_n - counts[times >= 0.7 - 1e-9].sum(axis=1).mean()) < 1e-9
one = np.zeros((1, 40)); one[0, -1] = 7
pdf1, n1, _ = plot.bridge_pdf([0.5], one, edges)
assert abs(pdf1[-1] - 40.0) < 1e-12 and n1 == 7          # all at V_max: density 1 / bin width
assert plot.bridge_pdf([0.1], np.zeros((1, 40)), edges)[0] is None
uneven = np.array([0, 0.1, 0.5, 1.0])
p2, _, _ = plot.bridge_pdf([0, 1], np.array([[1, 2, 3], [4, 5, 6]], float), uneven)
assert abs(np.sum(p2 * np.diff(uneven)) - 1) < 1e-12

# histogram column names -> bin edges
names, e = plot.histogram_bins(["time"] + ["vb_over_vmax_%.3f_%.3f" % (a, b) for a, b in zip(edges[:-1], edges[1:])][::-1])
assert len(names) == 40 and names[0] == "vb_over_vmax_0.000_0.025" and np.allclose(e, edges)

# bin edges from centres
assert np.allclose(plot.bin_edges([0.5, 1.5, 2.5]), [0, 1, 2, 3])
assert np.allclose(plot.bin_edges([2.0], 0.5), [1.75, 2.25])

# Fr and Bo of the paper (PAPER.md): Fr(5..45 RPM) = 0.041..0.370, Bo = 0.68, sigma cos theta = 0.01747
fr = plot.froude_of([5, 25, 45], 0.0605)
assert np.allclose(fr, [0.041, 0.206, 0.370], atol=1e-3), fr
assert abs(plot.bond_of(0.01859, 20, 1.25e-3, 2500) - 0.684) < 1e-3
for sigma, bo in [(0.0046475, 0.17), (0.009295, 0.34), (0.01859, 0.68), (0.03718, 1.36)]:
    assert abs(plot.bond_of(sigma, 20, 1.25e-3, 2500) - bo) < 0.01 * bo + 0.005, (sigma, bo)

# grouping: the context with the most distinct varied values wins, duplicates drawn once
class R:
    def __init__(self, name, **kw):
        self.name, self.path = name, "/x/" + name
        self.__dict__.update(kw)
rs = [R("a%d" % i, beta=b, cd=0.5, bond=0.68) for i, b in enumerate([0.03, 0.1, 0.6])] + \
     [R("b0", beta=0.6, cd=0.5, bond=0.68), R("c0", beta=0.6, cd=0.5, bond=1.36)]
chosen, left, ctx = plot.select(rs, ["beta", "cd"], ["bond"])
assert sorted(r.name for r in chosen) == ["a0", "a1", "a2"], [r.name for r in chosen]
assert [r.name for r in left] == ["c0"] and ctx == {"bond": 0.68}
chosen, left, ctx = plot.select(rs, ["bond"], ["beta", "cd"])
assert ctx == {"beta": 0.6, "cd": 0.5} and len(chosen) == 2

# default output directory
assert plot.default_out(["/r/s/a"]) == "/r/s/a/figures"
assert plot.default_out(["/r/s/a", "/r/s/b"]) == "/r/s/figures"

# sweep: --set value text and variant names
assert sweep.toml_value(True) == "true" and sweep.toml_value(5) == "5" and sweep.toml_value(0.058) == "0.058"
assert sweep.toml_value("linear") == '"linear"' and sweep.toml_value([True, False, 1.5]) == "[true,false,1.5]"
assert sweep.name_value(0.0) == "0" and sweep.name_value(10.0) == "10" and sweep.name_value("a/b") == "a-b"
assert sweep.flatten({"drum": {"rpm": [1]}, "time.end_time": 2}) == {"drum.rpm": [1], "time.end_time": 2}
print("  helper checks passed")
EOF

# --- 2. scripts/plot on synthetic runs --------------------------------------------------------
echo "plot_small_run.sh: 2. synthetic runs (tests/cli/fake_run.py)"
"$py" "$here/fake_run.py" --paper-set "$out/fake"
"$py" "$here/fake_run.py" "$out/fake_no_maps" --no-maps --wet
"$repo/scripts/plot" "$out"/fake/*/* --out "$out/fake/figures" >"$out/fake_pngs.txt" 2>"$out/fake_notes.txt" \
    || { cat "$out/fake_notes.txt" >&2; fail "scripts/plot on the synthetic runs"; }
for f in fig2_angle_vs_rpm fig2_surface_profiles fig3_flow_maps fig4_angle_vs_beta fig5_bridge_pdf \
         fig6_angle_vs_capillary_force fig7_maps angle_series "bed_liquid_drum.rpm=45" \
         "bed_liquid_liquid.surface_tension=0.03718"; do
    grep -qx "$out/fake/figures/$f.png" "$out/fake_pngs.txt" || fail "synthetic: $f.png not listed"
done
[ "$(wc -l <"$out/fake_pngs.txt")" -eq 32 ] || fail "synthetic: $(wc -l <"$out/fake_pngs.txt") PNGs listed, expected 32"
check_pngs $(cat "$out/fake_pngs.txt") >/dev/null || fail "synthetic PNGs"
# a run without maps.h5: the map figures are skipped with a reason, the others drawn
"$repo/scripts/plot" "$out/fake_no_maps" >"$out/no_maps_pngs.txt" 2>"$out/no_maps_notes.txt" || fail "plot without maps"
grep -q "fig7_maps: skipped: no wet run has maps.h5" "$out/no_maps_notes.txt" || fail "no reason for skipping fig7"
grep -q "fig2: skipped: no dry runs" "$out/no_maps_notes.txt" || fail "no reason for skipping fig2"
grep -q "fig5_bridge_pdf.png" "$out/no_maps_pngs.txt" || fail "fig5 missing without maps"

# --- 3. a real sweep of the tiny drum ---------------------------------------------------------
echo "plot_small_run.sh: 3. sweep of tests/cli/drum_tiny.toml"
cat >"$out/tiny_sweep.toml" <<EOF
case = "$here/drum_tiny.toml"
out = "$out/tiny"
[vary]
"liquid.enabled" = [false, true]
EOF
sweep=("$repo/scripts/sweep" "$out/tiny_sweep.toml" --np 1 --jobs 2 --wetdem "$wetdem" --mpiexec "$mpiexec")
"${sweep[@]}" | tee "$out/sweep1.txt" || fail "the sweep failed"
for v in liquid.enabled=false liquid.enabled=true; do
    [ -f "$out/tiny/$v/summary.json" ] || fail "$v has no summary.json"
    [ -s "$out/tiny/$v/log.txt" ] || fail "$v has no log.txt"
done
grep -q "plot $out/tiny/\*" "$out/sweep1.txt" || fail "the sweep did not print the plot command"

"${sweep[@]}" | tee "$out/sweep2.txt" || fail "the second sweep failed"
grep -q "skip liquid.enabled=false: finished" "$out/sweep2.txt" || fail "second sweep did not skip the dry variant"
grep -q "skip liquid.enabled=true: finished" "$out/sweep2.txt" || fail "second sweep did not skip the wet variant"
grep -q "2 variant(s), 0 to run" "$out/sweep2.txt" || fail "second sweep ran something"

rm "$out/tiny/liquid.enabled=true/summary.json"
"${sweep[@]}" | tee "$out/sweep3.txt" || fail "the resuming sweep failed"
grep -q "liquid.enabled=true: resumed from checkpoint_0000060000.h5" "$out/sweep3.txt" || fail "not resumed from the checkpoint"
[ -f "$out/tiny/liquid.enabled=true/summary.json" ] || fail "the resumed variant has no summary.json"

"$repo/scripts/plot" "$out"/tiny/* >"$out/tiny_pngs.txt" 2>"$out/tiny_notes.txt" \
    || { cat "$out/tiny_notes.txt" >&2; fail "scripts/plot on the tiny sweep"; }
cat "$out/tiny_notes.txt"
expected=()
for f in fig2_angle_vs_rpm fig2_surface_profiles fig3_flow_maps fig4_angle_vs_beta fig5_bridge_pdf \
         fig6_angle_vs_capillary_force fig7_maps angle_series \
         "bed_liquid_liquid.enabled=false" "bed_liquid_liquid.enabled=true"; do
    p="$out/tiny/figures/$f.png"
    grep -qx "$p" "$out/tiny_pngs.txt" || fail "$f.png was not written (stdout: $(tr '\n' ' ' <"$out/tiny_pngs.txt"))"
    expected+=("$p")
done
check_pngs "${expected[@]}" || fail "the PNGs of the tiny sweep"
# one run alone: its figures go to RUN_DIR/figures
"$repo/scripts/plot" "$out/tiny/liquid.enabled=true" >"$out/one_pngs.txt" 2>/dev/null || fail "plot of one run"
grep -qx "$out/tiny/liquid.enabled=true/figures/fig7_maps.png" "$out/one_pngs.txt" || fail "one run: no fig7 in RUN_DIR/figures"

# --- 4. bad sweep files -------------------------------------------------------------------------
echo "plot_small_run.sh: 4. bad sweep files"
expect_one_error() {   # TEXT SWEEP_FILE: exit code 2 and exactly one stderr line, containing TEXT
    local rc=0
    "$repo/scripts/sweep" "$2" --np 1 --wetdem "$wetdem" --mpiexec "$mpiexec" >"$out/bad.out" 2>"$out/bad.err" || rc=$?
    [ "$rc" -ne 0 ] || fail "$2: exit code 0"
    [ "$(wc -l <"$out/bad.err")" -eq 1 ] || fail "$2: $(wc -l <"$out/bad.err") lines on stderr: $(cat "$out/bad.err")"
    grep -qF "$1" "$out/bad.err" || fail "$2: the error does not name $1: $(cat "$out/bad.err")"
    [ ! -d "$out/bad_runs" ] || fail "$2: a variant was started"
    echo "  ok (exit $rc): $(cat "$out/bad.err")"
}
printf 'case = "%s"\nout = "%s"\n[vray]\n"drum.rpm" = [5]\n' "$here/drum_tiny.toml" "$out/bad_runs" >"$out/bad_top.toml"
expect_one_error "'vray'" "$out/bad_top.toml"
printf 'case = "%s"\nout = "%s"\n[vary]\n"drum.rmp" = [5, 15]\n' "$here/drum_tiny.toml" "$out/bad_runs" >"$out/bad_key.toml"
expect_one_error "drum.rmp" "$out/bad_key.toml"
printf 'case = "%s"\nout = "%s"\n[vary]\n"drum.rpm" = 5\n' "$here/drum_tiny.toml" "$out/bad_runs" >"$out/bad_list.toml"
expect_one_error "non-empty list" "$out/bad_list.toml"

echo "plot_small_run.sh: OK"
