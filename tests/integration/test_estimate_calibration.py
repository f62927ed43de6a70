"""The admission estimate is an upper bound (docs/reliability.md, "Estimate calibration"): for
documents drawn across each kind's size fields (seeded), each run by the CLI as a worker would
run it, the measured CPU, peak RSS and result bytes stay within the kind's stated factor of the
estimate. CPU is compared as a ratio to a calibration job measured in the same run, so the test
holds on any machine; the CLI's own start (catalogs, schemas) is measured on a trivial job and
taken off."""

import json
import os
import random
import subprocess
import tempfile

from harness import ROOT, SkipTest, example, expect, test

# Per kind: (CPU, memory, result) factors, measured / estimate, that the estimate bounds.
# docs/reliability.md states the same table; keep them equal.
FACTORS = {
    "growth_functions": (2.0, 1.0, 1.0),
    "impulse_response": (2.0, 1.0, 1.0),
    "extremes": (2.0, 1.0, 1.0),
    "wind_response": (2.0, 1.0, 1.0),
    "gust_sweep": (2.0, 1.0, 1.0),
    "flutter": (2.0, 1.0, 1.0),
    "lifting_surface": (2.0, 1.0, 1.0),
    "wind_ensemble": (2.0, 1.0, 1.0),
    "turbulence_response": (2.0, 1.0, 1.0),
    "trajectory_response": (2.0, 1.0, 1.0),
}
# Below these a measurement is the CLI's noise, not the job's: CPU seconds and RSS bytes.
CPU_SLACK_S = 0.15
RSS_SLACK_BYTES = 12e6


def cli_binary():
    build = os.environ.get("AERORESP_BUILD_DIR", os.path.join(ROOT, "build"))
    return os.path.join(build, "api", "aeroresp")


def measured_run(path, out_path):
    """CPU seconds, peak RSS bytes and result bytes of `aeroresp run path` (wait4's own rusage)."""
    with open(out_path, "wb") as out:
        proc = subprocess.Popen([cli_binary(), "run", path], stdout=out, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        stderr = proc.stderr.read().decode(errors="replace")
        proc.stderr.close()
    expect(proc.returncode == 0, "%s: exit %d: %s" % (path, proc.returncode, stderr[:400]))
    return usage.ru_utime + usage.ru_stime, usage.ru_maxrss * 1024.0, os.path.getsize(out_path) - 1


def estimate(path):
    r = subprocess.run([cli_binary(), "estimate", path], capture_output=True, text=True)
    expect(r.returncode == 0, "%s: estimate exit %d: %s" % (path, r.returncode, r.stderr[:400]))
    return json.loads(r.stdout)


def inline_vehicle(rng, segments_per_cone=1, shape_stations=None):
    """saturn-c5-like as an inline document, its conic segments cut into pieces and its mode
    shapes resampled on more stations (what drives the band kernels and the quadrature)."""
    with open(os.path.join(ROOT, "api", "catalog", "vehicles", "saturn-c5-like.json"), encoding="utf-8") as f:
        v = json.load(f)
    xs, rs = v["body"]["stations_m"], v["body"]["radii_m"]
    nx, nr = [xs[0]], [rs[0]]
    for i in range(1, len(xs)):
        pieces = segments_per_cone if rs[i] != rs[i - 1] else 1
        for p in range(1, pieces + 1):
            f = p / pieces
            nx.append(xs[i - 1] + (xs[i] - xs[i - 1]) * f)
            nr.append(rs[i - 1] + (rs[i] - rs[i - 1]) * f)
    v["body"] = {"stations_m": nx, "radii_m": nr}
    v["bands"] = [b for b in v["bands"] if b["flight_time_s"] == 70]
    if shape_stations:
        for band in v["bands"]:
            for mode in band["bending_modes"]:
                s, d = mode["shape"]["stations_m"], mode["shape"]["deflections"]
                n = shape_stations
                ns = [s[0] + (s[-1] - s[0]) * k / (n - 1) for k in range(n)]
                nd, j = [], 0
                for x in ns:
                    while j + 2 < len(s) and s[j + 1] < x:
                        j += 1
                    t = (x - s[j]) / (s[j + 1] - s[j])
                    nd.append(d[j] + (d[j + 1] - d[j]) * min(max(t, 0.0), 1.0))
                mode["shape"] = dict(mode["shape"], stations_m=ns, deflections=nd)
    return v


def documents(rng):
    """(kind, label, job) drawn across each kind's size fields."""
    docs = []
    for _ in range(2):
        job = example("growth_functions")
        job["dt_s"] = rng.choice([0.0002, 0.0001, 0.00005])
        job["t_end_s"] = rng.choice([1.0, 2.0])
        docs.append(("growth_functions", "dt %g t_end %g" % (job["dt_s"], job["t_end_s"]), job))
    job = example("growth_functions")
    job.update({"method": "quadrature", "t_end_s": 0.5, "dt_s": 0.001,
                "vehicle": inline_vehicle(rng, shape_stations=rng.choice([2000, 4000]))})
    docs.append(("growth_functions", "quadrature, dense shapes", job))

    for _ in range(2):
        job = example("impulse_response")
        job["duration_s"] = rng.choice([10, 20, 60])
        job["output_dt_s"] = rng.choice([0.01, 0.002])
        docs.append(("impulse_response", "duration %g dt %g" % (job["duration_s"], job["output_dt_s"]), job))
    job = example("impulse_response")
    job.update({"integrator": "rk4-paper", "rk4_refinement": rng.choice([10, 20, 40]), "duration_s": 20, "output_dt_s": 0.05})
    docs.append(("impulse_response", "rk4-paper refinement %d" % job["rk4_refinement"], job))
    job = example("impulse_response")
    pieces = rng.choice([40, 80, 120])
    job.update({"vehicle": inline_vehicle(rng, segments_per_cone=pieces), "duration_s": 5, "aero": ["PWLG"]})
    docs.append(("impulse_response", "%d pieces per cone" % pieces, job))

    for _ in range(2):
        n = rng.choice([5000, 10000, 20000])
        sets = {}
        for rep in ("II", "PWLG"):
            alt = [1000.0 + 5.0 * k for k in range(n)]
            vals = [rng.uniform(-1, 1) for _ in range(n)]
            sets[rep] = {"eta1": {"altitude_m": alt, "values": vals}}
        docs.append(("extremes", "%d samples x 2" % n, {"kind": "extremes", "sets": sets}))

    job = example("wind_response")
    job["flight_times_s"] = rng.sample([50, 60, 70, 80, 90], 2)
    docs.append(("wind_response", "two bands", job))
    job = example("wind_response")
    job["flight_times_s"] = [70]
    job["wind"] = {"model": {"seed": 3, "from_m": 0, "to_m": 20000, "step_m": 25, "peak_mps": 60,
                             "peak_altitude_m": 12000, "components": rng.choice([5000, 20000])}}
    docs.append(("wind_response", "spectral wind %d components" % job["wind"]["model"]["components"], job))

    for _ in range(2):
        job = example("gust_sweep")
        job["wavelength_m"]["count"] = rng.choice([1000, 4000])
        job["max_lump_length_m"] = rng.choice([0, 0.05, 0.01])
        docs.append(("gust_sweep", "count %d lumps %g" % (job["wavelength_m"]["count"], job["max_lump_length_m"]), job))
    job = example("gust_sweep_coupled")
    job["wavelength_m"]["count"] = rng.choice([20, 50])
    docs.append(("gust_sweep", "coupled %d" % job["wavelength_m"]["count"], job))

    for _ in range(2):
        job = example("flutter")
        job["speed"]["count"] = rng.choice([500, 2000, 5000])
        job["mach"] = [0.0] * rng.choice([1, 3, 5])
        docs.append(("flutter", "section %d speeds x %d" % (job["speed"]["count"], len(job["mach"])), job))
    job = example("flutter_surface")
    job.update({"aerodynamics": "lifting_surface", "lifting_surface_boxes": rng.choice([8, 12, 16]),
                "mach": [rng.choice([1.3, 1.1, 1.05])], "speed": {"from": 200, "to": 900, "count": 30}})
    docs.append(("flutter", "lifting surface %d boxes Mach %g" % (job["lifting_surface_boxes"], job["mach"][0]), job))

    for _ in range(2):
        job = example("lifting_surface")
        job["boxes"] = rng.choice([40, 80, 120])
        job["mach"] = rng.choice([1.2, 1.5, 2.0])
        job["reduced_frequencies"] = [0.1 * k for k in range(rng.choice([3, 10]))]
        docs.append(("lifting_surface", "%d boxes Mach %g" % (job["boxes"], job["mach"]), job))

    job = example("wind_ensemble")
    job["winds"]["generator"]["count"] = rng.choice([10, 20])
    job["flight_times_s"] = [70]
    docs.append(("wind_ensemble", "%d profiles" % job["winds"]["generator"]["count"], job))

    for _ in range(2):
        job = example("turbulence_response")
        job["frequency_hz"]["count"] = rng.choice([2000, 8000])
        job["flight_times_s"] = rng.sample([50, 70, 90], rng.choice([1, 2]))
        docs.append(("turbulence_response", "%d frequencies x %d bands" % (job["frequency_hz"]["count"], len(job["flight_times_s"])), job))

    for _ in range(2):
        job = example("trajectory_response")
        job["flight_time_s"] = {"from": 40, "to": rng.choice([60, 75, 85])}
        job["output_dt_s"] = rng.choice([0.01, 0.05])
        job["compare_frozen"] = rng.choice([False, True])
        docs.append(("trajectory_response", "40-%g s, output every %g s%s" % (
            job["flight_time_s"]["to"], job["output_dt_s"], ", frozen too" if job["compare_frozen"] else ""), job))

    job = example("wind_ensemble_trajectory")
    job["winds"]["generator"]["count"] = rng.choice([10, 20])
    job["flight_time_s"]["to"] = rng.choice([70, 80])
    docs.append(("wind_ensemble", "trajectory, %d profiles, to %g s" % (job["winds"]["generator"]["count"], job["flight_time_s"]["to"]), job))
    return docs


@test()
def every_kinds_estimate_bounds_its_measured_cpu_memory_and_result(workdir):
    if not os.path.exists(cli_binary()):
        raise SkipTest("no CLI at %s" % cli_binary())
    if os.environ.get("AERORESP_SANITIZED") == "1":
        raise SkipTest("under the sanitizers CPU and RSS are ASan's, not the job's")
    rng = random.Random(int(os.environ.get("AERORESP_CALIBRATION_SEED", "27")))
    tmp = tempfile.mkdtemp(dir=workdir)

    def write(name, job):
        path = os.path.join(tmp, name + ".json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(job, f)
        return path

    # The CLI's own start, on a job of no size.
    trivial = write("trivial", {"kind": "flutter", "model": {"typical_section": {"a": -0.4, "x_alpha": 0.2, "r_alpha": 0.5,
                                                                                 "mu": 10, "sigma": 0.5}},
                                 "speed": {"from": 1, "to": 2, "count": 2}})
    base = [measured_run(trivial, os.path.join(tmp, "trivial.out")) for _ in range(3)]
    base_cpu, base_rss = min(b[0] for b in base), max(b[1] for b in base)
    # The calibration job: seconds per estimated unit on this machine, now. The flutter example at
    # 10 Mach numbers x 2000 speeds, whose constant was fitted on the reference machine (0.8 s).
    cal_job = example("flutter")
    cal_job["mach"] = [0.0] * 10
    cal_job["speed"]["count"] = 2000
    calibration = write("calibration", cal_job)
    cal_est = estimate(calibration)["work"]
    cal_cpu = min(measured_run(calibration, os.path.join(tmp, "cal.out"))[0] for _ in range(2)) - base_cpu
    expect(cal_cpu > 0.05, "the calibration job ran %.3f s: too short to calibrate" % cal_cpu)
    seconds_per_unit = cal_cpu / cal_est

    rows, failures = [], []
    for i, (kind, label, job) in enumerate(documents(rng)):
        path = write("doc%02d" % i, job)
        e = estimate(path)
        cpu, rss, result = measured_run(path, os.path.join(tmp, "doc%02d.out" % i))
        f_cpu, f_mem, f_res = FACTORS[kind]
        cpu_bound = f_cpu * e["work"] * seconds_per_unit + CPU_SLACK_S
        mem_bound = f_mem * e["memory_bytes"] + base_rss + RSS_SLACK_BYTES
        res_bound = f_res * e["result_bytes"]
        rows.append("%-20s %-36s cpu %7.3f s / %7.3f  rss %6.1f / %6.1f MB  result %9d / %9.0f" %
                    (kind, label, cpu, cpu_bound, rss / 1e6, mem_bound / 1e6, result, res_bound))
        if cpu - base_cpu > cpu_bound:
            failures.append("%s (%s): CPU %.3f s beyond %.3f s (estimate %.3g units)" % (kind, label, cpu - base_cpu, cpu_bound, e["work"]))
        if rss > mem_bound:
            failures.append("%s (%s): peak RSS %.1f MB beyond %.1f MB (estimate %.1f MB)" % (kind, label, rss / 1e6, mem_bound / 1e6, e["memory_bytes"] / 1e6))
        if result > res_bound:
            failures.append("%s (%s): result %d bytes beyond %.0f (estimate %.0f)" % (kind, label, result, res_bound, e["result_bytes"]))
    print("\n".join(rows))
    print("calibration: %.3g s per unit (%.3f s for %.3g units)" % (seconds_per_unit, cal_cpu, cal_est))
    expect(not failures, "estimates exceeded:\n" + "\n".join(failures))
    kinds = {kind for kind, _, _ in documents(random.Random(0))}
    registry = set(subprocess.run([cli_binary(), "kinds"], check=True, capture_output=True, text=True).stdout.split())
    expect(kinds == set(FACTORS) == registry,
           "every kind of the registry is calibrated: drawn %s, factors %s, registry %s" %
           (sorted(kinds), sorted(FACTORS), sorted(registry)))
