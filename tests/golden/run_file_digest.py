#!/usr/bin/env python3
"""Digests of a run file's data, for the golden regression tier.

Prints one line per dataset of /series, /summary and /checkpoint (and every other group but
/snapshots' bulk fields): the path, dtype, shape and the SHA-256 of its bytes, then the
dataset attributes. Root attributes that differ from run to run by design (created_utc,
wall_seconds, git_describe, solver_version, threads) and datasets of wall-clock time (a name with
"wall") are left out; everything else must be bit-identical between two runs of the same scene.

usage: run_file_digest.py RUN.h5
"""
import hashlib
import sys

import h5py
import numpy

VARYING_ROOT_ATTRIBUTES = {"created_utc", "wall_seconds", "git_describe", "solver_version", "threads"}


def text(value):
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, numpy.ndarray):
        return hashlib.sha256(numpy.ascontiguousarray(value).tobytes()).hexdigest()
    return repr(value)


def main(path):
    lines = []
    with h5py.File(path, "r") as f:
        for name in sorted(f.attrs):
            if name not in VARYING_ROOT_ATTRIBUTES:
                lines.append(f"/@{name} {text(f.attrs[name])}")

        def visit(name, item):
            if "wall" in name.rsplit("/", 1)[-1]:
                return
            if isinstance(item, h5py.Dataset):
                data = numpy.ascontiguousarray(item[()])
                digest = hashlib.sha256(data.tobytes()).hexdigest()
                lines.append(f"/{name} {data.dtype.str} {list(data.shape)} {digest}")
            for attribute in sorted(item.attrs):
                lines.append(f"/{name}@{attribute} {text(item.attrs[attribute])}")

        f.visititems(visit)
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
