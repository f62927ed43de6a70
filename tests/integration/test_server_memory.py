"""The server process's own memory under load (docs/reliability.md, "Memory of the server
process"): a result of up to --max-result-mb is stored in pieces (under 16 MB above idle), served as
JSON within 200 MB above idle, as CSV under 16 MB above idle and as a figure under 0.4R (it is
parsed from the store in pieces, never held as text, its long arrays of numbers left in the store
until a table or a figure reads them, and the CSV is sent as it is written); a result whose bulk is
arrays of objects (flutter points, a gust sweep's rows) as CSV and as a figure under 16 MB above
idle, those arrays left in the store too and read one element at a time; and under the
hostile loads of the admission reproducers, 80 slow-header clients and 40 long polls at once,
/v1/health answers within 1 s while the server's RSS stays under 200 MB above idle.

RSS is the kernel's high-water mark of the server process (VmHWM), reset after the idle reading
(/proc/PID/clear_refs 5), so a peak between two samples is not missed. Workers are other
processes with limits of their own (--job-memory-mb) and are not counted here.
"""

import http.client
import json
import math
import threading
import time

import os

from harness import (HEADER_DEADLINE_S, LongPolls, Server, SkipTest, SlowHeaderClients, example, expect, health_time,
                     quick_job, server_for_slow_clients, test)

LIMIT_KB = 200 * 1024
# Under AddressSanitizer the server's RSS is mostly ASan's: its quarantine keeps up to 256 MB of
# freed memory, and its shadow grows with every allocation. The bounds are the Release server's.
SANITIZED = os.environ.get("AERORESP_SANITIZED") == "1"


def skip_under_sanitizers():
    if SANITIZED:
        raise SkipTest("under the sanitizers RSS is ASan's (quarantine and shadow), not the server's")
STORE_LIMIT_KB = 16 * 1024
# A CSV of a stored result, whatever its size (the document without its long arrays of numbers,
# the columns' read buffers, the table's write buffer).
EXPORT_LIMIT_KB = 16 * 1024
# A figure of a stored result: the series it draws, a fraction of the result.
FIGURE_FRACTION = 0.4


def status_kb(pid, field):
    with open("/proc/%d/status" % pid, encoding="ascii") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise RuntimeError("no %s for pid %d" % (field, pid))


def reset_peak(pid):
    """Resets VmHWM to the present RSS; False when the kernel does not allow it."""
    try:
        with open("/proc/%d/clear_refs" % pid, "w", encoding="ascii") as f:
            f.write("5")
        return True
    except OSError:
        return False


class PeakRss:
    """The server's RSS peak from now on: VmHWM after a reset, or (without clear_refs) sampled
    every 20 ms by a thread."""

    def __init__(self, pid):
        self.pid = pid
        self.idle_kb = status_kb(pid, "VmRSS")
        self.hwm = reset_peak(pid)
        self.sampled_kb = self.idle_kb
        self.stop = threading.Event()
        self.thread = None
        if not self.hwm:
            self.thread = threading.Thread(target=self._sample)
            self.thread.start()

    def _sample(self):
        while not self.stop.is_set():
            self.sampled_kb = max(self.sampled_kb, status_kb(self.pid, "VmRSS"))
            time.sleep(0.02)

    def above_idle_kb(self):
        if self.hwm:
            return status_kb(self.pid, "VmHWM") - self.idle_kb
        return self.sampled_kb - self.idle_kb

    def close(self):
        self.stop.set()
        if self.thread:
            self.thread.join()


def large_result_job(duration_s, output_dt_s):
    """An impulse response whose result grows as duration_s / output_dt_s: three representations,
    a long response sampled finely."""
    return {"kind": "impulse_response", "vehicle": "saturn-c5-like", "flight_time_s": 70,
            "aero": ["II", "PP", "PWLG"], "input": "impulse", "duration_s": duration_s, "output_dt_s": output_dt_s,
            "include_events": False}


def read_streamed(server, path, headers=None):
    """GETs path and reads the body in pieces; (status, bytes read)."""
    conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=300)
    try:
        conn.request("GET", path, headers=headers or {})
        r = conn.getresponse()
        total = 0
        while True:
            chunk = r.read(1 << 20)
            if not chunk:
                break
            total += len(chunk)
        return r.status, total
    finally:
        conn.close()


def warm_up(server):
    """One quick job, so that the worker and the store are warm before memory is measured."""
    r = server.submit(quick_job(), wait=30)
    expect(r.status == 200, "warm-up job: %r" % r)


@test()
def a_result_near_max_result_mb_is_stored_and_served_within_200_mb_of_idle(workdir):
    skip_under_sanitizers()
    server = Server(workdir, workers=1, extra_args=["--max-result-mb", "64", "--cache-mb", "0"]).start()
    try:
        warm_up(server)
        # About 50 MB of JSON (estimated at 62 MB, under the 64 MB limit): three representations
        # over 105 s at a 1 ms output step.
        # Stored on its own first: the worker's frame (and its cache entry's bytes) is spooled to a
        # temporary file and written into the store in 256 KiB pieces, so the server holds a few
        # pieces and SQLite's page cache (2 MB), whatever the result's size: asserted under a
        # fixed 16 MB (about 2R, 100 MB, when the frame was read whole and bound).
        store_peak = PeakRss(server.pid)
        try:
            r = server.submit(large_result_job(105, 0.001))
            expect(r.status == 202, "the large result: %r" % r)
            job_id = r.json()["id"]
            done = server.wait_all_finished([job_id], timeout=600)[job_id]
            expect(done["status"] == "succeeded", "the large result: %r" % done)
            store_grown = store_peak.above_idle_kb()
        finally:
            store_peak.close()
        peak = PeakRss(server.pid)
        try:
            status, size = read_streamed(server, "/v1/jobs/%s/result" % job_id)
            expect(status == 200, "GET of the result: %d" % status)
            expect(size > 32 << 20, "the result is only %d bytes" % size)
            # Served twice more at once: two streams read side by side.
            answers = []
            readers = [threading.Thread(target=lambda: answers.append(
                read_streamed(server, "/v1/jobs/%s/result" % job_id))) for _ in range(2)]
            for t in readers:
                t.start()
            for t in readers:
                t.join()
            expect(answers == [(200, size)] * 2, "concurrent reads: %r" % answers)
            grown = peak.above_idle_kb()
        finally:
            peak.close()
        print("      a %.1f MB result stored: the server's RSS peaked %.1f MB above idle (%.1f MB); served three"
              " times: %.1f MB above its reading before" % (size / 1e6, store_grown / 1024, store_peak.idle_kb / 1024,
                                                            grown / 1024))
        expect(store_grown < STORE_LIMIT_KB, "storing a %.0f MB result took the server %.0f MB above idle"
               % (size / 1e6, store_grown / 1024))
        expect(grown < LIMIT_KB, "the server grew %.0f MB above idle serving a %.0f MB result"
               % (grown / 1024, size / 1e6))
        # As CSV and as a figure the result is parsed from the store in pieces with its long arrays
        # of numbers left in the store (api/outputs/deferred_result.hpp): the server holds the
        # rest of the document, which for this result is a few kilobytes. A CSV's columns are read
        # from the store as its rows are written (through buffers of 2 MB in all) and sent as they
        # are written, so the CSV route's peak is a constant, whatever the result's size (4R, 200
        # MB, when the text, the document and the whole CSV were held at once; under R with the
        # whole document).
        csv_peak = PeakRss(server.pid)
        try:
            status, csv_size = read_streamed(server, "/v1/jobs/%s/result" % job_id, {"Accept": "text/csv"})
            csv_grown = csv_peak.above_idle_kb()
        finally:
            csv_peak.close()
        print("      the same result as %.1f MB of CSV: the server's RSS peaked %.1f MB above its reading before"
              % (csv_size / 1e6, csv_grown / 1024))
        expect(status == 200 and csv_size > 32 << 20, "GET of the CSV: %d, %d bytes" % (status, csv_size))
        expect(csv_grown < EXPORT_LIMIT_KB, "the CSV of a %.0f MB result took the server %.0f MB above idle"
               % (size / 1e6, csv_grown / 1024))
        r = server.request("GET", "/v1/jobs/%s/plots" % job_id)
        expect(r.status == 200 and r.json()["plots"], "the plot list: %r" % r)
        href = r.json()["plots"][0]["href"]
        plot_peak = PeakRss(server.pid)
        try:
            status, svg_size = read_streamed(server, href)
            plot_grown = plot_peak.above_idle_kb()
        finally:
            plot_peak.close()
        print("      its figure %s (%.1f MB of SVG): the server's RSS peaked %.1f MB above its reading before"
              % (href.rsplit("/", 1)[-1], svg_size / 1e6, plot_grown / 1024))
        expect(status == 200 and svg_size > 0, "GET of the figure: %d" % status)
        # A figure reads from the store only the arrays it draws: here one coordinate of three
        # representations against time, 4 of the result's 22 arrays (18 % of its text; the rest
        # of the document is a few kilobytes), each number a double held about three times over
        # (its series, the axes' layout, the pixel points before thinning): about R/5. Asserted
        # under FIGURE_FRACTION of R (1.5R with the whole document, measured 10-52 MB).
        expect(plot_grown * 1024 < FIGURE_FRACTION * size, "a figure of a %.0f MB result took the server %.0f MB"
               " above idle" % (size / 1e6, plot_grown / 1024))
        expect(server.request("GET", "/v1/health").status == 200, "health")
    finally:
        server.stop()


# A CSV or a figure of a stored result whose bulk is arrays of objects, whatever its size: the
# document without its long arrays (of numbers and of objects), one element read back at a time,
# the table's write buffer or the figure's series.
OBJECTS_LIMIT_KB = 16 * 1024


def many_points_flutter_job(machs):
    """A typical-section p-k flutter analysis at `machs` Mach numbers of 5000 speeds each: two
    branches of 5000 points (objects) per Mach number, about 1.2 MB of JSON per Mach number."""
    return {"kind": "flutter", "aerodynamics": "theodorsen", "method": "pk",
            "model": {"typical_section": {"a": -0.4, "x_alpha": 0.2, "r_alpha": 0.5, "mu": 10, "sigma": 0.5, "g": 0}},
            "mach": [round(0.02 * k, 2) for k in range(machs)], "speed": {"from": 0.5, "to": 4.0, "count": 5000}}


def many_rows_gust_sweep_job(count):
    """A single-mode gust sweep of `count` wavelengths: one row (an object) per wavelength."""
    return {"kind": "gust_sweep", "vehicle": "saturn-c5-like", "flight_time_s": 80, "mode": 1, "amplitude_mps": 5,
            "wavelength_m": {"from": 40, "to": 2000, "count": count}, "cycles": 3, "method": "single_mode",
            "aero": "PP", "max_lump_length_m": 0.012}


def peak_of_get(server, path, headers=None):
    """(status, bytes, the server's RSS peak above its reading before in KB) of a streamed GET."""
    peak = PeakRss(server.pid)
    try:
        status, size = read_streamed(server, path, headers)
        return status, size, peak.above_idle_kb()
    finally:
        peak.close()


@test()
def a_result_of_arrays_of_objects_is_served_as_csv_and_a_figure_under_16_mb(workdir):
    skip_under_sanitizers()
    server = Server(workdir, workers=1, extra_args=["--max-result-mb", "64", "--cache-mb", "0"]).start()
    try:
        warm_up(server)
        # 30 MB of flutter points (250,000 objects in 50 branches; computed in 2 s by the CLI here)
        # and 6 MB of gust sweep rows (20,000 objects; 29 s by the CLI on the loaded machine):
        # each waited for ten times as long.
        over = []  # every measurement is printed before any bound is asserted
        cases = [(many_points_flutter_job(25), 20, "/plots/flutter_boundary.svg", 24 << 20),
                 (many_rows_gust_sweep_job(20000), 300, "/plots/sweep_response.svg", 5 << 20)]
        for job, wait_s, figure, at_least in cases:
            r = server.submit(job)
            expect(r.status == 202, "the %s job: %r" % (job["kind"], r))
            job_id = r.json()["id"]
            done = server.wait_all_finished([job_id], timeout=10 * wait_s)[job_id]
            expect(done["status"] == "succeeded", "the %s job: %r" % (job["kind"], done))
            status, size = read_streamed(server, "/v1/jobs/%s/result" % job_id)
            expect(status == 200 and size > at_least, "the %s result: %d, %d bytes" % (job["kind"], status, size))
            # As CSV and as a figure the long arrays of objects stay in the store
            # (api/outputs/deferred_result.hpp): a table writes them one element at a time, a figure
            # keeps the numbers it draws; the document the server holds is a few kilobytes,
            # whatever the number of elements.
            status, csv_size, csv_grown = peak_of_get(server, "/v1/jobs/%s/result" % job_id, {"Accept": "text/csv"})
            print("      a %.1f MB %s result as %.1f MB of CSV: the server's RSS peaked %.1f MB above its reading"
                  " before" % (size / 1e6, job["kind"], csv_size / 1e6, csv_grown / 1024))
            expect(status == 200 and csv_size > 1 << 20, "GET of the CSV: %d, %d bytes" % (status, csv_size))
            if csv_grown >= OBJECTS_LIMIT_KB:
                over.append("the CSV of a %.1f MB %s result took the server %.1f MB above idle"
                            % (size / 1e6, job["kind"], csv_grown / 1024))
            status, svg_size, plot_grown = peak_of_get(server, "/v1/jobs/%s%s" % (job_id, figure))
            print("      its figure %s (%.2f MB of SVG): the server's RSS peaked %.1f MB above its reading before"
                  % (figure.rsplit("/", 1)[-1], svg_size / 1e6, plot_grown / 1024))
            expect(status == 200 and svg_size > 0, "GET of the figure: %d" % status)
            if plot_grown >= OBJECTS_LIMIT_KB:
                over.append("a figure of a %.1f MB %s result took the server %.1f MB above idle"
                            % (size / 1e6, job["kind"], plot_grown / 1024))
        expect(not over, "; ".join(over))
        expect(server.request("GET", "/v1/health").status == 200, "health")
    finally:
        server.stop()


def admission_reproducers():
    """The POSTs that did unbounded work at admission (test_estimates.py): each is refused at once
    or admitted after bounded work."""
    jobs = []
    sets = {}
    for r in range(4):
        alt = [1000.0 + 5.0 * k for k in range(20000)]
        vals = [10.0 * math.sin(k / 700.0) + (-1.0) ** k * (0.01 + 1e-6 * (k % 13)) for k in range(20000)]
        sets["R%d" % r] = {"eta1": {"altitude_m": alt, "values": vals}}
    jobs.append({"kind": "extremes", "sets": sets})
    wind = example("wind_response")
    wind["flight_times_s"] = [70]
    wind["wind"] = {"model": {"seed": 1, "from_m": 0, "to_m": 20000, "step_m": 1, "peak_mps": 60,
                              "peak_altitude_m": 12000, "components": 100000}}
    jobs.append(wind)
    shift = json.loads(json.dumps(wind))
    shift["wind"]["model"].update({"step_m": 25, "components": 300, "max_realization_shift_m": 7.5e9})
    jobs.append(shift)
    for lump in (2.5e-6, 4e-6, 1e-5):
        sweep = example("gust_sweep")
        sweep["max_lump_length_m"] = lump
        jobs.append(sweep)
    return jobs


@test()
def health_answers_within_1_s_and_rss_stays_within_200_mb_under_the_hostile_loads_at_once(workdir):
    skip_under_sanitizers()
    # One worker stuck on its job so that long polls really wait; the admission reproducers are
    # queued behind it (or refused), never run: only the server process's own work is measured.
    server = server_for_slow_clients(workdir, job_wall_s=300, extra_args=["--max-queue", "1000"])
    stop = threading.Event()
    slow, polls, threads, errors = None, None, [], []
    reproducers = admission_reproducers()
    bodies = [json.dumps(j).encode() for j in reproducers]
    peak = None
    try:
        time.sleep(0.5)
        peak = PeakRss(server.pid)

        def post_reproducers():
            # Each reproducer POSTed again and again until the end (at most 8 rounds, so that
            # the admitted ones do not fill the disk), one after another.
            for _ in range(8):
                if stop.is_set():
                    break
                for body in bodies:
                    if stop.is_set():
                        break
                    try:
                        conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=60)
                        conn.request("POST", "/v1/jobs", body=body, headers={"Content-Type": "application/json"})
                        resp = conn.getresponse()
                        resp.read()
                        conn.close()
                        if resp.status not in (202, 422, 429):
                            errors.append("reproducer POST: HTTP %d" % resp.status)
                    except OSError as e:
                        errors.append("reproducer POST: %s" % e)

        threads.append(threading.Thread(target=post_reproducers))

        slow = SlowHeaderClients(server.port, 80).start()
        polls = LongPolls(server, 40).start()
        for t in threads:
            t.start()

        # Once the header deadline has passed, health answers within 1 s, every time, while the
        # reproducers keep coming.
        time.sleep(HEADER_DEADLINE_S + 1.5)
        times = []
        for _ in range(10):
            times.append(health_time(server))
            time.sleep(0.3)
        grown = peak.above_idle_kb()
        print("      health beside the reproducers, 80 slow-header clients and 40 long polls: %s s; "
              "the server's RSS peaked %.1f MB above idle (%.1f MB)"
              % (", ".join("%.3f" % t for t in times), grown / 1024, peak.idle_kb / 1024))
        expect(max(times) < 1.0, "health took %.2f s" % max(times))
        expect(grown < LIMIT_KB, "the server grew %.0f MB above idle" % (grown / 1024))
        expect(not errors and not polls.errors, "requests failed under the load: %s" % (errors + polls.errors)[:5])
    finally:
        stop.set()
        for t in threads:
            t.join()
        if slow:
            slow.close()
        if peak:
            peak.close()
        server.stop()
