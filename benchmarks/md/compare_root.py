"""Root attributes of two engine outputs, for compare_outputs.sh: equal but for the timing figures and
the git commit (exit 1 and their names on stderr otherwise). Also writes copies of both files with the
MD timing series /diagnostics/wall_seconds zeroed, for h5diff to compare the rest.
Usage: compare_root.py A B A_COPY B_COPY"""
import shutil
import sys

import h5py
import numpy as np

TIMING = {"wall_seconds", "setup_seconds", "simulation_seconds", "simulation_cpu_seconds",
          "collisions_per_cpu_second", "collisions_per_second", "events_per_second",
          "cell_updates_per_second", "git_commit"}


def same(x, y):
    x, y = np.asarray(x), np.asarray(y)
    return x.shape == y.shape and np.array_equal(x, y, equal_nan=x.dtype.kind == "f")


def main(a, b, a_copy, b_copy):
    with h5py.File(a) as fa, h5py.File(b) as fb:
        keys = (set(fa.attrs) | set(fb.attrs)) - TIMING
        bad = [k for k in sorted(keys) if k not in fa.attrs or k not in fb.attrs or not same(fa.attrs[k], fb.attrs[k])]
    for src, dst in ((a, a_copy), (b, b_copy)):
        shutil.copyfile(src, dst)
        with h5py.File(dst, "r+") as f:
            if "diagnostics/wall_seconds" in f:
                f["diagnostics/wall_seconds"][...] = 0.0
    if bad:
        print("root attributes differ:", ", ".join(bad), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:5]))
