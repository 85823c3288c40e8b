#!/usr/bin/env python3
"""Turns scripts/bench_sequences.sh's results folder into the tables of docs/PERFORMANCE.md.

    scripts/bench_sequences_table.py RESULTS DOC HAVE_KISS KISS_PATH

Every figure comes from a file in RESULTS: drift from lidar_slam eval's result.json (compare's
per-method ones and the KISS-ICP trajectory's), frame rates from run.json and kiss_run's
stdout, CPU seconds from /usr/bin/time -v. A missing or failed run prints as such, never as 0.
"""
import datetime
import json
import os
import re
import statistics
import sys

METHODS = ["lego", "refined", "gpf"]


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def kiss_stdout(path):
    """kiss_run's 'key value' lines as floats (fps_with_reading, path_length_m, ...)."""
    values = {}
    try:
        for line in open(path):
            parts = line.split()
            if len(parts) >= 2:
                try:
                    values[parts[0]] = float(parts[1])
                except ValueError:
                    pass
    except OSError:
        pass
    return values


def cpu_seconds(path):
    try:
        t = open(path).read()
        return sum(float(re.search(rf"{k} time \(seconds\): ([\d.]+)", t).group(1))
                   for k in ("User", "System"))
    except (OSError, AttributeError):
        return None


def status_mark(run):
    return "" if run is None or run.get("status", "ok") == "ok" else f" ({run['status']})"


def drift(result):
    """Drift % with the reference's uncertainty when it has one (none for exact poses)."""
    u = result.get("drift_pct_uncertainty")
    return f"{result['drift_pct']:.3f}" + (f" ± {u:.2f} %" if u else " %")


def path_error(path_m, distance_m):
    return f"{100.0 * (path_m - distance_m) / distance_m:+.2f} %"


def cell_row(results, name, have_kiss):
    """Drift per method, path-length errors, frames and the verdict of refined vs KISS-ICP."""
    d = os.path.join(results, name)
    runs = {m: load(os.path.join(d, "cmp", m, "run.json")) for m in METHODS}
    evals = {m: load(os.path.join(d, "cmp", m, "result.json")) for m in METHODS}
    row = {"frames": next((r["frames"] for r in runs.values() if r), "-")}
    for m in METHODS:
        e = evals[m]
        row[m] = f"{drift(e)}{status_mark(runs[m])}" if e else "failed"
    ref = evals["refined"]
    row["distance"] = f"{ref['distance_m']:.1f}" if ref else "-"
    row["refined_path"] = (path_error(runs["refined"]["path_length_m"], ref["distance_m"])
                           if ref and runs["refined"] else "-")
    row["refined_hz"] = f"{runs['refined']['hz']:.1f}" if runs["refined"] else "-"
    kiss_eval = load(os.path.join(d, "kiss_eval", "result.json"))
    k = kiss_stdout(os.path.join(d, "kiss.txt"))
    if not have_kiss:
        row.update(kiss="not run (no runner)", kiss_path="-", kiss_hz="-", verdict="-")
        return row
    if not kiss_eval:
        row.update(kiss="failed", kiss_path="-", kiss_hz="-", verdict="-")
        return row
    row["kiss"] = drift(kiss_eval)
    row["kiss_path"] = (path_error(k["path_length_m"], kiss_eval["distance_m"])
                        if "path_length_m" in k else "-")
    row["kiss_hz"] = f"{k['fps_with_reading']:.1f}" if "fps_with_reading" in k else "-"
    row["verdict"] = ("**worse**" if ref and ref["drift_pct"] > kiss_eval["drift_pct"]
                      else "better" if ref else "-")
    return row


def table(results, cells, first_header, have_kiss, with_hz):
    head = f"| {first_header} | frames | metres | lego | refined | gpf | KISS-ICP | refined vs KISS-ICP | path: refined | path: KISS-ICP |"
    if with_hz:
        head += " Hz: refined | Hz: KISS-ICP |"
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for label, name in cells:
        r = cell_row(results, name, have_kiss)
        line = (f"| {label} | {r['frames']} | {r['distance']} | {r['lego']} | {r['refined']} | "
                f"{r['gpf']} | {r['kiss']} | {r['verdict']} | {r['refined_path']} | {r['kiss_path']} |")
        if with_hz:
            line += f" {r['refined_hz']} | {r['kiss_hz']} |"
        lines.append(line)
    return lines


def speed_lines(results):
    """Alternating pairs on drive 0005: each tool's rates and the per-pair ratios."""
    pairs = []
    p = 1
    while os.path.exists(os.path.join(results, f"speed_kiss_{p}.txt")):
        run = load(os.path.join(results, f"speed_ls_{p}", "run.json"))
        k = kiss_stdout(os.path.join(results, f"speed_kiss_{p}.txt"))
        ls_cpu = cpu_seconds(os.path.join(results, f"speed_ls_{p}.time"))
        k_cpu = cpu_seconds(os.path.join(results, f"speed_kiss_{p}.time"))
        if run and "fps_with_reading" in k and ls_cpu and k_cpu:
            n = run["frames"]
            pairs.append((run["hz"], k["fps_with_reading"], n / ls_cpu, k["frames"] / k_cpu))
        p += 1
    if not pairs:
        return ["No speed pairs were measured (no KISS-ICP runner, or every pair failed).", ""]
    try:
        uptime = open(os.path.join(results, "load_speed.txt")).read().strip()
    except OSError:
        uptime = "not recorded"
    med = lambda xs: statistics.median(xs)
    rng = lambda xs: f"{min(xs):.2f} - {max(xs):.2f}"
    wall = [a / b for a, b, _, _ in pairs]
    cpu = [c / d for _, _, c, d in pairs]
    return [
        f"{len(pairs)} pairs in turn (lidar_slam run --ground refined, then kiss_run), drive 0005,",
        "154 frames, each pinned to core 1; wall rates exclude process start (run.json `hz`,",
        "kiss_run `fps_with_reading`), CPU rates are frames / (user + sys) of the whole process.",
        f"uptime right after the pairs: `{uptime}`.",
        "",
        "| | lidar_slam refined | KISS-ICP | ratio (per pair, median) | ratio range |",
        "|---|---:|---:|---:|---:|",
        f"| wall frames/s, median | {med([a for a, _, _, _ in pairs]):.1f} | {med([b for _, b, _, _ in pairs]):.2f} | {med(wall):.2f} | {rng(wall)} |",
        f"| CPU frames/s, median | {med([c for _, _, c, _ in pairs]):.1f} | {med([d for _, _, _, d in pairs]):.2f} | {med(cpu):.2f} | {rng(cpu)} |",
        "",
    ]


def main():
    results, doc, have_kiss, kiss_path = sys.argv[1], sys.argv[2], sys.argv[3] == "1", sys.argv[4]
    load_start = open(os.path.join(results, "load_start.txt")).read().strip()
    load_end = open(os.path.join(results, "load_end.txt")).read().strip()
    kitti = [(f"stride {s} ({10 // s} Hz)", f"kitti_0005_stride{s}") for s in (1, 2, 5, 10)]
    listed = os.path.join(results, "scenarios.txt")
    names = open(listed).read().split() if os.path.exists(listed) else []
    scenarios = [(s, s) for s in names]
    speeds = [(f"{v} m/s, 10 Hz", f"sweep_{v}mps_10hz") for v in (3, 6, 9, 12, 15)]
    rates = [(f"6 m/s, {r} Hz", f"sweep_6mps_{r}hz") for r in (5, 10, 20)]
    L = ["<!-- bench_sequences:begin -->",
         "## Every sequence, beside KISS-ICP (written by `scripts/bench_sequences.sh`)\n",
         f"- Date: {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}; "
         f"uptime at the start: `{load_start}`; at the end: `{load_end}`.",
         "- Drift: final drift as % of the reference path, every trajectory scored by `lidar_slam eval`",
         "  with the sequence's config and reference (KITTI: OXTS as the drift gate does; simulated:",
         "  the exact poses). lego, refined, gpf from one `lidar_slam compare --stride N`; KISS-ICP",
         "  1.2.3 (deskew off, its python defaults otherwise) on the same frames and times,",
         "  laid out by `scripts/kiss_input.py`. Accuracy does not depend on the machine's load.",
         "- ±: the reference's own uncertainty at its start and end fixes (OXTS), propagated to the",
         "  drift; where it exceeds the gap between two figures, that sequence cannot rank them.",
         "- path: the trajectory's length against the reference's, in %.",
         "- `(degraded)` / `(lost)`: run.json status (issue 19's rule). **worse**: refined drifts more",
         "  than KISS-ICP on that sequence.",
         "- Hz columns: one run each, pinned to core 1, under the load above; read them with the",
         "  ratios of the alternating pairs below, not as absolute speeds.",
         ""]
    if not have_kiss:
        L.append(f"KISS-ICP's runner was not found at `{kiss_path}` (set KISS_RUN; build it by "
                 "../shared/anchors/kiss_icp/README.md), so its columns are empty.\n")
    L.append("### KITTI 2011_09_26_drive_0005, every N-th frame, against OXTS\n")
    L += table(results, kitti, "input", have_kiss, True) + [""]
    L.append("### Simulated scenarios (data_samples/scenarios, whole), against the exact poses\n")
    L += table(results, scenarios, "scenario", have_kiss, False) + [""]
    L.append("### offroad_atv's first 200 m at constant speed (speed and sensor-rate sweeps)\n")
    L += table(results, speeds + rates[:1] + rates[2:], "speed, rate", have_kiss, False) + [""]
    L.append("### Speed, alternating runs on one core\n")
    L += speed_lines(results)
    L.append("<!-- bench_sequences:end -->")
    block = "\n".join(L) + "\n"
    text = open(doc).read()
    b, e = text.find("<!-- bench_sequences:begin -->"), text.find("<!-- bench_sequences:end -->")
    if b >= 0 and e > b:
        text = text[:b] + block + text[e + len("<!-- bench_sequences:end -->\n"):]
    else:
        marker = text.find("<!-- bench.sh:begin -->")
        text = (text[:marker] + block + "\n" + text[marker:]) if marker >= 0 else text + "\n" + block
    open(doc, "w").write(text)
    print(f"wrote {doc}")


if __name__ == "__main__":
    main()
