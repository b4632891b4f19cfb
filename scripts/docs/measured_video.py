"""Generators of measured.py for the videos and the report (docs/reports.md).

Kept apart so measured.py stays one list of names; each generator gets
measured.py's helpers (run, stamp, bench_json) and returns a stamped block.
"""
import json
import os
import pathlib
import resource
import shutil
import statistics
import subprocess
import tempfile


def generators(root, hbird, run, stamp, bench_json):
    """The generators, bound to measured.py's helpers."""

    def render_throughput():
        """hbird's video frames against raw OSMesa, one bench run."""
        configs = [("640x480", "side by side", "w:640/h:480/shadows:1/side_by_side:1"),
                   ("640x480", "single", "w:640/h:480/shadows:1/side_by_side:0"),
                   ("1280x720", "side by side",
                    "w:1280/h:720/shadows:1/side_by_side:1"),
                   ("1280x720", "single", "w:1280/h:720/shadows:1/side_by_side:0")]
        pattern = "BM_RenderThroughput/(" + "|".join(c[2] for c in configs) + ")/"
        command = ["build/hbird_bench", f"--benchmark_filter={pattern}"]
        results = {b["name"].split("/iterations")[0]: b
                   for b in bench_json(command)}
        lines = ["| frame | panes | raw OSMesa | scene (+ ghost, arrow) | "
                 "frames (all hbird draws) | encoded | frames / scene | "
                 "frames / raw | encoded / raw |",
                 "|---|---|---|---|---|---|---|---|---|"]
        for size, layout, args in configs:
            b = results["BM_RenderThroughput/" + args]
            lines.append(
                f"| {size} | {layout} | {b['raw_fps']:.2f} | "
                f"{b['scene_fps']:.2f} | {b['frames_fps']:.2f} | "
                f"{b['encoded_fps']:.2f} | {b['frames_vs_scene']:.2f} | "
                f"{b['frames_vs_raw']:.2f} | {b['encoded_vs_raw']:.2f} |")
        load = os.getloadavg()[0]
        return (stamp("build/hbird_bench --benchmark_filter="
                      "'BM_RenderThroughput/(w:640/h:480|w:1280/h:720)/"
                      "shadows:1/...'") +
                "Frames per second, shadows and reflections on (the "
                "default), 30 frames a round, 2 rounds, alternating frame by "
                "frame.\n\n" + "\n".join(lines) +
                f"\n\nLoad average {load:.1f} when it ended (2 cores).\n")

    def render_breakdown():
        """What each part of a side-by-side frame costs, one bench run."""
        command = ["build/hbird_bench",
                   "--benchmark_filter=BM_RenderCostBreakdown/"]
        lines = ["| frame | raw OSMesa | hbird, bare | ghost | arrow | "
                 "plots | text | hbird frame |",
                 "|---|---|---|---|---|---|---|---|"]
        for b in bench_json(command):
            size = b["name"].split("/w:")[1].split("/iterations")[0]
            size = size.replace("/h:", "x")
            lines.append(
                f"| {size} | {b['raw_ms']:.0f} | {b['bare_ms']:.0f} | "
                f"{b['ghost_ms']:.0f} | {b['arrow_ms']:.0f} | "
                f"{b['plots_ms']:.0f} | {b['text_ms']:.0f} | "
                f"{b['frame_ms']:.0f} |")
        load = os.getloadavg()[0]
        return (stamp("build/hbird_bench --benchmark_filter="
                      "BM_RenderCostBreakdown/") +
                "Milliseconds per side-by-side frame (shadows and "
                "reflections on), 15 frames of each variant, alternating "
                "frame by frame; a part's cost is the full frame less the "
                "frame without it.\n\n" + "\n".join(lines) +
                f"\n\nLoad average {load:.1f} when it ended (2 cores).\n")

    def children_cpu_s():
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        return usage.ru_utime + usage.ru_stime

    def timed(command):
        """CPU seconds (user + sys) of one child run."""
        before = children_cpu_s()
        run(command)
        return children_cpu_s() - before

    def report_costs():
        """report.html of a 16-trial paper_noilc run: size, parts, and the
        time the replay adds."""
        with tempfile.TemporaryDirectory() as out:
            run_dir = pathlib.Path(out) / "run"
            run_cpu = timed([str(hbird), "run", "scenarios/paper_noilc.yaml",
                             "-q", "--out", str(run_dir)])
            timing = json.load(open(run_dir / "timing.json", encoding="utf-8"))
            campaign_s = timing["total_elapsed_s"]
            with_replay = (run_dir / "report.html").stat().st_size
            page = (run_dir / "report.html").read_text(encoding="utf-8")
            bare_dir = pathlib.Path(out) / "bare"
            shutil.copytree(run_dir, bare_dir)
            (bare_dir / "model_geometry.json").unlink()
            report = [str(hbird), "report"]
            cpu_with, cpu_without = [], []
            for _ in range(3):  # interleaved: load changes hit both
                cpu_with.append(timed(report + [str(run_dir)]))
                cpu_without.append(timed(report + [str(bare_dir)]))
            without_replay = (bare_dir / "report.html").stat().st_size
        added = statistics.median(cpu_with) - statistics.median(cpu_without)
        data = sum(len(chunk) for chunk in page.split(
            '<script type="application/json" id="replay-data">')[1:2]
            for chunk in [chunk.split("</script>")[0]])
        return (stamp("build/hbird run scenarios/paper_noilc.yaml -q; "
                      "build/hbird report DIR, with and without "
                      "model_geometry.json (3 runs each)") +
                "| | |\n|---|---|\n"
                f"| `report.html` of the 16-trial run | {with_replay:,} bytes |\n"
                f"| the same page without the replay | {without_replay:,} "
                "bytes |\n"
                f"| of which the replay's recorded states | {data:,} bytes |\n"
                f"| `hbird report`, CPU (median of 3) | "
                f"{statistics.median(cpu_with):.3f} s with the replay, "
                f"{statistics.median(cpu_without):.3f} s without |\n"
                f"| the replay's share | {added:.3f} s CPU, "
                f"{100 * added / campaign_s:.1f}% of the campaign's "
                f"{campaign_s:.2f} s (`timing.json`), "
                f"{100 * added / run_cpu:.1f}% of the whole run's "
                f"{run_cpu:.2f} s CPU (`hbird run` with plots and report) |\n")

    return {"render-throughput": render_throughput,
            "render-breakdown": render_breakdown,
            "report-costs": report_costs}
