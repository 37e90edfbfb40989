#!/usr/bin/env python3
"""Writes the dam sweep's scenes (configs/scenes/fem/dam-sweep/): 28 coarse-mesh runs of the
thesis §7.4 dam over head level and history shape (steady, rising, seasonal), f_c0, k_0,
lambda_e and the skeleton, each with its twin without erosion (rate 0: the consolidation alone,
which the erosion's share of the settlement is measured against), and three 0.5 m-mesh runs
(with twins) as the accuracy reference of the coarse mesh. The design is a fixed rotation through
the levels, so that every level meets every history shape. Run from the repository root."""
import math
import os

OUT = "configs/scenes/fem/dam-sweep"
SHAPES = ["steady"] * 10 + ["rising"] * 10 + ["seasonal"] * 8
HEADS_M = [2.0, 3.0, 4.0, 5.0]
FINES = [0.3, 0.35, 0.4]
PERMEABILITY_M_S = [5.0e-5, 7.5e-5, 1.0e-4]
RATES = [1.5e3, 2.5e3, 4.0e3]
SKELETONS = ["elastic", "critical_state"]

# The monitor's points, then the candidate cells of the dam model: along the dam's axis and along
# the foundation at mid-depth, from the seepage point outward.
MONITOR = [("crest", 0.0, 10.5), ("slope_crest", 4.0, 10.5), ("slope_toe", 16.0, 4.5), ("seepage_point", 0.5, 0.0)]
AXIS_Y = [1.0, 3.0, 5.5, 8.0, 10.0]
FOUNDATION_X = [2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 21.0, 24.0]
CELLS = [(f"c{k:02d}", 0.5, y) for k, y in enumerate(AXIS_Y)] + [
    (f"c{k + len(AXIS_Y):02d}", x, 2.25) for k, x in enumerate(FOUNDATION_X)]


def history(shape, head):
    if shape == "steady":
        return [0.0], [head]
    if shape == "rising":
        return [0.0, 200.0], [0.25 * head, head]
    days = [30.0 * k for k in range(13)]
    return days, [round(head * (0.7 + 0.3 * math.sin(2.0 * math.pi * d / 365.0)), 4) for d in days]


def scene(name, description, shape, head, fines, k0, rate, skeleton, element_size):
    days, heads = history(shape, head)
    points = MONITOR + CELLS
    fmt = lambda xs: "[" + ", ".join(f"{x:g}" for x in xs) + "]"
    return f"""# Written by scripts/make-dam-sweep.py: {description}
kind = "fem"
name = "{name}"
description = "{description}"

[mesh]
element_size = {element_size:g}

[seepage]
history_times = {fmt(days)}
history_heads = {fmt(heads)}

[soil]
initial_fines_content = {fines:g}
permeability = {k0:g}
skeleton = "{skeleton}"

[erosion]
rate_coefficient = {rate:g}

[time]
initial_step = {10.0 * element_size ** 2:g}

[output]
times = [350]
watch_names = "{' '.join(p[0] for p in points)}"
watch_x = {fmt([p[1] for p in points])}
watch_y = {fmt([p[2] for p in points])}
"""


def write(name, text):
    with open(os.path.join(OUT, name + ".toml"), "w") as f:
        f.write(text)


def main():
    os.makedirs(OUT, exist_ok=True)
    cases = []
    for k, shape in enumerate(SHAPES):
        cases.append((f"run{k:02d}-{shape}", shape, HEADS_M[k % 4], FINES[k % 3], PERMEABILITY_M_S[(k // 3) % 3],
                      RATES[(k // 2) % 3], SKELETONS[(k // 4) % 2]))
    fine = {"run03-steady", "run13-rising", "run22-seasonal"}
    for name, shape, head, fines, k0, rate, skeleton in cases:
        sizes = [(1.0, "")] + ([(0.5, "fine-")] if name in fine else [])
        for size, prefix in sizes:
            what = (f"{shape} head {head:g} m, f_c0 {fines:g}, k_0 {k0:g} m/s, lambda_e {rate:g}, {skeleton} skeleton, "
                    f"{size:g} m mesh")
            write(prefix + name, scene(prefix + name, what, shape, head, fines, k0, rate, skeleton, size))
            write(prefix + name + "-off", scene(prefix + name + "-off", what + ", no erosion", shape, head, fines, k0,
                                                0.0, skeleton, size))


if __name__ == "__main__":
    main()
