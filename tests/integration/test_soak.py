"""A soak at a fixed request rate with zero errors and flat memory.

The full run (--all) soaks for 2 minutes; the default run for 10 s. Requests are a fixed mix
(status polls, results, lists, health, and job submissions that the workers run) issued on a
fixed schedule by a few client threads with keep-alive connections. RSS is read from
/proc/PID/status once a second; after a warm-up the mean of the last quarter of the samples may
exceed the mean of the first quarter by at most 10 % or 8 MiB, whichever is larger. The cache's
entries held in memory (bounded, `aeroresp_cache_memory_bytes` of /metrics, read with each
sample) are growth by design, not a leak: each sample counts the RSS without them.
"""

import http.client
import json
import os
import threading
import time
from collections import Counter

from harness import Server, expect, quick_job, test

RATE_PER_S = 50
CLIENT_THREADS = 4


def soak(workdir, seconds, warmup_s):
    server = Server(workdir, workers=2).start()
    try:
        seed = server.submit(quick_job(), wait=30).json()["id"]
        errors = []
        statuses = Counter()
        latencies = []
        submitted = []
        lock = threading.Lock()
        start = time.monotonic() + 0.2
        total = int(RATE_PER_S * (warmup_s + seconds))

        def request(conn, i):
            kind = i % 20
            if kind == 0:
                body = quick_job(30 + 10 * ((i // 20) % 8))
                body["duration_s"] = 1 + (i % 1000) * 0.001  # distinct jobs
                conn.request("POST", "/v1/jobs", json.dumps(body), {"Content-Type": "application/json"})
            elif kind == 1:
                conn.request("GET", "/v1/health")
            elif kind == 2:
                conn.request("GET", "/v1/jobs?limit=20")
            elif kind == 3:
                conn.request("GET", "/v1/jobs/%s/result" % seed)
            else:
                with lock:
                    target = submitted[-1] if submitted else seed
                conn.request("GET", "/v1/jobs/" + target)
            resp = conn.getresponse()
            data = resp.read()
            if kind == 0 and resp.status == 202:
                with lock:
                    submitted.append(json.loads(data)["id"])
            return resp.status

        def client(k):
            conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
            for i in range(k, total, CLIENT_THREADS):
                due = start + i / RATE_PER_S
                delay = due - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                t0 = time.monotonic()
                try:
                    status = request(conn, i)
                except (OSError, http.client.HTTPException) as e:
                    conn.close()
                    with lock:
                        errors.append("request %d: %r" % (i, e))
                    continue
                with lock:
                    statuses[status] += 1
                    latencies.append(time.monotonic() - t0)
            conn.close()

        threads = [threading.Thread(target=client, args=(k,)) for k in range(CLIENT_THREADS)]
        for t in threads:
            t.start()
        rss = []
        metrics_conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
        while any(t.is_alive() for t in threads):
            now = time.monotonic()
            if now - start >= warmup_s:
                held_kb = server.metric("aeroresp_cache_memory_bytes", metrics_conn) / 1024
                rss.append(server.rss_kb() - held_kb)
            time.sleep(1.0)
        for t in threads:
            t.join()
        metrics_conn.close()
        elapsed = time.monotonic() - start

        expect(not errors, "%d transport errors, first: %s" % (len(errors), errors[:3]))
        bad = {s: n for s, n in statuses.items() if not 200 <= s < 300}
        expect(not bad, "non-2xx replies: %s" % bad)
        served = sum(statuses.values())
        expect(served == total, "%d of %d requests served" % (served, total))
        achieved = total / elapsed
        expect(achieved > 0.9 * RATE_PER_S, "only %.1f requests/s of %d" % (achieved, RATE_PER_S))
        quarter = max(1, len(rss) // 4)
        first, last = sum(rss[:quarter]) / quarter, sum(rss[-quarter:]) / quarter
        latencies.sort()
        p50 = latencies[len(latencies) // 2] * 1e3
        p99 = latencies[int(len(latencies) * 0.99)] * 1e3
        print("      %d requests at %.1f/s, %d jobs submitted, p50 %.1f ms, p99 %.1f ms, "
              "RSS without the cache's memory %.1f -> %.1f MiB (%d samples)" % (total, achieved, len(submitted), p50, p99,
                                                  first / 1024, last / 1024, len(rss)))
        expect(len(rss) >= 4, "too few RSS samples")
        if os.environ.get("AERORESP_SANITIZED"):
            # AddressSanitizer holds freed blocks in its quarantine (256 MiB by default, to catch
            # use after free), so RSS climbs by design; LeakSanitizer checks leaks at the
            # server's exit instead (the harness fails on its report). The flat-RSS check runs
            # against the Release server.
            print("      sanitized server: RSS not checked for flatness (ASan quarantine); leaks by LeakSanitizer at exit")
        else:
            expect(last - first <= max(0.10 * first, 8 * 1024),
                   "RSS grew from %.1f to %.1f MiB" % (first / 1024, last / 1024))
        # The submitted jobs all finish.
        finished = server.wait_all_finished(submitted, timeout=120)
        expect(all(j["status"] == "succeeded" for j in finished.values()), "a soak job did not succeed")
    finally:
        code = server.stop()
    expect(code == 0, "exit code %s" % code)


@test()
def soak_10_s_at_a_fixed_rate_zero_errors_flat_memory(workdir):
    soak(workdir, seconds=10, warmup_s=3)


@test(slow=True)
def soak_2_min_at_a_fixed_rate_zero_errors_flat_memory(workdir):
    soak(workdir, seconds=120, warmup_s=10)
