"""HTTP threads are kept for requests: a request head has a total deadline (a client trickling
one header byte at a time cannot hold a thread past it), and long polls (POST ?wait=) are capped
(--max-waits; beyond it a POST answers at once, as wait=0 would). docs/reliability.md lists the
limits.
"""

import json
import socket
import time

from harness import (HEADER_DEADLINE_S, SLOWDOWN, LongPolls, Server, SlowHeaderClients, expect, health_time,
                     quick_job, raw_connect, server_for_slow_clients, test)


@test()
def slow_header_clients_and_long_polls_leave_threads_for_health(workdir):
    # 64 HTTP threads (the default); a worker stuck on its job so that long polls really wait.
    server = server_for_slow_clients(workdir, job_wall_s=120)
    slow = None
    try:
        # 80 clients that send a header byte every 0.5 s (each read within the 5 s read timeout).
        slow = SlowHeaderClients(server.port, 80).start()

        # 40 long polls on jobs queued behind the spinning one.
        opened = time.monotonic()
        polls = LongPolls(server, 40).start()

        # Once the header deadline has passed (with a second's margin for the closes), health
        # answers within 1 s, every time.
        time.sleep(HEADER_DEADLINE_S + 1.5)
        times = [health_time(server) for _ in range(5)]
        print("      health beside 80 slow-header clients and 40 long polls: %s s"
              % ", ".join("%.3f" % t for t in times))
        expect(max(times) < 1.0 * SLOWDOWN, "health took %.2f s" % max(times))

        # Beyond the cap the POSTs answered at once (202, the job as it is); at most 16 still wait.
        time.sleep(1.0)
        quick = [a for a in polls.answered() if a[0] < 10]
        expect(len(quick) >= 24, "only %d of 40 long polls answered at once beyond --max-waits 16" % len(quick))
        expect(all(status == 202 for _, status in quick), "answers beyond the cap: %r" % quick)
        expect(time.monotonic() - opened < 30, "the test took too long to be meaningful")

        # The slow clients were cut off: their connections are closed by the server.
        closed = slow.closed_by_server()
        expect(closed == len(slow.sockets), "%d of %d slow-header connections still open past the deadline"
               % (len(slow.sockets) - closed, len(slow.sockets)))
    finally:
        if slow:
            slow.close()
        server.stop()


@test()
def a_header_trickled_one_byte_at_a_time_is_cut_off_at_the_deadline(workdir):
    server = Server(workdir, workers=0, extra_args=["--header-deadline-s", "1.5"]).start()
    try:
        s = raw_connect(server.port, timeout=10)
        start = time.monotonic()
        s.sendall(b"GET /v1/health HTTP/1.1\r\n")
        reply = b""
        s.settimeout(0.5)
        while time.monotonic() - start < 8:
            try:
                s.sendall(b"X-A: b\r\n"[:1])
            except OSError:
                break
            try:
                chunk = s.recv(65536)
                if not chunk:
                    break
                reply += chunk
            except (TimeoutError, OSError):
                pass
        took = time.monotonic() - start
        s.close()
        print("      cut off after %.2f s: %r" % (took, reply[:40]))
        expect(took < 1.5 + 2.0, "the trickling client kept its connection %.1f s" % took)
        expect(reply == b"" or reply.startswith(b"HTTP/1.1 400"), "reply to the late head: %r" % reply[:200])
        expect(server.request("GET", "/v1/health", timeout=5).status == 200, "health after the cut-off")
    finally:
        server.stop()


@test()
def a_body_trickled_past_its_deadline_ends_the_connection_and_queues_nothing(workdir):
    server = Server(workdir, workers=0, extra_args=["--body-deadline-s", "1.5"]).start()
    try:
        body = json.dumps(quick_job()).encode()
        s = raw_connect(server.port, timeout=10)
        s.sendall(("POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                   "Content-Length: %d\r\n\r\n" % len(body)).encode())
        start = time.monotonic()
        closed_after = None
        s.settimeout(0.2)
        for byte in body:  # 0.2 s a byte: the whole body would take about a minute
            try:
                s.sendall(bytes([byte]))
                if s.recv(65536) == b"":
                    closed_after = time.monotonic() - start
                    break
            except (TimeoutError, socket.timeout):
                continue
            except OSError:
                closed_after = time.monotonic() - start
                break
            if time.monotonic() - start > 10:
                break
        s.close()
        print("      connection ended %.2f s into the body" % (closed_after or -1))
        expect(closed_after is not None and closed_after < 1.5 + 2.0, "the trickled body held its connection: %r" % closed_after)
        expect(server.list_jobs() == [], "a job was queued from a body cut off at its deadline")
    finally:
        server.stop()
