#!/usr/bin/env bash
# prediction_error on the arena's indoor cells at 1 m/s: a row per world,
# predictor and horizon; errors grow with the horizon; replaying what people
# did before (the lattice's prediction) beats holding their velocity 2 s
# ahead once they have walked a while; in a hall of people stepping round
# each other the social-force rollout with the wish told from how they move
# beats holding their velocity; a bad flag is named.
set -euo pipefail
tool="$1"
out="$TEST_TMPDIR/errors.csv"
"$tool" --spec=experiments/specs/arena_eval_aio_fast.textproto --worlds=eval_indoor \
  --episodes=2 --max_time_s=90 --out="$out" > "$TEST_TMPDIR/table.txt" 2> /dev/null
grep -q "^all .*lattice_unforeseen" "$TEST_TMPDIR/table.txt"
/usr/bin/python3 - "$out" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
names = {"constant_velocity", "cv_walls", "turns", "lattice", "lattice_foreseen",
         "lattice_unforeseen", "constant_turn", "social", "social_wish"}
worlds = {r["world"] for r in rows}
assert worlds == {"eval_indoor 0", "eval_indoor 1", "eval_indoor 2", "all"}, worlds
assert {r["predictor"] for r in rows} == names
assert len(rows) == 4 * len(names) * 4, len(rows)
err = {(r["world"], r["predictor"], float(r["horizon_s"])): float(r["mean_m"]) for r in rows}
for p in names:
    e = [err[("all", p, h)] for h in (1.0, 2.0, 3.0, 4.0)]
    assert e == sorted(e) and e[0] > 0, (p, e)
assert err[("all", "lattice", 2.0)] < 0.8 * err[("all", "constant_velocity", 2.0)], err
assert all(int(r["samples"]) > 1000 for r in rows if r["world"] == "all")
PY
"$tool" --spec=experiments/specs/stress.textproto --worlds=hall_15 --episodes=2 \
  --max_time_s=60 --horizons=1,2 --out="$TEST_TMPDIR/hall.csv" > /dev/null 2>&1
/usr/bin/python3 - "$TEST_TMPDIR/hall.csv" <<'PY'
import csv, sys
err = {(r["predictor"], float(r["horizon_s"])): float(r["mean_m"])
       for r in csv.DictReader(open(sys.argv[1])) if r["world"] == "all"}
for h in (1.0, 2.0):
    assert err[("social_wish", h)] < 0.6 * err[("constant_velocity", h)], err
PY
if "$tool" --spec=experiments/specs/arena_eval_aio_fast.textproto --horizons=1,x \
    > /dev/null 2> "$TEST_TMPDIR/err.txt"; then
  echo "a bad --horizons was accepted"; exit 1
fi
grep -q "horizons: bad value 'x'" "$TEST_TMPDIR/err.txt"
echo "prediction_error: rows, growth with the horizon, replay beats velocity, the told wish beats velocity in a hall, bad flag named"
