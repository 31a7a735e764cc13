#!/usr/bin/env bash
# Renders every plot of a tiny run, a tiny sweep and the shipped switch's
# training curves, and checks each PNG decodes, is not blank and has a
# sensible size, and that each PDF exists.
set -euo pipefail
run="$1"; plot="$2"; spec="$3"; sweep="$4"; sweep_spec="$5"; training="$6"
out="${TEST_TMPDIR}/run"
"$run" --spec="$spec" --out="$out" --threads=1 --trajectories=1 > /dev/null
"$plot" --run="$out"
"$sweep" --sweep="$sweep_spec" --out="$out/sweep" --threads=1 --quiet > /dev/null
"$plot" --run="$out/sweep"
mkdir -p "$out/training"
cp "$training"/metrics.csv "$training"/eval.csv "$out/training/"
"$plot" --run="$out/training"
/usr/bin/python3 - "$out" <<'PY'
import os, sys
import matplotlib.image as mpimg
d = sys.argv[1]
expected = ["plots/trajectories_dwa", "plots/trajectories_aio_random",
            "plots/metrics_over_agents", "plots/usage", "sweep/plots/sweep_count",
            "training/plots/training_curves"]
for stem in expected:
    png = os.path.join(d, stem + ".png")
    pdf = os.path.join(d, stem + ".pdf")
    assert os.path.getsize(pdf) > 1000, pdf
    img = mpimg.imread(png)
    h, w = img.shape[:2]
    assert 300 <= w <= 6000 and 200 <= h <= 6000, (png, w, h)
    assert img[..., :3].std() > 0.02, (png, "blank")
    print(f"ok {stem}: {w}x{h}")
PY
