#!/usr/bin/env python3
"""The dam twin experiment's readings: fem_ref's run of a held-out dam (its series exported as
CSV by `suffusion export --series`) sampled daily, with the sensors' noise and gaps, written as
the readings `suffusion monitor` takes (configs/scenes/monitor/NAME-readings.csv) and the truth
they were made from (NAME-truth.csv).

    scripts/make-monitor-twin.py SERIES.csv OUT_DIR [NAME]    (NAME: dam-twin by default)

The truth is fem_ref's; the readings: the head drop (exact: the reservoir's gauge), the crest and
slope-crest and slope-toe settlement in mm with noise 0.3 mm (fem_ref's piezometer heads at
these points are 0, above the seepage; the seepage point's is the head itself); every
reading on days 120 to 134 missing (an outage) and one day in ten at random; seeded, so the
file is the same on every machine."""
import bisect
import csv
import random
import sys

DAYS = 350
SETTLEMENT_NOISE_MM = 0.3
OUTAGE = range(120, 135)


def columns(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    names = [h.split(" ")[0] for h in rows[0]]
    data = {n: [float(r[i]) for r in rows[1:]] for i, n in enumerate(names)}
    return data


def at(t, ts, ys):
    """Linear interpolation of (ts, ys) at t."""
    k = bisect.bisect_left(ts, t)
    if k == 0:
        return ys[0]
    if k >= len(ts):
        return ys[-1]
    w = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
    return ys[k - 1] + w * (ys[k] - ys[k - 1])


def main():
    series, out_dir = sys.argv[1], sys.argv[2]
    name = sys.argv[3] if len(sys.argv) > 3 else "dam-twin"
    data = columns(series)
    ts = data["t"]
    rng = random.Random(2026)
    with open(f"{out_dir}/{name}-truth.csv", "w", newline="") as f_truth, \
         open(f"{out_dir}/{name}-readings.csv", "w", newline="") as f_read:
        truth = csv.writer(f_truth, lineterminator="\n")
        readings = csv.writer(f_read, lineterminator="\n")
        truth.writerow(["time_d", "head_m", "settlement_crest_m", "settlement_slope_toe_m", "fines_content_crest",
                        "eroded_fraction"])
        readings.writerow(["time_d", "head_m", "settlement_crest_mm", "settlement_slope_crest_mm",
                           "settlement_toe_mm"])
        for day in range(1, DAYS + 1):
            t = day * 86400.0
            value = {n: at(t, ts, data[n]) for n in ("head_drop", "settlement_crest", "settlement_slope_toe",
                                                      "fines_content_crest", "eroded_fraction", "settlement_slope_crest")}
            truth.writerow([day] + [f"{value[n]:.9g}" for n in ("head_drop", "settlement_crest", "settlement_slope_toe",
                                                                 "fines_content_crest", "eroded_fraction")])
            noise = [rng.gauss(0.0, SETTLEMENT_NOISE_MM), rng.gauss(0.0, SETTLEMENT_NOISE_MM),
                     rng.gauss(0.0, SETTLEMENT_NOISE_MM)]
            if day in OUTAGE or rng.random() < 0.1:
                continue
            readings.writerow([day, f"{value['head_drop']:.4f}",
                               f"{value['settlement_crest'] * 1e3 + noise[0]:.3f}",
                               f"{value['settlement_slope_crest'] * 1e3 + noise[2]:.3f}",
                               f"{value['settlement_slope_toe'] * 1e3 + noise[1]:.3f}"])


if __name__ == "__main__":
    main()
