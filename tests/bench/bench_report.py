#!/usr/bin/env python3
"""Runs every performance figure of the issues and prints one table (called by scripts/bench).

    bench_report.py --build DIR [--skip-gbench] [--skip-reference] [--skip-http] [--http CASES] [--json OUT]

1. every Google Benchmark executable in DIR/tests/bench (--benchmark_format=json);
2. the SciPy reference comparison (tests/reference/wind_response_reference.py);
3. the HTTP figures against a real aeroresp-server: wrk on GET /v1/jobs/{id}; a
   cached single-band wind_response submitted with ?wait= then its result fetched, 50 times;
   a stored result's JSON, CSV and first figure fetched 21 times each, for a small and a 5 MB result;
   10,000 queued jobs on a server without workers, then its VmRSS; a 1,000-profile wind ensemble
   through a server with 2 workers (its shards), wall time and peak RSS; the same for a
   1,000-profile trajectory ensemble with its load envelope.
"""

import argparse
import http.client
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tests", "integration"))
from harness import Server  # noqa: E402

# Google Benchmark goals from the issues and the README's table: name -> (goal in ms, figure).
GBENCH_GOALS = {
    "BM_StepGrowthFunctionsThreeRepresentations70s": (2.0, "three step growth functions, 70 s, closed form"),
    "BM_ImpulseResponse20sExact": (5.0, "20 s impulsive response, 18 states, PWLG, exact"),
    "BM_ImpulseResponse20sRk4Paper": (50.0, "same, rk4-paper (Table I steps)"),
    "BM_WindResponseFiveBandsCached": (300.0, "profile-1-like, 5 bands x 3 reps x 6 coords, kernels cached"),
    "BM_WindResponseFiveBandsCold": (1000.0, "same, kernels computed"),
    "BM_Trajectory60s": (50.0, "one 60 s trajectory (40-100 s), 3 reps x 7 coords, output every 0.05 s"),
}


class Table:
    def __init__(self):
        self.rows = []

    def add(self, figure, measured, goal, passed):
        self.rows.append({"figure": figure, "measured": measured, "goal": goal,
                          "pass": "yes" if passed is True else ("NO" if passed is False else "-")})

    def print(self):
        widths = [max(len(str(r[k])) for r in self.rows + [{"figure": "figure", "measured": "measured",
                                                             "goal": "goal", "pass": "pass"}])
                  for k in ("figure", "measured", "goal", "pass")]
        line = "| " + " | ".join("%-*s" % (w, h) for w, h in zip(widths, ("figure", "measured", "goal", "pass"))) + " |"
        print(line)
        print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
        for r in self.rows:
            print("| " + " | ".join("%-*s" % (w, r[k]) for w, k in zip(widths, ("figure", "measured", "goal", "pass"))) + " |")


def run_gbench(build, table, results):
    bench_dir = os.path.join(build, "tests", "bench")
    for name in sorted(os.listdir(bench_dir)):
        path = os.path.join(bench_dir, name)
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            continue
        print("bench: %s" % name, file=sys.stderr, flush=True)
        out = subprocess.run([path, "--benchmark_format=json"], capture_output=True, text=True)
        if out.returncode != 0:
            table.add(name, "exit %d" % out.returncode, "-", False)
            continue
        data = json.loads(out.stdout)
        results["gbench"][name] = data["benchmarks"]
        for b in data["benchmarks"]:
            scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
            ms = b["real_time"] * scale
            goal = GBENCH_GOALS.get(b["name"])
            label = "%s (%s)" % (b["name"], name) if goal is None else "%s: %s" % (b["name"], goal[1])
            table.add(label, "%.3g ms" % ms, "< %g ms" % goal[0] if goal else "-",
                      ms < goal[0] if goal else None)


def run_reference(build, table, results):
    python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    out_json = os.path.join(tempfile.mkdtemp(prefix="aeroresp-ref-"), "reference.json")
    print("bench: SciPy reference comparison", file=sys.stderr, flush=True)
    r = subprocess.run([python, os.path.join(ROOT, "tests", "reference", "wind_response_reference.py"),
                        "--cli", os.path.join(build, "api", "aeroresp"), "--json", out_json],
                       capture_output=True, text=True)
    sys.stderr.write(r.stdout)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        table.add("SciPy reference comparison", "failed (exit %d)" % r.returncode, ">= 20x", False)
        return
    s = json.load(open(out_json, encoding="utf-8"))
    results["reference"] = s
    if s.get("aeroresp_in_process_s") is None:
        table.add("speed vs SciPy (in process)", "no reference_band_bench in the build", ">= 20x", False)
        return
    aeroresp_ms = 1e3 * s["aeroresp_in_process_s"]
    # Every ratio is against the SciPy routes timed in this same run (the reference script), so
    # the machine's load weighs on both sides alike.
    goals = {"expm": 5.0, "dop853": 20.0}
    for method, r in s["routes"].items():
        ratio = r["wall_s"] / s["aeroresp_in_process_s"]
        goal = goals.get(method, 20.0)
        table.add("speed vs SciPy %s (error %.1e vs aeroresp %.1e), 70 s band, 3 reps, 7 coords, kernels computed, "
                  "in process, wall: reference_band_bench vs perf_counter" % (r["label"], r["error_vs_converged"],
                                                                              s["aeroresp_error_vs_converged"]),
                  "%.1fx (%.2f ms vs %.2f ms)" % (ratio, aeroresp_ms, 1e3 * r["wall_s"]),
                  ">= %gx" % goal, ratio >= goal and r["accuracy_equal_or_better"])
    expm = s["routes"].get("expm")
    if s.get("aeroresp_cached_band_s") and expm:
        ratio = expm["wall_s"] / s["aeroresp_cached_band_s"]
        table.add("cached band vs SciPy %s (the whole band): aeroresp's prepared kernels from the cache's bytes, "
                  "then the wind (BM_ReferenceBandCachedBand)" % expm["label"],
                  "%.1fx (%.3f ms vs %.2f ms)" % (ratio, 1e3 * s["aeroresp_cached_band_s"], 1e3 * expm["wall_s"]),
                  ">= 50x", ratio >= 50.0 and expm["accuracy_equal_or_better"])
    e = s.get("ensemble") or {}
    if s.get("aeroresp_kernels_only_s") and e.get("scipy_kernels_s"):
        ratio = e["scipy_kernels_s"] / s["aeroresp_kernels_only_s"]
        table.add("the three kernels alone: BM_ReferenceBandKernelsOnly vs SciPy expm kernels (%.3g s forcing steps)"
                  % e["forcing_step_s"], "%.1fx (%.2f ms vs %.2f ms)" % (
                      ratio, 1e3 * s["aeroresp_kernels_only_s"], 1e3 * e["scipy_kernels_s"]),
                  "kernels < 2 ms", s["aeroresp_kernels_only_s"] < 2e-3)
    if expm:
        ratio = expm["wall_s"] / s["aeroresp_cli_wall_s"]
        table.add("aeroresp CLI, the whole `aeroresp run` process (wind_response job) vs SciPy %s" % expm["label"],
                  "%.2fx (%.1f ms vs %.2f ms)" % (ratio, 1e3 * s["aeroresp_cli_wall_s"], 1e3 * expm["wall_s"]),
                  ">= 2x", ratio >= 2.0)
    table.add("largest difference aeroresp - SciPy %s (of peak)" % s["python_label"],
              "%.2e (%s)" % (s["max_relative_difference"], s["max_difference_at"]), "-", None)
    table.add("error vs converged reference: aeroresp / SciPy %s" % s["python_label"], "%.2e / %.2e" % (
        s["aeroresp_error_vs_converged"], s["python_error_vs_converged"]), "aeroresp <= SciPy",
        s["accuracy_equal_or_better"])
    e = s.get("ensemble")
    if e and e.get("speed_ratio_per_profile"):
        good = e["accuracy_equal_or_better"]
        table.add("ensemble, %d profiles through cached kernels, per profile: aeroresp BandKernelBank vs SciPy "
                  "expm kernels + batched rfft/irfft (error %.1e vs aeroresp %.1e)" % (
                      e["profiles"], e["error_vs_converged_scipy"], e["error_vs_converged_aeroresp"]),
                  "%.1fx (%.3f ms vs %.3f ms)" % (e["speed_ratio_per_profile"], 1e3 * e["aeroresp_per_profile_s"],
                                                  1e3 * e["scipy_per_profile_s"]),
                  ">= 10x", e["speed_ratio_per_profile"] >= 10.0 and good)
        table.add("ensemble, 1,000 profiles with the kernels, aeroresp vs SciPy (the same routes)",
                  "%.1fx" % e["speed_ratio_1000_profiles"], ">= 5x", e["speed_ratio_1000_profiles"] >= 5.0 and good)


def server_supports(option):
    out = subprocess.run([os.path.join(os.environ["AERORESP_BUILD_DIR"], "server", "aeroresp-server"), "--help"],
                         capture_output=True, text=True)
    return option in out.stdout + out.stderr


def run_wrk(workdir, table, results):
    if shutil.which("wrk") is None:
        table.add("GET /v1/jobs/{id} (wrk)", "wrk not installed", ">= 5000/s, 0 errors", False)
        return
    server = Server(workdir, workers=2, name="wrk-server", db=os.path.join(workdir, "wrk-server.db")).start()
    try:
        job = {"kind": "growth_functions", "vehicle": "saturn-c5-like", "flight_time_s": 70, "aero": ["PWLG"],
               "input": "step", "t_end_s": 0.1, "dt_s": 0.001}
        job_id = server.submit(job, wait=30).json()["id"]
        print("bench: wrk -t2 -c32 -d10s GET /v1/jobs/%s" % job_id, file=sys.stderr, flush=True)
        out = subprocess.run(["wrk", "-t2", "-c32", "-d10s", "--latency",
                              "http://127.0.0.1:%d/v1/jobs/%s" % (server.port, job_id)],
                             capture_output=True, text=True).stdout
    finally:
        server.stop()
    sys.stderr.write(out)
    rate = float(re.search(r"Requests/sec:\s+([\d.]+)", out).group(1))
    errors = 0
    socket_errors = re.search(r"Socket errors: connect (\d+), read (\d+), write (\d+), timeout (\d+)", out)
    if socket_errors:
        errors += sum(int(x) for x in socket_errors.groups())
    non2xx = re.search(r"Non-2xx or 3xx responses: (\d+)", out)
    if non2xx:
        errors += int(non2xx.group(1))
    p50 = re.search(r"50%\s+([\d.]+\w+)", out)
    results["wrk"] = {"requests_per_s": rate, "errors": errors, "output": out}
    table.add("GET /v1/jobs/{id}, wrk 2 threads 32 connections 10 s (p50 %s)" % (p50.group(1) if p50 else "?"),
              "%.0f/s, %d errors" % (rate, errors), ">= 5000/s, 0 errors", rate >= 5000 and errors == 0)


def run_cached_wind_response(workdir, table, results, repeats=50):
    extra = ["--cache-mb", "64"] if server_supports("--cache-mb") else []
    server = Server(workdir, workers=2, extra_args=extra, name="latency-server", db=os.path.join(workdir, "latency-server.db")).start()
    job = {"kind": "wind_response", "vehicle": "saturn-c5-like", "flight_times_s": [70],
           "aero": ["II", "PP", "PWLG"], "wind": "profile-1-like"}
    times = []
    try:
        conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=60)
        body = json.dumps(job)
        for _ in range(repeats):
            start = time.perf_counter()
            conn.request("POST", "/v1/jobs?wait=30", body, {"Content-Type": "application/json"})
            resp = conn.getresponse()
            record = json.loads(resp.read())
            if record["status"] != "succeeded":
                raise RuntimeError("wind_response did not succeed: %s" % record)
            conn.request("GET", "/v1/jobs/%s/result" % record["id"])
            resp = conn.getresponse()
            resp.read()
            if resp.status != 200:
                raise RuntimeError("result: HTTP %d" % resp.status)
            times.append(time.perf_counter() - start)
        conn.close()
    finally:
        server.stop()
    warm = sorted(times[1:])
    p50 = warm[len(warm) // 2] * 1e3
    p90 = warm[int(len(warm) * 0.9)] * 1e3
    results["wind_response_latency_ms"] = {"cold": times[0] * 1e3, "p50": p50, "p90": p90,
                                           "cache_option": bool(extra), "all": [t * 1e3 for t in times]}
    label = "cached single-band wind_response, submit ?wait= -> result, p50 of %d (cold %.0f ms, p90 %.0f ms)%s" % (
        len(warm), times[0] * 1e3, p90, "" if extra else "; server without --cache-mb")
    table.add(label, "%.1f ms" % p50, "<= 3 ms", p50 <= 3.0)


def run_export_routes(workdir, table, results, repeats=21):
    """The routes that present a stored result: GET /result (JSON, streamed from the store),
    /result.csv (the default table) and the result's first figure (/plots/{name}.svg), each
    fetched `repeats` times on one connection, for a small result (a single-band wind_response,
    kept parsed between requests) and a larger one (a 105 s impulse_response at a 10 ms output step,
    about 5 MB, parsed from the store for every request)."""
    server = Server(workdir, workers=1, extra_args=["--cache-mb", "64"], name="export-server", db=os.path.join(workdir, "export-server.db")).start()
    jobs = {"small": {"kind": "wind_response", "vehicle": "saturn-c5-like", "flight_times_s": [70],
                      "aero": ["II", "PP", "PWLG"], "wind": "profile-1-like"},
            "large": {"kind": "impulse_response", "vehicle": "saturn-c5-like", "flight_time_s": 70,
                      "aero": ["II", "PP", "PWLG"], "input": "impulse", "duration_s": 105, "output_dt_s": 0.01,
                      "include_events": False}}
    measured = {}
    try:
        for size, job in jobs.items():
            record = server.submit(job, wait=60).json()
            if record["status"] != "succeeded":
                raise RuntimeError("%s export job did not succeed: %s" % (size, record))
            base = "/v1/jobs/%s" % record["id"]
            figure = server.request("GET", base + "/plots").json()["plots"][0]["href"]
            conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=120)
            for route, path in (("result", base + "/result"), ("csv", base + "/result.csv"), ("figure", figure)):
                times, length = [], 0
                for _ in range(repeats):
                    start = time.perf_counter()
                    conn.request("GET", path)
                    resp = conn.getresponse()
                    length = len(resp.read())
                    if resp.status != 200:
                        raise RuntimeError("%s %s: HTTP %d" % (size, path, resp.status))
                    times.append(time.perf_counter() - start)
                warm = sorted(times[1:])
                measured["%s_%s" % (size, route)] = {"p50_ms": warm[len(warm) // 2] * 1e3, "bytes": length,
                                                     "all_ms": [t * 1e3 for t in times]}
            conn.close()
    finally:
        server.stop()
    results["export_routes"] = measured
    for size in jobs:
        label = "%s stored result (%s), GET p50 of %d: JSON result %.1f MB, CSV %.1f MB, figure %.2f MB" % (
            size, "single-band wind_response" if size == "small" else "105 s impulse_response at 10 ms",
            repeats - 1, measured[size + "_result"]["bytes"] / 1e6, measured[size + "_csv"]["bytes"] / 1e6,
            measured[size + "_figure"]["bytes"] / 1e6)
        table.add(label, "result %.1f ms, CSV %.1f ms, figure %.1f ms" % tuple(
            measured["%s_%s" % (size, r)]["p50_ms"] for r in ("result", "csv", "figure")), "-", None)


def run_queued_memory(workdir, table, results, count=10000, threads=4):
    server = Server(workdir, workers=0, name="queue-server", db=os.path.join(workdir, "queue-server.db")).start()
    errors = []
    try:
        rss_idle = server.rss_kb()
        job = json.dumps({"kind": "impulse_response", "vehicle": "saturn-c5-like", "flight_time_s": 70,
                          "aero": ["PWLG"], "input": "impulse"})

        def submitter(k):
            conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=60)
            for i in range(k, count, threads):
                try:
                    conn.request("POST", "/v1/jobs", job, {"Content-Type": "application/json"})
                    resp = conn.getresponse()
                    resp.read()
                    if resp.status != 202:
                        errors.append(resp.status)
                except (OSError, http.client.HTTPException) as e:
                    errors.append(repr(e))
                    conn.close()
            conn.close()

        start = time.monotonic()
        workers = [threading.Thread(target=submitter, args=(k,)) for k in range(threads)]
        for t in workers:
            t.start()
        for t in workers:
            t.join()
        seconds = time.monotonic() - start
        health = server.request("GET", "/v1/health").json()
        rss = server.rss_kb()
    finally:
        server.stop()
    results["queued_jobs"] = {"count": count, "errors": len(errors), "rss_kb": rss, "rss_idle_kb": rss_idle,
                              "queue_depth": health.get("queue_depth"), "submit_s": seconds}
    table.add("%d queued jobs (--workers 0), server VmRSS (idle %.0f MB; %d submits in %.0f s, %d errors)"
              % (count, rss_idle / 1024, count, seconds, len(errors)), "%.0f MB" % (rss / 1024), "< 300 MB",
              rss / 1024 < 300 and not errors and health.get("queue_depth") == count)


def tree_rss_kb(pid):
    """VmRSS of a server and its worker processes (its children), in kB."""
    total = 0
    for p in [pid] + [int(c) for c in subprocess.run(["pgrep", "-P", str(pid)], capture_output=True,
                                                     text=True).stdout.split()]:
        try:
            with open("/proc/%d/status" % p, encoding="ascii") as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        total += int(line.split()[1])
        except OSError:
            pass
    return total


def run_ensemble_through_server(workdir, table, results, count=1000):
    """The example ensemble with 1,000 profiles (5 bands x 3 representations x 4
    coordinates) through a server with 2 workers, its kernels cached by a first run; wall time of
    the second from POST to the finished parent, and the peak VmRSS of the server and its workers."""
    with open(os.path.join(ROOT, "api", "examples", "wind_ensemble.json"), encoding="utf-8") as f:
        job = json.load(f)
    job["winds"]["generator"]["count"] = count
    server = Server(workdir, workers=2, name="ensemble-server", db=os.path.join(workdir, "ensemble-server.db")).start()
    peak_kb = [0]

    def sample_rss():
        peak_kb[0] = max(peak_kb[0], tree_rss_kb(server.pid))

    def run_once():
        start = time.perf_counter()
        record = server.submit(job).json()
        while record["status"] not in ("succeeded", "failed", "cancelled"):
            time.sleep(0.05)
            sample_rss()
            record = server.job(record["id"])
        if record["status"] != "succeeded":
            raise RuntimeError("ensemble did not succeed: %s" % record)
        return time.perf_counter() - start, record

    try:
        cold, _ = run_once()
        warm, record = run_once()
    finally:
        server.stop()
    shards = record.get("shards", {}).get("total", 1)
    results["ensemble_1000_s"] = {"cold": cold, "warm": warm, "shards": shards, "peak_rss_mb": peak_kb[0] / 1024}
    table.add("%d-profile wind_ensemble (5 bands x 3 reps x 4 coordinates) through the server, 2 workers, %d shards, "
              "kernels cached (cold %.1f s); peak RSS of server + workers %.0f MB" % (count, shards, cold, peak_kb[0] / 1024),
              "%.1f s wall" % warm, "< 1.5 s, RSS < 500 MB", warm < 1.5 and peak_kb[0] < 500 * 1024)


def machine():
    """The processor, its cores and the load average (uptime): what every figure depends on."""
    model = "?"
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    uptime = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    return {"cpu": model, "cores": os.cpu_count(), "uptime": uptime}


def run_trajectory_ensemble_through_server(workdir, table, results, count=1000):
    """The trajectory ensemble with its load envelope (api/examples/wind_ensemble_trajectory.json:
    60-80 s with interpolated coefficients, 3 representations, eta1, q_alpha and the bending
    moment at every named station) with 1,000 generated profiles, through a server with 2
    workers and its default sharding: wall time from POST to the finished parent, and the peak
    VmRSS of the server and its workers."""
    with open(os.path.join(ROOT, "api", "examples", "wind_ensemble_trajectory.json"), encoding="utf-8") as f:
        job = json.load(f)
    job["winds"]["generator"]["count"] = count
    server = Server(workdir, workers=2, name="trajectory-ensemble-server", db=os.path.join(workdir, "trajectory-ensemble-server.db")).start()
    peak_kb = [0]

    def sample_rss():
        peak_kb[0] = max(peak_kb[0], tree_rss_kb(server.pid))

    try:
        start = time.perf_counter()
        record = server.submit(job).json()
        while record["status"] not in ("succeeded", "failed", "cancelled"):
            time.sleep(0.1)
            sample_rss()
            record = server.job(record["id"])
        wall = time.perf_counter() - start
        sample_rss()
    finally:
        server.stop()
    if record["status"] != "succeeded":
        raise RuntimeError("trajectory ensemble did not succeed: %s" % record)
    shards = record.get("shards", {}).get("total", 1)
    results["trajectory_ensemble_1000_s"] = {"wall": wall, "shards": shards, "peak_rss_mb": peak_kb[0] / 1024}
    table.add("%d-profile trajectory wind_ensemble with load envelope (60-80 s, 3 reps, eta1, q_alpha, every station's "
              "moment) through the server, 2 workers, %d shards; peak RSS of server + workers %.0f MB"
              % (count, shards, peak_kb[0] / 1024),
              "%.1f s wall" % wall, "< 60 s, RSS < 500 MB", wall < 60.0 and peak_kb[0] < 500 * 1024)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", required=True)
    parser.add_argument("--skip-gbench", action="store_true")
    parser.add_argument("--skip-reference", action="store_true")
    parser.add_argument("--skip-http", action="store_true")
    parser.add_argument("--http", default="wrk,cached,exports,queued,ensemble,trajectory-ensemble",
                        help="the HTTP figures to run, comma-separated (default: all)")
    parser.add_argument("--json", help="write every measurement here")
    args = parser.parse_args()
    os.environ["AERORESP_BUILD_DIR"] = os.path.abspath(args.build)
    table, results = Table(), {"gbench": {}, "machine_before": machine()}
    print("machine: %(cpu)s, %(cores)d cores; %(uptime)s" % results["machine_before"], file=sys.stderr, flush=True)
    if not args.skip_gbench:
        run_gbench(args.build, table, results)
    if not args.skip_reference:
        run_reference(args.build, table, results)
    if not args.skip_http:
        workdir = tempfile.mkdtemp(prefix="aeroresp-bench-")
        try:
            cases = {"wrk": run_wrk, "cached": run_cached_wind_response, "exports": run_export_routes,
                     "queued": run_queued_memory,
                     "ensemble": run_ensemble_through_server,
                     "trajectory-ensemble": run_trajectory_ensemble_through_server}
            for name in args.http.split(","):
                cases[name](workdir, table, results)
        finally:
            shutil.rmtree(workdir, ignore_errors=True)
    results["machine_after"] = machine()
    print()
    print("machine: %s, %d cores; load before: %s; after: %s" % (
        results["machine_before"]["cpu"], results["machine_before"]["cores"], results["machine_before"]["uptime"],
        results["machine_after"]["uptime"]))
    print("commands: %s; %s" % (" ".join(sys.argv), "the SciPy routes: tests/reference/wind_response_reference.py "
                                "--cli %s/api/aeroresp --json OUT" % args.build))
    table.print()
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"table": table.rows, "results": results}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
