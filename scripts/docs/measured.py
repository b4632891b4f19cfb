#!/usr/bin/env python3
"""Measured results in the docs, made by running hbird, never typed.

A page holds each result between two marker lines:

    <!-- BEGIN measured NAME -->
    ...what the generator NAME wrote, first a stamp line...
    <!-- END measured NAME -->

and this script rewrites the block from a real run; the stamp says when,
on which machine and with which command. Running the generators takes
minutes (they fly campaigns), so CI does not re-run them: `--check` only
verifies that every block is known here and carries its stamp, so no
block can be typed by hand without saying so.

  measured.py --list                    the generators and their commands
  measured.py --write NAME.. [--all]    re-run and rewrite the blocks
  measured.py --check FILE..            exit 1 on an unknown or unstamped block
"""
import csv
import datetime
import json
import os
import pathlib
import platform
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
HBIRD = ROOT / "build" / "hbird"
BLOCK = re.compile(
    r"<!-- BEGIN measured (?P<name>[a-z0-9-]+) -->\n(?P<body>.*?)"
    r"<!-- END measured (?P=name) -->", re.S)
STAMP = re.compile(r"^\*Measured \d{4}-\d{2}-\d{2} on .+ with `.+`\.\*$")


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo", encoding="utf-8"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {cpu}"


def run(command, cwd=ROOT):
    print("measured: " + " ".join(shlex.quote(c) for c in command),
          file=sys.stderr)
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True)
    if done.returncode not in (0, 3):  # 3: a trial diverged, still a result
        sys.exit(f"measured: {command[0]} exited {done.returncode}:\n"
                 f"{done.stderr}")
    return done.stdout


def stamp(command):
    today = datetime.date.today().isoformat()
    return f"*Measured {today} on {machine()} with `{command}`.*\n\n"


def paper_tables():
    """Tables 3 and 4: `hbird paper` prints them as Markdown."""
    with tempfile.TemporaryDirectory() as out:
        text = run([str(HBIRD), "paper", "--out", out, "-q"])
    return stamp("build/hbird paper") + text.strip() + "\n"


def sensitivity_grid():
    """NO-ILC's final ratio over loop bandwidth and r, from sweep.csv."""
    with tempfile.TemporaryDirectory() as out:
        run([str(HBIRD), "sweep", "scenarios/sensitivity_bandwidth_qr.yaml",
             "-j", "2", "-q", "--out", out])
        rows = list(csv.DictReader(open(pathlib.Path(out) / "sweep.csv",
                                        encoding="utf-8")))
    keys = [k for k in rows[0] if k not in ("case",)][:2]
    # The sweep's two keys, in file order: the loop (labelled) and r.
    loop_key, r_key = keys
    loops = list(dict.fromkeys(row[loop_key] for row in rows))
    rs = list(dict.fromkeys(row[r_key] for row in rows))
    cell = {(row[r_key], row[loop_key]): row["final_ratio"] for row in rows}
    lines = ["| r \\\\ loop | " + " | ".join(loops) + " |",
             "|---" * (len(loops) + 1) + "|"]
    for r in rs:
        values = []
        for loop in loops:
            text = cell.get((r, loop), "")
            values.append(f"{100 * float(text):.2g}%" if text else "")
        lines.append(f"| {r} | " + " | ".join(values) + " |")
    return (stamp("build/hbird sweep scenarios/sensitivity_bandwidth_qr.yaml "
                  "-j 2") + "\n".join(lines) + "\n")

def campaign(scenario, overrides):
    """summary.json of `hbird run` with these --set overrides."""
    with tempfile.TemporaryDirectory() as out:
        command = [str(HBIRD), "run", scenario, "-q", "--no-plots", "--out",
                   out]
        for override in overrides:
            command += ["--set", override]
        run(command)
        return json.load(open(pathlib.Path(out) / "summary.json",
                              encoding="utf-8"))


def paper_loops():
    """Table 3's setting on each loop and controller model: pitch norms."""
    cases = [
        ("gradient-optimal, PD loop, analytic (`paper_gilc`)",
         "scenarios/paper_gilc.yaml", ["controller_model.source=analytic"]),
        ("gradient-optimal, PD loop, linearised MJCF",
         "scenarios/paper_gilc.yaml", ["controller_model.source=linearised"]),
        ("gradient-optimal, open loop, analytic", "scenarios/paper_gilc.yaml",
         ["feedback.enabled=false", "controller_model.source=analytic"]),
        ("gradient-optimal, open loop, linearised MJCF",
         "scenarios/paper_gilc.yaml",
         ["feedback.enabled=false", "controller_model.source=linearised"]),
        ("norm-optimal, PD loop, analytic (`paper_noilc`)",
         "scenarios/paper_noilc.yaml", ["controller_model.source=analytic"]),
        ("norm-optimal, PD loop, linearised MJCF",
         "scenarios/paper_noilc.yaml", ["controller_model.source=linearised"]),
        ("norm-optimal, open loop, r = 1e-4", "scenarios/paper_noilc.yaml",
         ["feedback.enabled=false", "controller_model.source=analytic"]),
        ("norm-optimal, open loop, r = 300 (`open_loop_noilc`)",
         "scenarios/open_loop_noilc.yaml", []),
    ]
    lines = ["| law, loop, controller model | trial 1 | 3 | 6 | 16 | 16 / 1 | "
             "every trial lower? |", "|---|---|---|---|---|---|---|",
             # The paper's own values (Table 3, pitch), typed from the paper
             # as in hbird/output/paper_tables.cc.
             "| paper, G-ILC (Table 3) | 1.92 | 1.38 | 0.532 | 0.309 | 16% | "
             "yes |",
             "| paper, NO-ILC (Table 3) | 1.92 | 1.24 | 0.476 | 0.121 | 6.3% | "
             "yes |"]
    for label, scenario, overrides in cases:
        summary = campaign(scenario, overrides)
        pitch = [t["error_2norm"]["pitch"] for t in summary["trials"]]
        if len(pitch) < 16:
            lines.append(f"| {label} | stopped after trial {len(pitch)}: "
                         f"{summary['stopped']['message']} |||||| |")
            continue
        rises = [k + 1 for k in range(1, len(pitch))
                 if pitch[k] >= pitch[k - 1]]
        lower = "yes" if not rises else f"no (trial {rises[0]} is not)"
        cells = " | ".join(f"{pitch[k - 1]:.3g}" for k in (1, 3, 6, 16))
        lines.append(f"| {label} | {cells} | {100 * pitch[15] / pitch[0]:.2g}%"
                     f" | {lower} |")
    return (stamp("build/hbird run SCENARIO -q --no-plots --set KEY=VALUE "
                  "(each row's keys: scripts/docs/measured.py)") +
            "\n".join(lines) + "\n")


def sweep_rows(sweep_file):
    """sweep.csv of `hbird sweep FILE -j 2`, its rows as dicts."""
    with tempfile.TemporaryDirectory() as out:
        run([str(HBIRD), "sweep", sweep_file, "-j", "2", "-q", "--out", out])
        return list(csv.DictReader(open(pathlib.Path(out) / "sweep.csv",
                                        encoding="utf-8")))


def short(label):
    """A grid value to 4 significant digits (a label is text)."""
    try:
        return f"{float(label):.4g}"
    except ValueError:
        return label


def ranges(labels, flags):
    """The grid values where `flags` hold, as runs: "a .. b, c"."""
    runs, start, last = [], None, None
    for label, flag in zip(labels, flags):
        if flag and start is None:
            start = label
        if flag:
            last = label
        if not flag and start is not None:
            runs.append(start if start == last else f"{start} .. {last}")
            start = None
    if start is not None:
        runs.append(start if start == last else f"{start} .. {last}")
    return ", ".join(runs) if runs else "none"


def mismatch_sweeps():
    """The three shipped mismatch sweeps: where each law converges, is
    monotone, is predicted to contract, is certified."""
    files = [("scenarios/mismatch_inertia.yaml", "perturbation.inertia_scale"),
             ("scenarios/mismatch_com_offset.yaml",
              "perturbation.com_offset_m"),
             ("scenarios/mismatch_motor_lag.yaml",
              "perturbation.motor_time_constant_s")]
    lines = ["| sweep | case group | values | final ratio < 1 | monotone | "
             "final ratio (range) | certified (\\|\\|I - G_true L\\|\\| < 1) |",
             "|---|---|---|---|---|---|---|"]
    for sweep_file, axis in files:
        rows = sweep_rows(sweep_file)
        group_key = next(k for k in rows[0] if k not in ("case", axis) and
                         k in ("law", "law_name", "feedback.enabled"))
        for group in dict.fromkeys(r[group_key] for r in rows):
            mine = [r for r in rows if r[group_key] == group]
            labels = [short(r[axis]) for r in mine]
            converged = [r["diverged"] == "0" and r["final_ratio"] != "" and
                         float(r["final_ratio"]) < 1 for r in mine]
            monotone = [r["monotone"] == "1" for r in mine]
            certified = [r.get("certified_monotone") == "1" for r in mine]
            ratios = [float(r["final_ratio"]) for r in mine
                      if r["final_ratio"] != ""]
            spread = (f"{min(ratios):.2g} .. {max(ratios):.2g}" if ratios
                      else "")
            name = pathlib.Path(sweep_file).stem
            label = group if len(group) < 40 else group[:37] + "..."
            lines.append(
                f"| `{name}` | {group_key} {label} | {labels[0]} .. "
                f"{labels[-1]} ({len(labels)}) | {ranges(labels, converged)} | "
                f"{ranges(labels, monotone)} | {spread} | "
                f"{ranges(labels, certified)} |")
    return (stamp("build/hbird sweep scenarios/mismatch_{inertia,com_offset,"
                  "motor_lag}.yaml -j 2") + "\n".join(lines) + "\n")


def bench_json(command):
    """The benchmarks' results: hbird_bench's own reporter prints ratios
    on the console, so the JSON goes to a file."""
    with tempfile.TemporaryDirectory() as out:
        path = pathlib.Path(out) / "bench.json"
        run(command + [f"--benchmark_out={path}",
                       "--benchmark_out_format=json"])
        return json.load(open(path, encoding="utf-8"))["benchmarks"]


def bench_campaigns():
    """Physics steps/s of raw mj_step and of whole campaigns, one run."""
    command = ["build/hbird_bench",
               "--benchmark_filter=BM_RawMjStep|BM_Campaign/(gradient_optimal|"
               "gradient_fixed|norm_optimal_dense|norm_optimal_riccati)/"]
    results = bench_json(command)
    rate = {b["name"].split("/min_time")[0]: b["steps_per_s"] for b in results}
    at_rest = rate["BM_RawMjStep/at_rest"]
    turning = rate["BM_RawMjStep/turning"]
    rows = [("raw `mj_step`, at rest", "BM_RawMjStep/at_rest"),
            ("raw `mj_step`, turning", "BM_RawMjStep/turning"),
            ("campaign, gradient-optimal (`paper_gilc`)",
             "BM_Campaign/gradient_optimal"),
            ("campaign, gradient, fixed beta", "BM_Campaign/gradient_fixed"),
            ("campaign, norm-optimal, Riccati solver (`paper_noilc`)",
             "BM_Campaign/norm_optimal_riccati"),
            ("campaign, norm-optimal, dense solver",
             "BM_Campaign/norm_optimal_dense")]
    lines = ["| | steps/s | time per step vs raw at rest | vs raw turning |",
             "|---|---|---|---|"]
    for label, name in rows:
        steps = rate[name]
        lines.append(f"| {label} | {steps:,.0f} | {at_rest / steps:.2f}x | "
                     f"{turning / steps:.2f}x |")
    return (stamp("build/hbird_bench --benchmark_filter='BM_RawMjStep|"
                  "BM_Campaign/...'") + "\n".join(lines) + "\n")


def bench_medians(names, repetitions=5):
    """Median CPU time (ms) of each benchmark, interleaved repetitions."""
    pattern = "|".join(names)
    command = ["build/hbird_bench", f"--benchmark_filter={pattern}",
               f"--benchmark_repetitions={repetitions}",
               "--benchmark_enable_random_interleaving=true",
               "--benchmark_report_aggregates_only=true"]
    results = bench_json(command)
    medians = {}
    for b in results:
        if b.get("aggregate_name") != "median":
            continue
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        medians[b["run_name"].split("/min_time")[0]] = b["cpu_time"] * scale
    return command, medians


def bench_plugin():
    """A law through the plugin boundary against the same law built in."""
    command, t = bench_medians(
        ["BM_Campaign/(gradient_optimal|plugin_gradient_optimal)/",
         "BM_LawUpdate/(gradient_optimal|plugin_gradient_optimal)$"])
    built_in, plugin = (t["BM_Campaign/gradient_optimal"],
                        t["BM_Campaign/plugin_gradient_optimal"])
    update, plugin_update = (t["BM_LawUpdate/gradient_optimal"],
                             t["BM_LawUpdate/plugin_gradient_optimal"])
    return (stamp("build/hbird_bench --benchmark_filter='BM_Campaign/"
                  "(gradient_optimal|plugin_gradient_optimal)/|BM_LawUpdate/"
                  "...' --benchmark_repetitions=5 "
                  "--benchmark_enable_random_interleaving=true") +
            "| medians of CPU time | built in | as a plugin | ratio |\n"
            "|---|---|---|---|\n"
            f"| campaign (`paper_gilc`) | {built_in:.0f} ms | {plugin:.0f} ms "
            f"| {plugin / built_in:.3f} |\n"
            f"| one update, N = 1000 x 3 | {1e3 * update:.0f} us | "
            f"{1e3 * plugin_update:.0f} us | {plugin_update / update:.3f} |\n")


def bench_disturbance():
    """What evaluating and applying a disturbance costs a campaign."""
    names = ["gradient_optimal", "gradient_optimal_paper_gust_no_effect",
             "gradient_optimal_dryden_no_effect", "gradient_optimal_paper_gust",
             "gradient_optimal_dryden"]
    command, t = bench_medians(["BM_Campaign/(" + "|".join(names) + ")/"])
    base = t["BM_Campaign/gradient_optimal"]
    labels = {"gradient_optimal": "undisturbed `paper_gilc`",
              "gradient_optimal_paper_gust_no_effect":
                  "the paper's gust evaluated, zero wrench applied",
              "gradient_optimal_dryden_no_effect":
                  "Dryden turbulence evaluated, zero wrench applied",
              "gradient_optimal_paper_gust": "the paper's gust acting",
              "gradient_optimal_dryden": "Dryden turbulence acting"}
    lines = ["| campaign (medians of CPU time) | time | vs undisturbed |",
             "|---|---|---|"]
    for name in names:
        value = t["BM_Campaign/" + name]
        lines.append(f"| {labels[name]} | {value:.0f} ms | "
                     f"{100 * (value / base - 1):+.1f}% |")
    return (stamp("build/hbird_bench --benchmark_filter='BM_Campaign/"
                  "(gradient_optimal...)/' --benchmark_repetitions=5 "
                  "--benchmark_enable_random_interleaving=true") +
            "\n".join(lines) + "\n")


def bench_python():
    """A law written in Python against the built-in dense norm-optimal."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "build" / "python"))
    command = ["/usr/bin/python3", "bench/python_law_bench.py", "--cpu",
               "--repetitions", "3"]
    print("measured: " + " ".join(command), file=sys.stderr)
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True,
                          text=True)
    if done.returncode != 0:
        sys.exit(f"measured: python_law_bench.py exited {done.returncode}:\n"
                 f"{done.stderr}")
    body = "\n".join("    " + line for line in done.stdout.strip().splitlines())
    return (stamp("PYTHONPATH=build/python /usr/bin/python3 "
                  "bench/python_law_bench.py --cpu --repetitions 3") +
            "What it printed:\n\n" + body + "\n")


def fit_parallel():
    """One fit with -j 1 and -j 2: wall time, and whether fit.json agrees."""
    fit_file = "scenarios/fit_table3_noilc.yaml"
    walls, texts = {}, {}
    for jobs in (1, 2):
        with tempfile.TemporaryDirectory() as out:
            start = datetime.datetime.now()
            run([str(HBIRD), "fit", fit_file, "-q", "-j", str(jobs), "--out",
                 out])
            walls[jobs] = (datetime.datetime.now() - start).total_seconds()
            texts[jobs] = (pathlib.Path(out) / "fit.json").read_bytes()
    load = os.getloadavg()[0]
    same = "identical" if texts[1] == texts[2] else "DIFFERENT"
    return (stamp(f"build/hbird fit {fit_file} -q -j 1, then -j 2") +
            "| workers | wall time | speed-up |\n|---|---|---|\n"
            f"| 1 | {walls[1]:.2f} s | 1 |\n"
            f"| 2 | {walls[2]:.2f} s | {walls[1] / walls[2]:.2f}x |\n\n"
            f"fit.json of the two runs: {same}; load average {load:.1f} "
            "when it ended.\n")


def identify_errors():
    """`hbird identify`'s errors against the truth, and learning with its
    model, as its tests print them: the records of the error rows are the
    linearised stand's (so the true blocks are known exactly), those of the
    learning row are flown on the MuJoCo stand."""
    binary = ROOT / "build" / "tests" / "hbird_cli_tests"
    command = [str(binary), "--gtest_filter=IdentifyCommandTest.*"]
    text = run(command)
    noise_free = re.search(r"identify-noise-free: error (\S+)", text)
    noisy = re.findall(
        r"identify-noise: trials (\d+) error (\S+) operator (\S+)", text)
    learning = re.search(r"identify-learning: \|\|e_10\|\| / \|\|e_1\|\| = "
                         r"(\S+) with the identified model, (\S+) with", text)
    if not (noise_free and noisy and learning):
        sys.exit("measured: identify tests printed no figures:\n" + text)
    lines = ["| records | trials | error of the Markov blocks | "
             "error of the lifted G (2-norm) |", "|---|---|---|---|",
             "| noise-free, PD stand at 4 ms (N = 200), white torque "
             f"0.01 N m | 7 | {float(noise_free.group(1)):.2g} | - |"]
    for trials, error, operator in noisy:
        lines.append("| realistic stand at 10 ms (N = 100), its noise, white "
                     f"torque 0.03 N m | {trials} | {100 * float(error):.3g}% "
                     f"| {100 * float(operator):.3g}% |")
    return (stamp("build/tests/hbird_cli_tests "
                  "--gtest_filter='IdentifyCommandTest.*'") +
            "\n".join(lines) + "\n\n"
            "Norm-optimal learning (q = 1, r = 1e-4) on the MuJoCo stand with "
            "+15% inertia and a 4 ms input delay, the model identified from 8 "
            "trials flown on it: ||e_10|| / ||e_1|| = "
            f"{float(learning.group(1)):.2g} with the identified model, "
            f"{float(learning.group(2)):.2g} with the nominal plant "
            "linearised.\n")


def bench_constrained():
    """The constrained norm-optimal update against the unconstrained Riccati
    update at N = 1000 x 3, warm and cold, and one Riccati factorisation."""
    names = ["BM_LawUpdate/norm_optimal_riccati$", "BM_ConstrainedUpdate$",
             "BM_ConstrainedUpdateCold$", "BM_NormOptimalReset/riccati$"]
    command, t = bench_medians(names, repetitions=3)
    base = t["BM_LawUpdate/norm_optimal_riccati"]
    rows = [("norm-optimal, Riccati (unconstrained)",
             "BM_LawUpdate/norm_optimal_riccati"),
            ("constrained, warm (last trial's sides kept)",
             "BM_ConstrainedUpdate"),
            ("constrained, cold (the law reset before each call)",
             "BM_ConstrainedUpdateCold"),
            ("one Riccati factorisation (norm-optimal Reset)",
             "BM_NormOptimalReset/riccati")]
    lines = ["| medians of CPU time | time | ratio to the unconstrained "
             "update |", "|---|---|---|"]
    for label, name in rows:
        lines.append(f"| {label} | {1e3 * t[name]:.0f} us | "
                     f"{t[name] / base:.1f}x |")
    load = os.getloadavg()[0]
    return (stamp("build/hbird_bench --benchmark_filter='" +
                  "|".join(names) + "' --benchmark_repetitions=3 "
                  "--benchmark_enable_random_interleaving=true") +
            "\n".join(lines) + f"\n\nLoad average {load:.1f} when it "
            "ended (2 cores, shared).\n")
def fit_bootstrap():
    """Bootstrap intervals on one shipped paper fit (Table 4 NO-ILC's R)."""
    fit_file = "scenarios/fit_table4_noilc.yaml"
    sets = ["fit.bootstrap.replicas=10", "fit.bootstrap.max_evaluations=10"]
    options = [word for s in sets for word in ("--set", s)]
    with tempfile.TemporaryDirectory() as out:
        start = datetime.datetime.now()
        run([str(HBIRD), "fit", fit_file, "-q", "-j", "2", "--out", out] +
            options)
        wall = (datetime.datetime.now() - start).total_seconds()
        fit = json.loads((pathlib.Path(out) / "fit.json").read_text())
    rows = ""
    replicas = fit["bootstrap_replicas"]
    for i, p in enumerate(fit["parameters"]):
        low, high = p["interval_95_linearised"]
        b_low, b_high = p["interval_95_bootstrap"]
        moved = sum(1 for r in replicas if r["values"][i] != p["value"])
        rows += (f"| `{p['key']}` | {p['value']:.6g} | [{low:.4g}, {high:.4g}] "
                 f"| [{b_low:.6g}, {b_high:.6g}] | {moved} of {len(replicas)} "
                 f"| {p['bootstrap_replicas_at_bound']} |\n")
    stops = sorted({r["stop_reason"] for r in replicas})
    return (stamp(f"build/hbird fit {fit_file} -q -j 2 " + " ".join(
                f"--set {s}" for s in sets)) +
            "| key | fitted | 95% linearised (widened by the misfit) "
            "| 95% bootstrap | replicas that left the optimum "
            "| replicas at a range end |\n"
            "|---|---|---|---|---|---|\n" + rows +
            f"\n{fit['bootstrap_evaluations']} bootstrap campaigns, "
            f"{fit['evaluations']} for the fit itself; {wall:.1f} s wall on 2 "
            f"workers. The replicas stopped by: {'; '.join(stops)}.\n")


GENERATORS = {
    "identify-errors": identify_errors,
    "bench-constrained": bench_constrained,
    "fit-parallel": fit_parallel,
    "fit-bootstrap": fit_bootstrap,
    "bench-python": bench_python,
    "bench-plugin": bench_plugin,
    "bench-disturbance": bench_disturbance,
    "bench-campaigns": bench_campaigns,
    "mismatch-sweeps": mismatch_sweeps,
    "paper-loops": paper_loops,
    "paper-tables": paper_tables,
    "sensitivity-grid": sensitivity_grid,
}
# The videos' and the report's figures (docs/reports.md).
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import measured_video  # noqa: E402
GENERATORS.update(measured_video.generators(ROOT, HBIRD, run, stamp,
                                            bench_json))


def blocks(path):
    return list(BLOCK.finditer(path.read_text(encoding="utf-8")))


def pages():
    return sorted((ROOT / "docs").rglob("*.md")) + [ROOT / "README.md"]


def write(names):
    made = {}
    for path in pages():
        text = path.read_text(encoding="utf-8")
        changed = False
        for match in reversed(blocks(path)):
            name = match["name"]
            if name not in names:
                continue
            if name not in made:
                made[name] = GENERATORS[name]()
            start, end = match.span("body")
            text = text[:start] + made[name] + text[end:]
            changed = True
        if changed:
            path.write_text(text, encoding="utf-8")
            print(f"measured: rewrote {path.relative_to(ROOT)}",
                  file=sys.stderr)
    missing = set(names) - set(made)
    if missing:
        sys.exit("measured: no block for " + ", ".join(sorted(missing)))


def check(files):
    bad = 0
    for path in files:
        for match in blocks(path):
            name, body = match["name"], match["body"]
            first = body.splitlines()[0] if body.strip() else ""
            if name not in GENERATORS:
                print(f"{path}: measured block '{name}': no such generator in "
                      "scripts/docs/measured.py", file=sys.stderr)
                bad = 1
            elif not STAMP.match(first):
                print(f"{path}: measured block '{name}': its first line must "
                      "be the stamp (re-run scripts/docs/measured.py --write "
                      f"{name})", file=sys.stderr)
                bad = 1
    return bad


def main(argv):
    if argv[:1] == ["--list"]:
        for name, generator in GENERATORS.items():
            print(f"{name}: {generator.__doc__}")
        return 0
    if argv[:1] == ["--write"]:
        names = list(GENERATORS) if argv[1:] == ["--all"] else argv[1:]
        unknown = [n for n in names if n not in GENERATORS]
        if unknown or not names:
            sys.exit("measured: --write NAME.. or --all; known: " +
                     ", ".join(GENERATORS))
        write(names)
        return 0
    if argv[:1] == ["--check"]:
        files = [pathlib.Path(f) for f in argv[1:]] or pages()
        return check(files)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
