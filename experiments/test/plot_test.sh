#!/usr/bin/env bash
# Renders every plot of a tiny run and checks each PNG decodes, is not
# blank and has a sensible size, and that each PDF exists.
set -euo pipefail
run="$1"; plot="$2"; spec="$3"
out="${TEST_TMPDIR}/run"
"$run" --spec="$spec" --out="$out" --threads=1 --trajectories=1 > /dev/null
"$plot" --run="$out"
/usr/bin/python3 - "$out/plots" <<'PY'
import os, sys
import matplotlib.image as mpimg
d = sys.argv[1]
expected = ["trajectories_dwa", "trajectories_aio_random", "metrics_over_agents", "usage"]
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
