"""Process-level test harness: a real aeroresp-server on a loopback port, plain HTTP clients.

Standard library only. Every test gets its own temporary directory and starts its own
servers in it (each with a fresh SQLite file unless the test reuses one on purpose).
"""

import http.client
import json
import os
import random
import re
import shutil
import signal
import socket
import sqlite3
import subprocess
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "api", "examples")


# A server built with AddressSanitizer and UBSan (scripts/sanitize sets AERORESP_SANITIZED=1)
# computes 5-20x slower: bounds on the server's own CPU or latency are the Release server's,
# multiplied by this under the sanitizers.
SLOWDOWN = 10.0 if os.environ.get("AERORESP_SANITIZED") == "1" else 1.0


class SkipTest(Exception):
    """Raised by a test that cannot run here (the message says why)."""


def server_binary():
    explicit = os.environ.get("AERORESP_SERVER")
    if explicit:
        return explicit
    build = os.environ.get("AERORESP_BUILD_DIR", os.path.join(ROOT, "build"))
    return os.path.join(build, "server", "aeroresp-server")


def example(name):
    with open(os.path.join(EXAMPLES, name + ".json"), encoding="utf-8") as f:
        return json.load(f)


# Jobs of a known cost. impulse_response with rk4-paper costs about rk4_refinement x 4 ms per
# representation on this machine, so `slow_job(refinement)` tunes how long a worker is busy.
def quick_job(flight_time_s=70):
    return {"kind": "impulse_response", "vehicle": "saturn-c5-like", "flight_time_s": flight_time_s,
            "aero": ["PWLG"], "input": "impulse", "duration_s": 5, "output_dt_s": 0.05,
            "include_events": False}


def slow_job(refinement=10, flight_time_s=70):
    return {"kind": "impulse_response", "vehicle": "saturn-c5-like", "flight_time_s": flight_time_s,
            "aero": ["II", "PP", "PWLG"], "input": "impulse", "duration_s": 20,
            "integrator": "rk4-paper", "rk4_refinement": refinement, "output_dt_s": 0.05,
            "include_events": False}


class Response:
    def __init__(self, status, headers, body):
        self.status = status
        self.headers = headers
        self.body = body

    def json(self):
        return json.loads(self.body.decode("utf-8"))

    def __repr__(self):
        return "HTTP %d %s" % (self.status, self.body[:300])


STARTED = []  # every server a test started; the runner kills those still alive after it


def kill_leftovers():
    while STARTED:
        server = STARTED.pop()
        if server.alive():
            server.proc.kill()
            server.proc.wait()


class Server:
    """One aeroresp-server process. Its stderr goes to a log file in the test directory."""

    def __init__(self, workdir, db=None, workers=2, extra_args=(), name="server", preexec=None):
        self.workdir = workdir
        self.db = db or os.path.join(workdir, "jobs.db")
        self.workers = workers
        self.extra_args = list(extra_args)
        self.log_path = os.path.join(workdir, name + ".log")
        self.preexec = preexec
        self.proc = None
        self.port = None

    def start(self, timeout=15.0, expect_failure=False):
        binary = server_binary()
        if not os.path.exists(binary):
            raise RuntimeError("no server binary at %s (build first, or set AERORESP_BUILD_DIR)" % binary)
        args = [binary, "--port", "0", "--host", "127.0.0.1", "--db", self.db,
                "--workers", str(self.workers)] + self.extra_args
        self.log_file = open(self.log_path, "ab")
        self.log_offset = self.log_file.tell()
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=self.log_file,
                                     stderr=self.log_file, preexec_fn=self.preexec)
        STARTED.append(self)
        deadline = time.monotonic() + timeout
        pattern = re.compile(rb"listening on http://[^:]+:(\d+)")
        while time.monotonic() < deadline:
            match = pattern.search(self.log_since_start())
            if match:
                self.port = int(match.group(1))
                return self
            if self.proc.poll() is not None:
                if expect_failure:
                    return self
                raise RuntimeError("server exited with %d before listening:\n%s"
                                   % (self.proc.returncode, self.log_since_start().decode(errors="replace")))
            time.sleep(0.02)
        raise RuntimeError("server did not listen within %.0f s:\n%s" % (timeout, self.log_since_start().decode()))

    def log_since_start(self):
        with open(self.log_path, "rb") as f:
            f.seek(self.log_offset)
            return f.read()

    @property
    def pid(self):
        return self.proc.pid

    def alive(self):
        return self.proc is not None and self.proc.poll() is None

    def stop(self, timeout=30.0):
        """SIGTERM and wait; the exit code (the server should exit 0)."""
        if self.proc is None:
            return None
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
                raise AssertionError("server did not stop within %.0f s of SIGTERM" % timeout)
        self.log_file.close()
        self.check_sanitizers()
        return self.proc.returncode

    def check_sanitizers(self):
        """A sanitized build (scripts/sanitize) writes its reports to the server's stderr."""
        log = self.log_since_start()
        for marker in (b"ERROR: AddressSanitizer", b"ERROR: LeakSanitizer", b"runtime error:"):
            if marker in log:
                at = log.index(marker)
                raise AssertionError("sanitizer report in %s:\n%s" % (self.log_path, log[at:at + 3000].decode(errors="replace")))

    def kill9(self):
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait()
        self.log_file.close()

    def rss_kb(self):
        with open("/proc/%d/status" % self.pid, encoding="ascii") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        raise RuntimeError("no VmRSS for pid %d" % self.pid)

    def metric(self, name, conn=None):
        """One gauge or counter of /metrics, whatever its labels (0 when the server does not
        report it). `conn`: a kept-alive connection to ask on (a new one each time would be
        served by another HTTP thread, whose first request grows the server's RSS)."""
        if conn is None:
            text = self.request("GET", "/metrics").body.decode()
        else:
            conn.request("GET", "/metrics")
            text = conn.getresponse().read().decode()
        for line in text.splitlines():
            if line == name or line.startswith(name + " ") or line.startswith(name + "{"):
                return float(line.rsplit(None, 1)[1])
        return 0.0

    def thread_count(self):
        return len(os.listdir("/proc/%d/task" % self.pid))

    # HTTP -------------------------------------------------------------------------------
    def request(self, method, path, body=None, headers=None, timeout=60.0):
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        try:
            data = None
            all_headers = dict(headers or {})
            if body is not None:
                data = body if isinstance(body, bytes) else json.dumps(body).encode("utf-8")
                all_headers.setdefault("Content-Type", "application/json")
            conn.request(method, path, body=data, headers=all_headers)
            resp = conn.getresponse()
            return Response(resp.status, dict(resp.getheaders()), resp.read())
        finally:
            conn.close()

    def submit(self, job, key=None, wait=None, timeout=60.0):
        path = "/v1/jobs" + ("?wait=%g" % wait if wait is not None else "")
        headers = {"Idempotency-Key": key} if key else None
        return self.request("POST", path, job, headers, timeout=timeout)

    def job(self, job_id):
        r = self.request("GET", "/v1/jobs/" + job_id)
        assert r.status == 200, r
        return r.json()

    def list_jobs(self, status=None, limit=1000):
        path = "/v1/jobs?limit=%d" % limit + ("&status=" + status if status else "")
        r = self.request("GET", path)
        assert r.status == 200, r
        return r.json()["jobs"]

    def wait_all_finished(self, ids, timeout):
        """Polls until every id is succeeded/failed/cancelled; returns {id: job}."""
        deadline = time.monotonic() + timeout
        pending = set(ids)
        seen = {}
        while pending:
            for job in self.list_jobs():
                if job["id"] in pending and job["status"] in ("succeeded", "failed", "cancelled"):
                    seen[job["id"]] = job
                    pending.discard(job["id"])
            if not pending:
                break
            if time.monotonic() > deadline:
                raise AssertionError("%d of %d jobs unfinished after %.0f s" % (len(pending), len(ids), timeout))
            time.sleep(0.1)
        return seen


def db_rows(db_path, sql, args=()):
    """Reads the job database directly (WAL allows a reader beside the server)."""
    conn = sqlite3.connect("file:%s?mode=ro" % db_path, uri=True, timeout=10)
    try:
        return conn.execute(sql, args).fetchall()
    finally:
        conn.close()


def integrity_check(db_path):
    conn = sqlite3.connect(db_path, timeout=10)
    try:
        return [row[0] for row in conn.execute("PRAGMA integrity_check").fetchall()]
    finally:
        conn.close()


def raw_connect(port, timeout=10.0):
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return s


def expect(condition, message):
    if not condition:
        raise AssertionError(message)


# HTTP threads under load (test_request_limits.py, test_server_memory.py) ---------------------
# A worker stuck on one job (a test fault) so that the jobs queued behind it, and long polls on
# them, really wait: the server's extra arguments, then the job it spins on (submit it first).
SPIN_DURATION_S = 4.2


def spinning_worker_args(job_wall_s):
    spin = {"match": {"duration_s": SPIN_DURATION_S}, "action": "spin"}
    return ["--test-worker-faults", json.dumps([spin]), "--job-wall-s", str(job_wall_s), "--worker-silence-s", "0",
            "--grace-s", "1"]


def spinning_job():
    return dict(quick_job(), duration_s=SPIN_DURATION_S)


# The header deadline of the servers the slow-header tests start.
HEADER_DEADLINE_S = 2.0


def server_for_slow_clients(workdir, job_wall_s, extra_args=()):
    """A server with one worker spinning on its job (submitted here, so that long polls on the
    jobs behind it really wait), the default 64 HTTP threads, --header-deadline-s
    HEADER_DEADLINE_S and --max-waits 16; started."""
    server = Server(workdir, workers=1, extra_args=[
        "--header-deadline-s", str(HEADER_DEADLINE_S), "--max-waits", "16"] + list(extra_args)
        + spinning_worker_args(job_wall_s)).start()
    try:
        r = server.submit(spinning_job())
        expect(r.status == 202, "the spinning job: %r" % r)
    except BaseException:
        server.stop()
        raise
    return server


class LongPolls:
    """`count` POSTs with ?wait=60 at once, of jobs queued behind the spinning one, each on a
    thread from start() on: answers holds (seconds, status) per answered POST, errors what failed."""

    def __init__(self, server, count):
        self.answers, self.errors = [], []
        self.lock = threading.Lock()

        def poll(i):
            start = time.monotonic()
            try:
                r = server.submit(quick_job(30 + 10 * (i % 8)), wait=60, timeout=90)
            except OSError as e:
                with self.lock:
                    self.errors.append("long poll: %s" % e)
                return
            with self.lock:
                self.answers.append((time.monotonic() - start, r.status))

        self.threads = [threading.Thread(target=poll, args=(i,)) for i in range(count)]

    def start(self):
        for t in self.threads:
            t.start()
        return self

    def answered(self):
        with self.lock:
            return list(self.answers)


def health_time(server):
    """Seconds a GET /v1/health takes on a new connection; it must answer 200."""
    start = time.monotonic()
    conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
    try:
        conn.request("GET", "/v1/health")
        r = conn.getresponse()
        r.read()
        expect(r.status == 200, "health: HTTP %d" % r.status)
    finally:
        conn.close()
    return time.monotonic() - start


class SlowHeaderClients:
    """`count` connections that each send the start of a request head, then one header byte every
    0.5 s (each read within the server's read timeout, so only a total deadline ends them), from
    start() until close()."""

    def __init__(self, port, count):
        self.sockets = []
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._trickle)
        try:
            for _ in range(count):
                s = raw_connect(port, timeout=30)
                self.sockets.append(s)
                s.sendall(b"GET /v1/health HTTP/1.1\r\nHost: x\r\n")
        except OSError:
            self.close()
            raise

    def _trickle(self):
        while not self.stop.is_set():
            for s in self.sockets:
                try:
                    s.sendall(b"X")
                except OSError:
                    pass
            time.sleep(0.5)

    def start(self):
        self.thread.start()
        return self

    def closed_by_server(self):
        """How many of the connections the server has closed (read to their end within 0.2 s)."""
        closed = 0
        for s in self.sockets:
            s.settimeout(0.2)
            try:
                data = s.recv(65536)
                while data:
                    data = s.recv(65536)
                closed += 1
            except (OSError, TimeoutError):
                pass
        return closed

    def close(self):
        self.stop.set()
        if self.thread.is_alive():
            self.thread.join()
        for s in self.sockets:
            try:
                s.close()
            except OSError:
                pass


# PostgreSQL (several nodes, one store) -------------------------------------------------------
class PgCluster:
    """The throwaway cluster of scripts/pg-test-cluster: the one scripts/test started
    (AERORESP_TEST_PG_URL and AERORESP_TEST_PG_DIR), or one this run starts in a temporary
    directory and stops at its end. Each test takes a database of its own (database())."""

    def __init__(self):
        self.script = os.path.join(ROOT, "scripts", "pg-test-cluster")
        self.url = os.environ.get("AERORESP_TEST_PG_URL")
        self.dir = os.environ.get("AERORESP_TEST_PG_DIR")
        self.owned = False
        if not self.url:
            if subprocess.run([self.script, "available"]).returncode != 0:
                raise SkipTest("PostgreSQL is not installed (scripts/install-deps --postgres)")
            self.dir = tempfile.mkdtemp(prefix="aeroresp-it-pg-")
            self.url = subprocess.run([self.script, "start", self.dir], check=True, capture_output=True,
                                      text=True).stdout.strip()
            self.owned = True

    def sql(self, query, url=None):
        """Rows of a query (psql, tab-separated, no headers)."""
        out = subprocess.run(["psql", "-X", "-q", "-At", "-F", "\t", "-v", "ON_ERROR_STOP=1", "-d", url or self.url,
                              "-c", query], check=True, capture_output=True, text=True).stdout
        return [line.split("\t") for line in out.splitlines() if line]

    def database(self):
        """A fresh database; its URL."""
        name = "it_%08x" % random.getrandbits(32)
        self.sql("CREATE DATABASE %s" % name)
        return self.url[:self.url.rfind("/")] + "/" + name

    def restart(self):
        if not self.dir:
            raise SkipTest("the cluster was started elsewhere without AERORESP_TEST_PG_DIR: cannot restart it")
        subprocess.run([self.script, "restart", self.dir], check=True)

    def stop(self):
        if self.owned:
            subprocess.run([self.script, "stop", self.dir])
            shutil.rmtree(self.dir, ignore_errors=True)
            self.owned = False


PG = []


def pg_cluster():
    if not PG:
        PG.append(PgCluster())
    return PG[0]


def stop_pg_cluster():
    while PG:
        PG.pop().stop()


# Test registry ---------------------------------------------------------------------------
TESTS = []


def test(slow=False):
    """Registers a test function f(workdir). slow=True: only in the full run (--all)."""
    def register(fn):
        TESTS.append((fn, slow))
        return fn
    return register
