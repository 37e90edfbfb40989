"""Reads a run file written by run_file_test with h5py and checks it independently.

Usage: read_run_file.py RUN.h5 ROWS    (exit status 0 when every check holds)
"""
import math
import sys

import h5py

path, rows = sys.argv[1], int(sys.argv[2])
with h5py.File(path, "r") as f:
    attrs = f.attrs
    assert attrs["schema_version"] == 2, attrs["schema_version"]
    assert attrs["solver"] == "test", attrs["solver"]
    assert attrs["scene"] == "round-trip"
    assert attrs["seed"] == 42 and attrs["threads"] == 2
    assert attrs["scene_toml"].startswith('kind = "element"')
    assert attrs["complete"] == 1
    for name in ("git_describe", "created_utc", "wall_seconds"):
        assert name in attrs, name
    series = f["series"]
    t = series["t"][...]
    loss = series["mass_loss_ratio"][...]
    assert series["t"].attrs["units"] == "s"
    assert series["mass_loss_ratio"].attrs["units"] == "-"
    assert series["t"].chunks is not None and series["t"].maxshape == (None,)
    assert len(t) == rows and len(loss) == rows, (len(t), len(loss))
    for r in range(rows):
        assert t[r] == 0.5 * r, (r, t[r])
        assert loss[r] == math.sin(0.001 * r) / 3.0, (r, loss[r])
    assert f["summary/final_mass_loss"][()] == 0.125
    assert f["summary/critical_gradient"].attrs["description"] == "gradient at onset"
print("h5py read", rows, "rows: ok")
