#!/usr/bin/env python3
"""The headline values of the golden runs, one line each: the run, the value with its units,
and the dataset it comes from. The digests protect them bit for bit; this list says which
numbers moved when the digests change (scripts/update-golden.sh rewrites tests/golden/values.txt).

usage: golden_values.py RUN_DIR
"""
import sys

import h5py
import numpy

# (run, name, dataset, how): "value" a scalar summary, "last" the last row of a series, "t90"
# the first time a series reaches 90 % of its last value.
VALUES = [
    ("predict", "final_mass_loss_ratio", "summary/final_mass_loss_ratio", "value"),
    ("predict", "t90_mass_loss", "series/mass_loss_ratio", "t90"),
    ("predict", "final_axial_strain", "summary/final_axial_strain", "value"),
    ("predict", "onset_time", "summary/onset_time", "value"),
    ("predict-fitted", "final_mass_loss_ratio", "summary/final_mass_loss_ratio", "value"),
    ("rve", "final_mass_loss_ratio", "summary/final_mass_loss_ratio", "value"),
    ("rve", "t90_mass_loss", "series/mass_loss_ratio", "t90"),
    ("rve", "critical_gradient", "summary/critical_gradient", "value"),
    ("rve", "prepared_void_ratio", "summary/prepared_void_ratio", "value"),
    ("triaxial", "peak_deviatoric_stress", "summary/peak_deviatoric_stress", "value"),
    ("triaxial", "peak_axial_strain", "summary/peak_axial_strain", "value"),
    ("triaxial", "final_volumetric_strain", "summary/final_volumetric_strain", "value"),
    ("dam", "eroded_fraction", "summary/eroded_fraction", "value"),
    ("dam", "final_settlement_slope_crest", "series/settlement_slope_crest", "last"),
    ("dam", "final_settlement_slope_toe", "series/settlement_slope_toe", "last"),
    ("dam", "t90_settlement_slope_toe", "summary/t90_settlement_slope_toe", "value"),
    ("dam", "t90_fines_loss_slope_toe", "summary/t90_fines_loss_slope_toe", "value"),
]


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def main(directory):
    for run, name, path, how in VALUES:
        with h5py.File(f"{directory}/{run}.h5", "r") as f:
            data = f[path]
            values = numpy.atleast_1d(data[()])
            unit = text(data.attrs.get("units", "-"))
            if how == "t90":
                value = float(f["series/t"][numpy.argmax(values >= 0.9 * values[-1])])
                unit = text(f["series/t"].attrs.get("units", "s"))
            else:
                value = float(values[-1])
        print(f"{run:15} {name:30} {value:.17g} {unit}  # /{path}{', 90 % of its last value' if how == 't90' else ''}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
