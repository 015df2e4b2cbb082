#!/usr/bin/env python3
"""Writes docs/RESULTS.md from the output folders of bench/table1.sh (standard library only)."""
import csv
import pathlib
import platform
import re
import shutil
import subprocess
import sys

import spectral_weights
from dissimilarity_csv import read_matrix

# Table 1 of Ruggeri & Saupe 2008 (their 24 models), for comparison: P50, P100, BEP(=ST), RP(=FT), NN.
PAPER = {
    "Our method FPS": (100.0, 99.1, 98.6, 97.2, 100.0),
    "Our method US": (96.5, 95.4, 95.8, 91.7, 95.8),
    "Osada02 G2 FPS": (92.5, 88.3, 87.5, 79.2, 91.7),
    "Hamza03": (92.3, 87.8, 90.3, 77.8, 87.5),
    "Memoli05": (85.2, 79.4, 80.6, 69.4, 79.2),
    "Osada02 G2": (87.7, 79.8, 84.7, 62.5, 83.3),
    "Depth-images": (64.1, 55.1, 55.6, 40.3, 54.2),
    "Osada02 D2": (52.4, 43.8, 50.0, 31.9, 37.5),
}
TITLES = {"fps_area": "Our method FPS + area", "fps": "Our method FPS", "us": "Our method US",
          "g2fps": "Osada02 G2 FPS", "hamza03": "Hamza03", "g2": "Osada02 G2", "d2": "Osada02 D2", "esf": "PCL ESF",
          "area": "Surface area alone", "spectral": "Spectral matching", "spectral_size": "Spectral matching + area",
          "hks": "HKS rows alone", "shapedna": "ShapeDNA", "shapedna_size": "ShapeDNA, size kept",
          "shapedna20": "ShapeDNA K = 20"}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def protocol_section(results, docs, protocol, title):
    folder = results / protocol
    metrics = sorted(rows(folder / "metrics.csv"), key=lambda r: -float(r["FT"]))
    timings = {r["method"]: r for r in rows(folder / "timings.csv")}
    command = (results / f"{protocol}.command").read_text().strip()
    out = [f"## {title}", "", f"Command: `{command}`", "",
           "| method | NN | FT (RP) | ST (BEP) | P50 | P100 | describe s | matrix s |",
           "|---|---|---|---|---|---|---|---|"]
    for r in metrics:
        t = timings.get(r["method"], {})
        out.append(f"| {TITLES.get(r['method'], r['method'])} | {r['NN']} | {r['FT']} | {r['ST']} | {r['P50']} | "
                   f"{r['P100']} | {float(t.get('describe_seconds', 0)):.1f} | {float(t.get('matrix_seconds', 0)):.2f} |")
    out += ["", "`describe s` is the time spent computing descriptors in this run, summed over shapes "
            "(0 where they came from the cache; a method built on the signature of one listed before it, as fps on "
            "fps_area's, counts only its own part); `matrix s` the all-against-all matrix on all cores.", ""]
    for name in ("spectral", "fps_area", "fps"):
        image = folder / f"dissimilarity_{name}.png"
        if image.exists():
            target = f"results_{protocol}_dissimilarity_{name}.png"
            shutil.copy(image, docs / target)
            out += [f"Dissimilarity matrix of {TITLES[name]} (white = maximum, black = 0, grouped by class, "
                    f"as Figure 7): ![{protocol} {name}]({target})", ""]
    plot = folder / "precision_recall.svg"
    if plot.exists():
        target = f"results_{protocol}_precision_recall.svg"
        shutil.copy(plot, docs / target)
        out += [f"Precision–recall curves (Figure 8): ![{protocol} precision-recall]({target})", ""]
    for name in ("spectral", "fps_area", "fps"):
        per_class = [r for r in rows(folder / "per_class.csv") if r["method"] == name]
        if per_class:
            out += [f"Per class, {TITLES[name]}:", "", "| class | members | NN | FT | ST |", "|---|---|---|---|---|"]
            out += [f"| {r['class']} | {r['members']} | {r['NN']} | {r['FT']} | {r['ST']} |" for r in per_class]
            out.append("")
    return out


def scores(dissimilarity, classes):
    """NN, FT, ST in percent, ranking as evaluateRetrieval does (ties broken by index)."""
    n = len(classes)
    nn = ft = st = 0.0
    for i in range(n):
        order = sorted((j for j in range(n) if j != i), key=lambda j: (dissimilarity[i][j], j))
        relevant = sum(1 for j in range(n) if classes[j] == classes[i]) - 1
        hits = [classes[j] == classes[i] for j in order]
        nn += hits[0]
        ft += sum(hits[:relevant]) / relevant
        st += sum(hits[:2 * relevant]) / relevant
    return [round(100 * v / n, 1) for v in (nn, ft, st)]


def area_weight():
    """fps_area's weight per row, as the library built for this run has it."""
    source = (pathlib.Path(__file__).resolve().parent.parent / "src" / "retrieval_methods.cpp").read_text()
    return float(re.search(r"kAreaWeightPerRow = ([0-9.]+);", source).group(1))


# The weights of the size term the sweeps try.
WEIGHTS = (0, 0.25, 0.5, 1, 1.5, 2, 2.5, 3, 4, 8, 16, 32)


def reference_points(results, protocol):
    """N as the run's -n gave it, else the library's default."""
    command = (results / f"{protocol}.command").read_text().split()
    return int(command[command.index("-n") + 1]) if "-n" in command else 256


def size_matrices(results, protocol):
    """Names, fps and area dissimilarities of a run, or None when it lacks either method."""
    folder = results / protocol
    if not (folder / "dissimilarity_fps.csv").exists() or not (folder / "dissimilarity_area.csv").exists():
        return None
    names, fps = read_matrix(folder / "dissimilarity_fps.csv")
    _, size = read_matrix(folder / "dissimilarity_area.csv")
    return names, fps, size


def weighted_scores(names, fps, size, w, reference_points, keep=None):
    """NN, FT, ST of fps + w × N × size over the shapes keep (default all)."""
    keep = range(len(names)) if keep is None else keep
    combined = [[fps[i][j] + w * reference_points * size[i][j] for j in keep] for i in keep]
    return scores(combined, [names[i].rstrip("0123456789") for i in keep])


def area_weight_section(results, protocol):
    """Scores of fps + w × N × (area's dissimilarity) for several w, from the run's matrices."""
    matrices = size_matrices(results, protocol)
    if matrices is None:
        return []
    names, fps, size = matrices
    n = reference_points(results, protocol)
    reported = {r["method"]: r for r in rows(results / protocol / "metrics.csv")}["fps"]
    plain = weighted_scores(names, fps, size, 0, n)
    # The weight 0 row must reproduce the app's own scores of fps, or the sweep ranks differently.
    if any(abs(a - float(reported[k])) > 0.11 for a, k in zip(plain, ("NN", "FT", "ST"))):
        sys.exit(f"write_results_md.py: {protocol}: recomputed fps scores {plain} differ from metrics.csv")
    out = [f"Weight of the size term on {protocol} (fps + w × N × |ln (√A₁ / √A₂)|, N = {n}; "
           f"w = 0 is Our method FPS, fps_area uses w = {area_weight():g}):", "", "| w | NN | FT | ST |", "|---|---|---|---|"]
    for w in WEIGHTS:
        out.append("| " + " | ".join(str(v) for v in [w] + weighted_scores(names, fps, size, w, n)) + " |")
    return out + [""]


def held_out_section(results):
    """The weight chosen on TOSCA-24 alone, scored on the TOSCA-76 shapes outside TOSCA-24."""
    small, large = size_matrices(results, "tosca24"), size_matrices(results, "tosca76")
    if small is None or large is None:
        return []
    n = reference_points(results, "tosca76")
    first_tier = {w: weighted_scores(*small, w, n)[1] for w in WEIGHTS}
    best = [w for w in WEIGHTS if first_tier[w] == max(first_tier.values())]
    chosen = best[len(best) // 2]
    names, fps, size = large
    keep = [i for i, name in enumerate(names) if name not in set(small[0])]
    held, plain = (weighted_scores(names, fps, size, w, n, keep) for w in (chosen, 0))
    return [f"**Held out.** The weight chosen on TOSCA-24 alone — the middle of the weights with its highest "
            f"first tier ({', '.join(f'{w:g}' for w in best)}), w = {chosen:g} — scored on the {len(keep)} TOSCA-76 "
            f"shapes outside TOSCA-24, each a query against the other {len(keep) - 1}: NN {held[0]}, FT {held[1]}, "
            f"ST {held[2]}; Our method FPS (w = 0) on the same shapes: NN {plain[0]}, FT {plain[1]}, ST {plain[2]}.", ""]


def main():
    results, docs = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    docs.mkdir(exist_ok=True)
    compiler = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    out = ["# Retrieval results", "",
           "Generated by `bash bench/table1.sh DATA_DIR` (DATA_DIR = the TOSCA folder) through "
           "`bench/write_results_md.py`; do not edit by hand. Protocols as in the data README: TOSCA-76 "
           "(every shape a query against the other 75) and TOSCA-24 (the four lowest-numbered shapes of "
           "cat, centaur, dog, horse, michael and victoria). Measures in percent: NN, first tier (FT = "
           "the paper's RP), second tier (ST = the paper's BEP), P50 and P100 (average precision up to "
           "half / all of the relevant shapes).", "",
           f"Machine: {platform.machine()}, {compiler}.", "",
           "Our method runs with the library's defaults (surface-distance histograms with local bins and the "
           "GDM spectrum, eSIG angle 30°); the paper's method as written is `-variant paper`. What each change "
           "of the method and each parameter does on TOSCA-76 and TOSCA-24, why the defaults are what they "
           "are, and what was tried without gain: [PARAMETER_STUDY.md](PARAMETER_STUDY.md).", "",
           "**Size.** Isometries keep lengths, so a shape's surface area is an isometry invariant that the "
           "paper's scale-normalised signature discards. TOSCA's classes differ in size (the row *Surface area "
           "alone* ranks by |ln (√A₁ / √A₂)| with nothing else), and most of our method's errors are between "
           "classes of different sizes: david, michael and victoria are people of different heights. *Our "
           f"method FPS + area* (`-methods fps_area`) adds {area_weight():g} N × |ln (√A₁ / √A₂)| to the signatures' "
           "dissimilarity, A being a mesh's own area (the sum over its triangles, `SurfelSampling::getSurfaceArea`) "
           "and a cloud's estimate from its points (`estimateSurfaceArea`); every TOSCA shape is a mesh. The "
           f"weight {area_weight():g} per histogram row (kAreaWeightPerRow) was chosen on these same collections (the tables *Weight of the size term* below), so the row "
           "is a tuned result, not a held-out one; *Held out* at the end scores the weight TOSCA-24 alone picks on "
           "the TOSCA-76 shapes outside it. It suits collections measured in one unit of length; where "
           "shapes come at arbitrary scales (the embedded synthetic collection scales each member by 0.5–2) "
           "the scale-invariant *Our method FPS* is the one to use.", "",
           "**Spectral methods.** *ShapeDNA* is Reuter et al.'s baseline: the 50 smallest non-zero eigenvalues "
           "of the cotangent Laplacian with lumped mass, times the area, compared by the Euclidean distance of "
           "λᵢ / i (*size kept*: the eigenvalues as they are; *K = 20*: the 20 smallest). *Spectral matching* "
           "keeps the paper's architecture: 128 farthest reference points, each described by its unit-area heat "
           "kernel signature at 8 times (normalised to sum 1), compared by χ² and exact matching (*HKS rows "
           "alone*), plus a weight times the ShapeDNA distance of the 20 smallest eigenvalues; *+ area* adds "
           "a weight times |ln (√A₁ / √A₂)|. The weights are chosen on the even-numbered TOSCA-76 shapes "
           "(*Weights of the spectral matching method* below). A mesh gives its own cotangent Laplacian; a "
           "cloud, the Laplacian of local tangent-plane triangulations of at most 10,000 of its points. "
           "*Spectral matching* is the default of the apps (`-method spectral`, `spectral_signature.h`); "
           "[SPECTRAL_STUDY.md](SPECTRAL_STUDY.md) varies its settings one at a time, chosen on the even-numbered "
           "shapes.", ""]
    out += protocol_section(results, docs, "tosca24", "TOSCA-24 (the paper's protocol size)")
    out += ["The paper's Table 1 on its own 24 surfel models (not the same meshes) for comparison:", "",
            "| method | NN | RP | BEP | P50 | P100 |", "|---|---|---|---|---|---|"]
    out += [f"| {m} | {v[4]} | {v[3]} | {v[2]} | {v[0]} | {v[1]} |" for m, v in PAPER.items()]
    out.append("")
    out += area_weight_section(results, "tosca24")
    out += protocol_section(results, docs, "tosca76", "TOSCA-76")
    out += area_weight_section(results, "tosca76")
    out += held_out_section(results)
    out += spectral_weights.section(results)
    out += protocol_section(results, docs, "tosca76_clouds",
                            "TOSCA-76 as bare clouds (30,000 x y z points per mesh, `bench/tosca_clouds.sh`, normals "
                            "estimated)")
    out += protocol_section(results, docs, "tosca76_rescaled",
                            "TOSCA-76 in mixed units (every mesh rescaled by its own factor from 0.1 to 10, "
                            "`bench/rescale_meshes.py`, factors in its `factors.csv`): the check of the apps' "
                            "default, `spectral`, which must score as on TOSCA-76; the size-kept methods "
                            "must not")
    (docs / "RESULTS.md").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
