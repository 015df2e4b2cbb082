#!/usr/bin/python3
"""Times SciPy's eigsh (ARPACK, shift-invert) on the Laplacians pcl_isomatch_bench --dump_laplacians
wrote, as BM_LaplacianEigenpairs times ours: the same matrices, the same count of smallest eigenpairs
of S φ = λ M φ, the same shift −1 / area. Every repetition runs once; the medians of wall-clock and
CPU time are reported, with the largest relative difference of SciPy's eigenvalues from ours.

Usage: scipy_eigsh.py LAPLACIANS_DIR OUTPUT.json [--repetitions R]
"""
import argparse
import json
import os
import platform
import statistics
import time

import numpy
import scipy
import scipy.io
import scipy.sparse
from scipy.sparse.linalg import eigsh


def measure(entry, folder, count, repetitions):
    stiffness = scipy.sparse.csc_matrix(scipy.io.mmread(os.path.join(folder, entry["stiffness"])))
    mass = scipy.sparse.diags(numpy.loadtxt(os.path.join(folder, entry["mass"])))
    sigma = -1.0 / entry["area"]
    walls, cpus = [], []
    for _ in range(repetitions):
        start, start_cpu = time.perf_counter(), time.process_time()
        values = eigsh(stiffness, k=count, M=mass, sigma=sigma, which="LM", return_eigenvectors=True)[0]
        walls.append(time.perf_counter() - start)
        cpus.append(time.process_time() - start_cpu)
    values = numpy.sort(values)
    ours = numpy.array(entry["eigenvalues"])
    nonzero = ours[1:]
    difference = float(numpy.max(numpy.abs(values[1:] - nonzero) / nonzero))
    return {"points": entry["points"], "rows": stiffness.shape[0], "wall_s": statistics.median(walls),
            "cpu_s": statistics.median(cpus), "max_relative_difference": difference}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("output")
    parser.add_argument("--repetitions", type=int, default=3)
    arguments = parser.parse_args()
    with open(os.path.join(arguments.folder, "laplacians.json")) as f:
        listing = json.load(f)
    results = [measure(entry, arguments.folder, listing["eigenpairs"], arguments.repetitions)
               for entry in listing["laplacians"]]
    report = {"scipy": scipy.__version__, "numpy": numpy.__version__, "python": platform.python_version(),
              "shape": listing["shape"], "eigenpairs": listing["eigenpairs"], "results": results}
    with open(arguments.output, "w") as f:
        json.dump(report, f, indent=2)
    for r in results:
        print(f"eigsh {r['points']} points: {r['wall_s']:.3f} s wall, {r['cpu_s']:.3f} s CPU (medians), "
              f"eigenvalues within {r['max_relative_difference']:.2e} of ours")


if __name__ == "__main__":
    main()
