#!/usr/bin/python3
"""Writes docs/BENCHMARKS.md and its SVG plots from one run of bench/run_benchmarks.sh.

Usage: write_benchmarks_md.py RESULTS_DIR DOCS_DIR

RESULTS_DIR holds what run_benchmarks.sh produced: machine.txt, commands.txt, the Google Benchmark
JSON files (*.json with a "benchmarks" list), scipy.json and memory_200k.txt. Every number in the
report comes from these files.
"""
import glob
import json
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from svg_plot import fit_log_log_slope, log_log_plot  # noqa: E402

TIME_UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
SIGNATURE_POINTS_SVG = "bench_signature_time_vs_points.svg"
SIGNATURE_MEMORY_SVG = "bench_signature_memory_vs_points.svg"
REFERENCE_POINTS_SVG = "bench_signature_time_vs_reference_points.svg"
MATCH_SVG = "bench_match_time_vs_n.svg"


def read_key_values(path):
    values = {}
    with open(path) as file:
        for line in file:
            key, _, value = line.rstrip("\n").partition("=")
            if key:
                values[key] = value
    return values


def read_google_benchmark(results_dir):
    """Case name (without the /process_time/real_time suffixes) → its median run and context."""
    cases, context = {}, {}
    for path in sorted(glob.glob(os.path.join(results_dir, "*.json"))):
        with open(path) as file:
            report = json.load(file)
        if "benchmarks" not in report:
            continue
        context.update(report.get("context", {}))
        runs = {}
        for run in report["benchmarks"]:
            runs.setdefault(run["run_name"], []).append(run)
        for run_name, entries in runs.items():
            name = re.sub(r"(/process_time|/real_time)+$", "", run_name)
            errors = [e for e in entries if e.get("error_occurred")]
            if errors:
                cases[name] = {"error": errors[0].get("error_message", "error")}
                continue
            medians = [e for e in entries if e.get("aggregate_name") == "median"]
            iterations = [e for e in entries if e.get("run_type") == "iteration"]
            if medians:
                chosen, repetitions = dict(medians[0]), medians[0]["repetitions"]
            else:
                # One repetition (or aggregates not reported): the median of the runs themselves.
                chosen = dict(sorted(iterations, key=lambda e: e["real_time"])[len(iterations) // 2])
                repetitions = len(iterations)
            chosen["iterations_per_repetition"] = iterations[0]["iterations"] if iterations else None
            scale = TIME_UNITS[chosen["time_unit"]]
            chosen["real_s"] = chosen["real_time"] * scale
            chosen["cpu_s"] = chosen["cpu_time"] * scale
            chosen["repetitions_run"] = repetitions
            cases[name] = chosen
    return cases, context


def read_peak_memory(path):
    """Max RSS (MB of 10^6 bytes) and wall time of the /usr/bin/time -v report, or None."""
    if not os.path.exists(path):
        return None
    text = open(path).read()
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", text)
    status = re.search(r"Exit status: (\d+)", text)
    if not rss:
        return None
    seconds = 0.0
    for part in wall.group(1).split(":") if wall else []:
        seconds = seconds * 60 + float(part)
    return {"rss_mb": int(rss.group(1)) * 1024 / 1e6, "wall_s": seconds,
            "exit_status": int(status.group(1)) if status else None}


def seconds(value):
    """A duration with a unit that keeps three significant digits."""
    if value is None:
        return "–"
    if value < 1e-3:
        return f"{value * 1e6:.3g} µs"
    if value < 1:
        return f"{value * 1e3:.3g} ms"
    return f"{value:.3g} s"


def runs_note(case):
    """Repetitions × iterations per repetition."""
    if not case:
        return "–"
    iterations = case.get("iterations_per_repetition")
    return f"{case['repetitions_run']} × {iterations}" if iterations else f"{case['repetitions_run']} ×"


def case_or_none(cases, name):
    case = cases.get(name)
    return case if case and "error" not in case else None


def target_rows(cases, memory):
    """(what, case, measured, cpu, target, pass) for the issue's targets."""
    rows = []
    match = case_or_none(cases, "BM_Match/256")
    columns = int(match["columns"]) if match and "columns" in match else 0
    for what, name, limit in [
        ("Match, N = 256, B = 16: the paper's rows of 16 columns (χ² cost matrix + exact assignment)",
         "BM_MatchPaper/256", 0.5e-3),
        (f"Match, N = 256, B = 16: the default rows of {columns} columns (16 bins, local bins, spectrum), "
         "held to the same limit", "BM_Match/256", 0.5e-3),
        ("Retrieval: 76 × 76 TOSCA dissimilarity matrix, all cores", "BM_Retrieval", 1.5),
        ("Signature, 30k points, N = 256", "BM_Signature/30000", 0.4),
        ("Signature, 200k points, N = 256", "BM_Signature/200000", 2.0),
    ]:
        case = case_or_none(cases, name)
        measured = case["real_s"] if case else None
        rows.append((what, f"`{name}`", seconds(measured), seconds(case["cpu_s"]) if case else "–",
                     f"≤ {seconds(limit)}", runs_note(case),
                     "–" if measured is None else ("pass" if measured <= limit else "**FAIL**")))
    rss = memory["rss_mb"] if memory else None
    rows.append(("Peak memory of a 200k-point signature (whole app)", "`/usr/bin/time -v`",
                 f"{rss:.0f} MB" if rss else "–", "–", "≤ 400 MB", "1 run",
                 "–" if rss is None else ("pass" if rss <= 400 else "**FAIL**")))
    return rows


def match_split_note(cases):
    """Where BM_Match/256's time goes: the solver (BM_Assignment, the same costs) and the χ² costs."""
    match, assignment = case_or_none(cases, "BM_Match/256"), case_or_none(cases, "BM_Assignment/256")
    if not match or not assignment or "columns" not in match:
        return []
    costs = match["cpu_s"] - assignment["cpu_s"]
    return [f"Where BM_Match/256's {seconds(match['cpu_s'])} (CPU) go: the exact assignment takes "
            f"{seconds(assignment['cpu_s'])} (BM_Assignment/256, on the same cost matrix), the χ² cost matrix of "
            f"{int(match['columns'])} columns the other {seconds(costs)}.", ""]


def shortest_path_section(cases, signature):
    """Ours against Boost's Dijkstra, one full run on the same graph, and what N = 256 rows would cost."""
    ours, boost = case_or_none(cases, "BM_ShortestPaths"), case_or_none(cases, "BM_BoostDijkstra")
    if not ours or not boost:
        return []
    rows = [(f"`{name}`", what, seconds(case["real_s"]), seconds(case["cpu_s"]),
             seconds(256 * case["cpu_s"]), runs_note(case))
            for name, what, case in [
                ("BM_ShortestPaths", "ShortestPathSearch::distancesFrom (ours), buffers kept from run to run", ours),
                ("BM_BoostDijkstra", "boost::dijkstra_shortest_paths on an adjacency_list, maps allocated by each "
                                     "call (the tests' oracle, test/boost_dijkstra_oracle.h)", boost)]]
    csr = case_or_none(cases, "BM_BoostCSRDijkstra")
    if csr:
        rows.append(("`BM_BoostCSRDijkstra`", "boost::dijkstra_shortest_paths_no_color_map_no_init on a "
                     "compressed_sparse_row_graph (a 4-ary d_ary_heap_indirect), distances kept from run to run: "
                     "Boost the efficient way (bench/boost_csr_dijkstra.h)", seconds(csr["real_s"]),
                     seconds(csr["cpu_s"]), seconds(256 * csr["cpu_s"]), runs_note(csr)))
    batched = case_or_none(cases, "BM_BatchedShortestPaths")
    if batched:
        sources = batched["batch_sources"]
        rows.append(("`BM_BatchedShortestPaths`",
                     f"BatchedShortestPaths::compute (ours, used for the signature's rows): {sources:.0f} of the "
                     f"sources at once, consecutive ones in turn; per source", seconds(batched["real_s"] / sources),
                     seconds(batched["cpu_s"] / sources), seconds(256 / sources * batched["cpu_s"]),
                     runs_note(batched)))
    lines = [
        "## Shortest paths against Boost",
        "",
        f"One full run per iteration on the eSIG of the {ours['surface_points']:,.0f}-point signature surface, "
        f"its largest component ({ours['vertices']:,.0f} vertices, {ours['edges']:,.0f} edges) in the "
        f"breadth-first numbering the signature's rows use, from {ours['sources']:.0f} sources in turn (each "
        "repetition goes on where the last stopped); one thread each. A signature of N = 256 needs 256 such "
        "runs: the 'CPU × 256' column is the one-core time of that many, the cost of a plain implementation "
        "that runs one Dijkstra per reference point.",
        "",
        table(["Case", "What", "Median", "CPU", "CPU × 256", "Runs"], rows),
        "",
        f"Boost / ours: {boost['real_s'] / ours['real_s']:.1f} × wall clock, {boost['cpu_s'] / ours['cpu_s']:.1f} × CPU. "
        f"Same distances bit for bit from all {boost['sources']:.0f} sources: "
        + ("yes" if boost.get("same_bits") == 1 else "**NO**") + ".",
    ]
    if csr:
        lines[-1] += (f" Boost the efficient way / ours: {csr['real_s'] / ours['real_s']:.1f} × wall clock, "
                      f"{csr['cpu_s'] / ours['cpu_s']:.1f} × CPU, the same distances bit for bit: "
                      + ("yes" if csr.get("same_bits") == 1 else "**NO**") + ".")
    if batched:
        lines[-1] += (f" Batched, per source: {ours['cpu_s'] * batched['batch_sources'] / batched['cpu_s']:.2f} × "
                      f"faster than ours one by one (CPU), after {batched['sweeps_per_batch']:.1f} sweeps per batch; "
                      "the same distances bit for bit: " + ("yes" if batched.get("same_bits") == 1 else "**NO**") + ".")
    if signature:
        lines[-1] += (f" The whole {ours['surface_points']:,.0f}-point signature (BM_Signature/30000, all cores) "
                      f"took {seconds(signature['real_s'])}, {seconds(signature['cpu_s'])} CPU.")
    return lines + [""] + gdm_rows_lines(cases)


def hand_tuned_section(cases, signature):
    """Each hand-tuned piece against the plain library way, on the same input in the same run."""
    ours, plain = case_or_none(cases, "BM_FenceQuantiles"), case_or_none(cases, "BM_NthElementQuantiles")
    if not ours or not plain:
        return []
    rows = [(f"`{name}`", what, seconds(case["real_s"]), seconds(case["cpu_s"]), runs_note(case))
            for name, what, case in [
                ("BM_FenceQuantiles", "detail::quantiles (ours): values counted by their top 16 bits, each "
                                      "order statistic selected within its bucket", ours),
                ("BM_NthElementQuantiles", "std::nth_element on a copy, once per order statistic (the plain way)",
                 plain)]]
    line = (f"Plain / ours: {plain['real_s'] / ours['real_s']:.2f} × wall clock, "
            f"{plain['cpu_s'] / ours['cpu_s']:.2f} × CPU; the same quartiles bit for bit: "
            + ("yes" if plain.get("same_bits") == 1 else "**NO**") + ".")
    if signature and "esig_s" in signature:
        line += (f" The whole eSIG of BM_Signature/30000 took {seconds(signature['esig_s'])}, so the selection's "
                 f"saving is {100 * (plain['real_s'] - ours['real_s']) / signature['esig_s']:.1f} % of it.")
    return [
        "## Hand-tuned pieces against the plain library way",
        "",
        f"The quartiles of the eSIG's outlier fence, on the {ours['values']:,.0f} edge lengths of the eSIG of "
        "the 30,000-point signature surface, one thread, repetitions interleaved.",
        "",
        table(["Case", "What", "Median", "CPU", "Runs"], rows),
        "",
        line,
        "",
    ] + cost_matrix_lines(cases)


def huge_page_lines(cases, results_dir):
    """BM_Signature/30000 and BM_GDM with the library's huge-page advice, without it, and without it
    but with glibc's tunable, each from its own process of the same run."""
    variants = [("the library's advice (default)", cases)]
    for folder, what in [("huge_pages_off", "no advice (PCL_ISOMATCH_HUGE_PAGES=0)"),
                         ("glibc_hugetlb", "no advice, glibc's tunable instead (GLIBC_TUNABLES=glibc.malloc.hugetlb=1)")]:
        path = os.path.join(results_dir, folder)
        if os.path.isdir(path):
            variants.append((what, read_google_benchmark(path)[0]))
    if len(variants) == 1:
        return []
    rows = []
    for what, found in variants:
        signature, gdm = case_or_none(found, "BM_Signature/30000"), case_or_none(found, "BM_GDM")
        if not signature or not gdm:
            continue
        rows.append((what, seconds(signature["real_s"]), seconds(signature["cpu_s"]), seconds(gdm["real_s"]),
                     runs_note(signature)))
    return [
        "Huge pages: the 30,000-point signature (BM_Signature/30000, all cores) and the GDM of N = 256 (BM_GDM, "
        "one thread) with the library's transparent-huge-page advice on its large buffers, without it, and "
        "without it but with glibc's own huge-page tunable; each variant a process of its own in this run, so "
        "the machine's drift between them is in the differences.",
        "",
        table(["Huge pages", "BM_Signature/30000", "CPU", "BM_GDM", "Runs"], rows),
        "",
    ]


INSTRUCTION_SETS = {"16": "the baseline (SSE2)", "32": "AVX2", "64": "AVX-512"}


def cost_matrix_lines(cases):
    """The χ² cost matrix kernel of each instruction set against the plain loop."""
    plain = case_or_none(cases, "BM_ChiSquareCostMatrixPlain")
    if not plain:
        return []
    rows, kernels = [], []
    for width, name in INSTRUCTION_SETS.items():
        case = cases.get(f"BM_ChiSquareCostMatrix/{width}")
        if case is None:
            continue
        if "error" in case:
            rows.append((f"`BM_ChiSquareCostMatrix/{width}`", f"the kernel compiled for {name}: {case['error']}",
                         "–", "–", "–", "–", "–"))
            continue
        kernels.append((name, case))
        rows.append((f"`BM_ChiSquareCostMatrix/{width}`", f"the kernel compiled for {name}", seconds(case["real_s"]),
                     seconds(case["cpu_s"]), f"{plain['cpu_s'] / case['cpu_s']:.1f} ×",
                     "yes" if case.get("same_bits") == 1 else "**NO**", runs_note(case)))
    rows.append(("`BM_ChiSquareCostMatrixPlain`", "one chiSquareDistance per pair, the plain loop",
                 seconds(plain["real_s"]), seconds(plain["cpu_s"]), "1.0 ×", "–", runs_note(plain)))
    return [
        f"The χ² cost matrix of BM_Match/256's signature pair ({plain['rows']:.0f} rows of {plain['columns']:.0f} "
        "columns), one thread, repetitions interleaved: the kernel of each instruction set (the library runs the "
        "best one the processor has) against the plain loop. A set this processor lacks is reported, not timed.",
        "",
        table(["Case", "What", "Median", "CPU", "Plain / it (CPU)", "Plain loop's bits", "Runs"], rows),
        "",
    ]


def gdm_rows_lines(cases):
    """The GDM alone against the GDM with the surface distances, on the same graph."""
    alone, surface = case_or_none(cases, "BM_GDM"), case_or_none(cases, "BM_GDMWithSurfaceDistances")
    if not alone or not surface:
        return []
    rows = [(f"`{name}`", what, seconds(case["real_s"]), seconds(case["cpu_s"]), runs_note(case))
            for name, what, case in [
                ("BM_GDM", "GeodesicFPS::compute (references, gdm)", alone),
                ("BM_GDMWithSurfaceDistances", "GeodesicFPS::compute (references, gdm, surface_distances): also "
                                               "every point's distances to the whole surface, as the default "
                                               "signature needs", surface)]]
    same = alone.get("same_bits") == 1 and surface.get("same_bits") == 1
    return [
        f"The GDM of N = {alone['reference_points']:.0f} farthest points on the same graph, one thread (as "
        "describeCollection computes it for the methods built on the GDM: the paper's variant, G2 FPS, Hamza03 "
        "and Memoli05), sampling included:",
        "",
        table(["Case", "What", "Median", "CPU", "Runs"], rows),
        "",
        f"With surface distances / alone: {surface['real_s'] / alone['real_s']:.2f} × wall clock, "
        f"{surface['cpu_s'] / alone['cpu_s']:.2f} × CPU. The same GDM bit for bit: " + ("yes" if same else "**NO**") + ".",
        "",
    ]

def cache_note(cached):
    """How the run got the signatures it matches, which it computes outside the timings."""
    if cached is None:
        return "."
    if cached == "0":
        return ", computing the signatures it matches (outside the timings; cached for later runs)."
    return (f", reusing {cached} signatures that an earlier run of the same library code had cached "
            "(a first run computes them outside the timings, which adds a few minutes).")


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def family(cases, prefix):
    """(argument, case) of one benchmark family, by increasing argument."""
    found = []
    for name, case in cases.items():
        match = re.fullmatch(re.escape(prefix) + r"/(\d+)", name)
        if match and "error" not in case:
            found.append((int(match.group(1)), case))
    return sorted(found)


def graph_budget_text(by_points):
    """What the thinned cases of the points family show, or nothing when none was thinned."""
    budgets = sorted({int(c["graph_points"]) for a, c in by_points if c.get("graph_points", a) < a})
    if not budgets:
        return ""
    return (f" Clouds of more than M points are Poisson-disk thinned to at most M before the eSIG "
            f"(SignatureParameters::max_graph_points; the thinned cases here kept "
            f"{', '.join(f'{b:,}' for b in budgets)} points), so their slopes are fitted apart from those of "
            "the clouds the graph takes whole.")


def slope_text(xs, ys):
    slope = fit_log_log_slope(xs, ys)
    return "–" if slope is None else f"{slope:.2f}"


def other_text(other, total):
    """Total minus the stages; medians of different repetitions need not add up, hence ≈ 0."""
    return "≈ 0" if abs(other) < 0.01 * total else seconds(other) if other > 0 else f"−{seconds(-other)}"


def stage_rows(entries, first_column):
    rows = []
    for argument, case in entries:
        stages = case["esig_s"] + case["fps_gdm_s"] + case["histograms_s"]
        rows.append((first_column(argument, case), seconds(case["real_s"]), seconds(case["cpu_s"]),
                     seconds(case["esig_s"]), seconds(case["fps_gdm_s"]), seconds(case["histograms_s"]),
                     other_text(case["real_s"] - stages, case["real_s"]), f"{case['graph_edges'] / 1e6:.2f} M",
                     f"{case['peak_rss_MB']:.0f} MB", runs_note(case)))
    return rows


def write_plots(docs_dir, by_points, unthinned, by_reference_points, matches, paper_matches, assignments, scipy,
                memory):
    """The SVG plots; returns the complexity table rows (plot, quantity, measured slope, expected)."""
    # A plot this run has no data for must not survive from an earlier run.
    for svg in (SIGNATURE_POINTS_SVG, SIGNATURE_MEMORY_SVG, REFERENCE_POINTS_SVG, MATCH_SVG):
        if os.path.exists(os.path.join(docs_dir, svg)):
            os.remove(os.path.join(docs_dir, svg))
    complexity = []
    if by_points:
        points = [a for a, _ in by_points]
        # The default pipeline thins clouds above its graph budget M before the eSIG, so its graph
        # stops growing there: each regime is fitted on its own. The unthinned family shows the
        # algorithm's own growth.
        unthinned_family = [(a, c) for a, c in by_points if c.get("graph_points", a) >= a]
        thinned_family = [(a, c) for a, c in by_points if c.get("graph_points", a) < a]
        fits = [(unthinned_family, "default, P ≤ M",
                 [("total", "real_s", "> 1 (as FPS + GDM without thinning)")]),
                (thinned_family, "default, P > M",
                 [("total", "real_s", "< 1 (O(P) thinning + the fixed M-point graph)"),
                  ("eSIG (thinning + k-NN + graph)", "esig_s", "→ 1 (O(P) thinning + the fixed M-point eSIG)"),
                  ("FPS + GDM", "fps_gdm_s", "≈ 0 (the graph has M points whatever P)")]),
                (unthinned, "no thinning",
                 [("total", "real_s", "> 1 (FPS + GDM dominates)"),
                  ("total, CPU of all threads", "cpu_s", "> 1 (as total)"),
                  ("eSIG (k-NN + graph)", "esig_s", "≈ 1 (P log P)"),
                  ("FPS + GDM", "fps_gdm_s", "> 1 (N/16 batches of sweeps over P vertices, "
                                                             "and a larger graph needs more sweeps)")])]
        for family_cases, family_name, quantities in fits:
            for label, key, expected in quantities:
                if len(family_cases) >= 2:
                    slope = slope_text([a for a, _ in family_cases], [c[key] for _, c in family_cases])
                    complexity.append((f"[time vs points]({SIGNATURE_POINTS_SVG})", f"{label}, {family_name}",
                                       slope, expected))
        series = [{"label": "total, default (thinned above M)", "x": points, "y": [c["real_s"] for _, c in by_points]},
                  {"label": "FPS + GDM, default", "x": points, "y": [c["fps_gdm_s"] for _, c in by_points],
                   "dashed": True}]
        if unthinned:
            series += [{"label": "total, no thinning", "x": [a for a, _ in unthinned],
                        "y": [c["real_s"] for _, c in unthinned]},
                       {"label": "eSIG, no thinning", "x": [a for a, _ in unthinned],
                        "y": [c["esig_s"] for _, c in unthinned], "dashed": True}]
        log_log_plot(os.path.join(docs_dir, SIGNATURE_POINTS_SVG),
                     "Signature time against surface points (N = 256, B = 16)", "surface points P",
                     "seconds (median, wall clock)", series, x_ticks=points)

        memory_series = []
        for family_cases, family_name in [(by_points, "default"), (unthinned, "no thinning")]:
            if len(family_cases) < 2:
                continue
            for label, key, expected in [("process peak RSS", "peak_rss_MB",
                                          "≤ 1 (≈ 1 once the P-proportional part dominates)"),
                                         ("rise of RSS during the signature", "signature_MB",
                                          "≈ 1 (O(P) graph and distances)" if family_name == "no thinning"
                                          else "< 1 (O(P) surface and thinning, the fixed M-point graph)")]:
                xs, ys = [a for a, _ in family_cases], [c[key] for _, c in family_cases]
                slope = slope_text(xs, ys)
                memory_series.append({"label": f"{label}, {family_name}: slope {slope}", "x": xs, "y": ys,
                                      "dashed": family_name == "default"})
                complexity.append((f"[memory vs points]({SIGNATURE_MEMORY_SVG})", f"{label}, {family_name}", slope,
                                   expected))
        if memory:
            memory_series.append({"label": "pcl_isomatch_signature -method gdm, /usr/bin/time -v max RSS", "x": [200000],
                                  "y": [memory["rss_mb"]], "line": False})
        log_log_plot(os.path.join(docs_dir, SIGNATURE_MEMORY_SVG),
                     "Signature peak memory against surface points (N = 256)", "surface points P",
                     "resident memory, MB", memory_series, x_ticks=points)

    if by_reference_points:
        ns = [a for a, _ in by_reference_points]
        series = []
        for label, key, expected in [("total", "real_s", "≈ 1 (FPS + GDM dominates)"),
                                     ("total, CPU of all threads", "cpu_s", "≈ 1 (as total)"),
                                     ("FPS + GDM", "fps_gdm_s", "≤ 1 (N/16 batches; as N grows a batch's points lie "
                                                      "closer together and need fewer sweeps)"),
                                     ("histograms", "histograms_s", "≈ 2 (N rows of N distances)")]:
            ys = [c[key] for _, c in by_reference_points]
            slope = slope_text(ns, ys)
            series.append({"label": f"{label}: slope {slope}, expected {expected.split(' (')[0]}", "x": ns, "y": ys,
                           "dashed": key == "cpu_s"})
            complexity.append((f"[time vs N]({REFERENCE_POINTS_SVG})", label, slope, expected))
        log_log_plot(os.path.join(docs_dir, REFERENCE_POINTS_SVG),
                     "Signature time against reference points (30k points, B = 16)", "reference points N",
                     "seconds (median; wall clock unless CPU)", series, x_ticks=ns)

    if matches:
        ns = [a for a, _ in matches]
        series = []
        for label, entries, expected in [
            ("BM_Match (χ² + assignment)", [(a, c["cpu_s"]) for a, c in matches], "≤ 3 (O(N³) worst case)"),
            ("BM_MatchPaper (16-column rows)", [(a, c["cpu_s"]) for a, c in paper_matches], "≤ 3 (O(N³) worst case)"),
            ("BM_Assignment (solver only)", [(a, c["cpu_s"]) for a, c in assignments], "≤ 3 (O(N³) worst case)"),
            ("SciPy linear_sum_assignment", [(m["n"], m["median_cpu_s"]) for m in scipy["matrices"]] if scipy else [],
             "≤ 3 (O(N³) worst case)"),
        ]:
            if not entries:
                continue
            xs, ys = [e[0] for e in entries], [e[1] for e in entries]
            slope = slope_text(xs, ys)
            series.append({"label": f"{label}: slope {slope}, expected {expected.split(' (')[0]}", "x": xs, "y": ys,
                           "dashed": label.startswith("SciPy")})
            complexity.append((f"[match time vs N]({MATCH_SVG})", label, slope, expected))
        log_log_plot(os.path.join(docs_dir, MATCH_SVG), "Matching CPU time against signature size (B = 16)",
                     "histograms per signature N", "CPU seconds of the process (median)", series, x_ticks=ns)
    return complexity


def spectral_section(cases, scipy_eigsh):
    """BM_PointCloudLaplacian and BM_LaplacianEigenpairs, with SciPy's eigsh on the same matrices."""
    rows = []
    by_points = {r["points"]: r for r in scipy_eigsh["results"]} if scipy_eigsh else {}
    for points in (10000, 30000):
        laplacian = case_or_none(cases, f"BM_PointCloudLaplacian/{points}")
        eigenpairs = case_or_none(cases, f"BM_LaplacianEigenpairs/{points}")
        if not eigenpairs:
            continue
        peer = by_points.get(points)
        rows.append([f"{points:,}", seconds(laplacian["real_s"]) if laplacian else "–", seconds(eigenpairs["real_s"]),
                     seconds(eigenpairs["cpu_s"]), seconds(peer["wall_s"]) if peer else "–",
                     seconds(peer["cpu_s"]) if peer else "–",
                     f"{peer['wall_s'] / eigenpairs['real_s']:.2f}" if peer else "–",
                     f"{peer['max_relative_difference']:.1e}" if peer else "–", runs_note(eigenpairs)])
    if not rows:
        return []
    signature_rows = []
    peer = case_or_none(cases, "BM_Signature/30000")
    for points in (10000, 30000):
        ours = case_or_none(cases, f"BM_SpectralSignature/{points}")
        if ours:
            signature_rows.append([f"{points:,}", seconds(ours["real_s"]), seconds(ours["cpu_s"]),
                                   seconds(ours["reference_s"]), seconds(ours["eigenpair_s"]),
                                   seconds(peer["real_s"]) if peer else "–",
                                   f"{peer['real_s'] / ours['real_s']:.2f}" if peer else "–", runs_note(ours)])
    signature_part = []
    if signature_rows:
        signature_part = [
            "The whole spectral signature of the same surface given as a cloud (`computeSpectralSignature`, the "
            "apps' default: eSIG and 128 farthest reference points, the cloud's Laplacian on at most 10,000 of its "
            "points with its 51 eigenpairs, heat kernel rows, spectrum, estimated area), against the GDM signature "
            "of 30,000 points (BM_Signature/30000, all cores) of the same run. The stage columns are the last "
            "iteration's. The issue's target is 1.5 s at 30,000 points.", "",
            table(["Points", "Spectral signature", "CPU", "eSIG + reference points", "Laplacian + eigenpairs",
                   "GDM signature 30k", "GDM / spectral", "Runs"], signature_rows), ""]
    return ["## Laplace–Beltrami eigenpairs", "",
            "The point-cloud Laplacian (`buildPointCloudLaplacian`, k = 30) of the signature shape's sampled "
            "surface and its 51 smallest eigenpairs (`computeLaplacianEigenpairs`: Spectra's shift-invert "
            "Lanczos over Eigen's sparse LDLᵀ, the spectrum cut in two slices by the inertia of the shifted "
            "matrices and the slices solved on two threads at once), against SciPy's `eigsh` (ARPACK, "
            "shift-invert with SuperLU, one shift below the spectrum) on the very matrices, dumped by `pcl_isomatch_bench "
            "--dump_laplacians` (`bench/scipy_eigsh.py`). Ratios above 1 mean we are faster; the last "
            "number column is the largest relative difference between SciPy's eigenvalues and ours. "
            "The issue's target is 1 s for 50 eigenpairs of a 30,000-point surface.", "",
            table(["Points", "Laplacian", "Eigenpairs", "CPU", "SciPy eigsh", "SciPy CPU", "SciPy / ours",
                   "Eigenvalues differ", "Runs"], rows), ""] + signature_part


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    results_dir, docs_dir = sys.argv[1], sys.argv[2]
    os.makedirs(docs_dir, exist_ok=True)
    machine = read_key_values(os.path.join(results_dir, "machine.txt"))
    cases, context = read_google_benchmark(results_dir)
    scipy_path = os.path.join(results_dir, "scipy.json")
    scipy = json.load(open(scipy_path)) if os.path.exists(scipy_path) else None
    scipy_eigsh_path = os.path.join(results_dir, "scipy_eigsh.json")
    scipy_eigsh = json.load(open(scipy_eigsh_path)) if os.path.exists(scipy_eigsh_path) else None
    memory = read_peak_memory(os.path.join(results_dir, "memory_200k.txt"))
    with open(os.path.join(results_dir, "commands.txt")) as file:
        commands = [line.rstrip("\n") for line in file if line.strip()]

    by_points = family(cases, "BM_Signature")
    unthinned = family(cases, "BM_SignatureUnthinned")
    by_reference_points = family(cases, "BM_SignatureReferencePoints")
    matches, assignments = family(cases, "BM_Match"), family(cases, "BM_Assignment")
    paper_matches = family(cases, "BM_MatchPaper")
    complexity = write_plots(docs_dir, by_points, unthinned, by_reference_points, matches, paper_matches, assignments,
                             scipy, memory)

    out = [
        "<!-- Generated by bench/write_benchmarks_md.py; do not edit. Regenerate with bench/run_benchmarks.sh DATA_DIR. -->",
        "# Benchmarks",
        "",
        "This file and the `bench_*.svg` plots beside it are generated: `bench/run_benchmarks.sh DATA_DIR` "
        "(DATA_DIR = the TOSCA folder) builds Release, runs the Google Benchmark binary `pcl_isomatch_bench` "
        "(with Boost's Dijkstra as a peer), SciPy on the same cost matrices and `/usr/bin/time -v` in one run, then calls "
        "`bench/write_benchmarks_md.py`. No number here is typed by hand.",
        "",
        f"Run of {machine.get('date', '?')} on commit {machine.get('commit', '?')} (library sources, src/ and "
        f"include/, last changed in {machine.get('library', '?')}); the whole run took "
        f"{int(machine.get('total_seconds', 0)) // 60} min {int(machine.get('total_seconds', 0)) % 60} s"
        + cache_note(machine.get("cached_signatures_at_start")),
        "",
        "## Machine",
        "",
        table(["", ""], [
            ("CPU", f"{machine.get('cpu_model', '?')}, {machine.get('nproc', '?')} cores (nproc)"),
            ("Memory", machine.get("memory", "?")),
            ("System", f"{machine.get('os', '?')}, Linux {machine.get('kernel', '?')}"),
            ("Compiler", f"{context.get('pcl_isomatch_compiler', '?')}, build type "
                         f"{context.get('pcl_isomatch_build_type', '?')}"),
            ("Google Benchmark", f"{machine.get('benchmark_library', '?')} (Debian libbenchmark-dev; it reports "
                                 f"itself as a '{context.get('library_build_type', '?')}' build, which concerns "
                                 "only its own timing loop)"),
            ("SciPy", f"{scipy['scipy']} with NumPy {scipy['numpy']}, Python {scipy['python']} (Debian)"
             if scipy else "not run"),
            ("OpenMP threads", context.get("pcl_isomatch_openmp_threads", "?")),
            ("Load average (1, 5, 15 min)", f"{machine.get('load_start', '?')} at the start, "
                                            f"{machine.get('load_end', '?')} at the end"),
        ]),
        "",
        "The machine's cores may be shared with other work: a load average above the core count means the "
        "wall-clock times below are inflated. The CPU column (all threads of the process) is less "
        "sensitive to that for single-threaded cases.",
        "",
        "## Commands",
        "",
        "`$DATA_DIR` is the TOSCA folder, `$BUILD_DIR` the build folder (default `build`), "
        "`$RESULTS` = `$BUILD_DIR/bench/results`; the raw outputs stay there.",
        "",
        "```sh",
        *commands,
        "```",
        "",
        f"Repetitions: {machine.get('repetitions', '?')} for every case, except the signatures of 100k+ points "
        f"and of N ≥ 512, which had {machine.get('large_repetitions', '?')} repetition(s) (run_benchmarks.sh "
        "repeats them fully only when a 30k-point signature takes under 1 s, to stay within ~15 minutes). "
        "Times are medians over the repetitions (Runs = repetitions × iterations per repetition); each "
        "repetition is the mean of its iterations. The shortest-path and GDM cases, read as ratios of a pair, "
        "run their repetitions interleaved at random (--benchmark_enable_random_interleaving), so that a slow "
        "spell of the machine falls on both sides of a pair alike. "
        "Signatures and retrieval are multi-threaded and timed by wall clock; CPU is the whole process's.",
        "",
        "## Targets (issue 3)",
        "",
        table(["What", "Case", "Median", "CPU", "Target", "Runs", "Result"], target_rows(cases, memory)),
        "",
        "Result compares the wall-clock median with the target; CPU is the process's CPU time (all threads).",
        "",
    ]
    out += match_split_note(cases)

    retrieval = case_or_none(cases, "BM_Retrieval")
    if retrieval:
        out += [
            f"Retrieval: {retrieval['shapes']:.0f} shapes, {retrieval['pairs']:.0f} pairs, "
            f"{seconds(retrieval['real_s'] / retrieval['pairs'])} per pair on all cores. Scores of that matrix "
            f"(TOSCA classes): nearest neighbour {100 * retrieval['nearest_neighbour']:.1f} %, "
            f"first tier {100 * retrieval['first_tier']:.1f} %, second tier {100 * retrieval['second_tier']:.1f} %.",
            "",
        ]
    errors = {name: case["error"] for name, case in cases.items() if "error" in case}
    if errors:
        out += ["Cases that reported an error:", ""] + [f"- `{n}`: {e}" for n, e in sorted(errors.items())] + [""]

    if scipy:
        rows = []
        assignment_by_n, match_by_n = dict(assignments), dict(matches)
        for m in scipy["matrices"]:
            ours, full = assignment_by_n.get(m["n"]), match_by_n.get(m["n"])
            rows.append((m["n"], f"{seconds(m['median_s'])} / {seconds(m['median_cpu_s'])}",
                         f"{seconds(ours['real_s'])} / {seconds(ours['cpu_s'])}" if ours else "–",
                         f"{m['median_s'] / ours['real_s']:.1f} × / {m['median_cpu_s'] / ours['cpu_s']:.1f} ×"
                         if ours else "–",
                         f"{seconds(full['real_s'])} / {seconds(full['cpu_s'])}" if full else "–",
                         f"{m['median_s'] / full['real_s']:.1f} × / {m['median_cpu_s'] / full['cpu_s']:.1f} ×"
                         if full else "–",
                         f"{m['total_ours']:.9g}", "yes" if m["totals_equal"] else "**NO**"))
        out += [
            "## Against SciPy",
            "",
            f"`scipy.optimize.linear_sum_assignment` on the very χ² cost matrices our solver gets "
            f"({' vs '.join(scipy['shapes'])}, {scipy['source']}, B = 16; float32 converted to float64 "
            f"outside the timing), {scipy['repetitions']} repetitions of ≥ {scipy['min_time_s']} s each, "
            "medians, each cell wall clock / CPU time of the process (the CPU time is what a busy machine "
            "inflates least; today all three run on one thread). Ratios above 1 mean we are faster. BM_Assignment is the "
            "like-for-like comparison (solver only); BM_Match also computes the cost matrix.",
            "",
            table(["N", "SciPy", "BM_Assignment", "SciPy / BM_Assignment", "BM_Match", "SciPy / BM_Match",
                   "Optimal total (ours)", "SciPy's total equal"], rows),
            "",
        ]

    out += shortest_path_section(cases, case_or_none(cases, "BM_Signature/30000"))
    out += hand_tuned_section(cases, case_or_none(cases, "BM_Signature/30000"))
    out += huge_page_lines(cases, results_dir)
    out += spectral_section(cases, scipy_eigsh)

    twice = [case_or_none(cases, n) for n in ("BM_Signature/30000", "BM_SignatureReferencePoints/256")]
    if all(twice):
        noise = [
            f"BM_Signature/30000 and BM_SignatureReferencePoints/256 are the same computation measured twice in "
            f"this run: {seconds(twice[0]['real_s'])} and {seconds(twice[1]['real_s'])} wall clock, "
            f"{seconds(twice[0]['cpu_s'])} and {seconds(twice[1]['cpu_s'])} CPU. Their difference shows how "
            "noisy this run's machine was.", ""]
    else:
        noise = []
    out += ["## Signature stages", "", *noise,
            "Per-stage seconds are those computeSignature reports (SignatureResult); 'other' is the rest of "
            "the wall-clock time. Peak RSS is the process's high-water mark while the case ran (reset "
            "before it through /proc/self/clear_refs), surface included.", ""]
    header = ["Total", "CPU", "eSIG", "FPS + GDM", "histograms", "other", "eSIG edges", "peak RSS", "Runs"]
    if by_points:
        out += ["By surface points (N = 256):", "",
                table(["Points"] + header, stage_rows(by_points, lambda a, c: f"{a:,}")), ""]
    if unthinned:
        out += ["By surface points without thinning (N = 256, max_graph_points = 0: the graph takes every "
                "point):", "", table(["Points"] + header, stage_rows(unthinned, lambda a, c: f"{a:,}")), ""]
    if by_reference_points:
        out += ["By reference points (30k points):", "",
                table(["N"] + header, stage_rows(by_reference_points, lambda a, c: str(a))), ""]
    if memory:
        out += [f"`/usr/bin/time -v pcl_isomatch_signature -method gdm` on cat0 with -samples 200000: maximum resident set "
                f"{memory['rss_mb']:.0f} MB, {memory['wall_s']:.1f} s wall clock for the whole app "
                f"(exit status {memory['exit_status']}).", ""]

    out += ["## Scaling", "",
            "Log-log plots; the measured slope is the least-squares fit of log t against log n over the points "
            "shown, beside the exponent the algorithm leads to expect (P surface points, N reference points "
            "or histograms)." + graph_budget_text(by_points), "",
            table(["Plot", "Quantity", "Measured slope", "Expected"], complexity), ""]
    for svg, alt in [(SIGNATURE_POINTS_SVG, "Signature time against points"),
                     (SIGNATURE_MEMORY_SVG, "Signature memory against points"),
                     (REFERENCE_POINTS_SVG, "Signature time against reference points"),
                     (MATCH_SVG, "Matching time against N")]:
        if os.path.exists(os.path.join(docs_dir, svg)):
            out += [f"![{alt}]({svg})", ""]

    path = os.path.join(docs_dir, "BENCHMARKS.md")
    with open(path + ".tmp", "w") as file:
        file.write("\n".join(out))
    os.replace(path + ".tmp", path)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
