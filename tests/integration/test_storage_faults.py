"""A full disk or a read-only database directory gives clear errors and leaves the
database intact (PRAGMA integrity_check).

Both use a small tmpfs mounted for the test (root only); without mount rights they are skipped
with a message saying so.
"""

import contextlib
import os
import random
import sqlite3
import subprocess
import time

from harness import Server, SkipTest, db_rows, expect, integrity_check, pg_cluster, quick_job, slow_job, test


@contextlib.contextmanager
def tmpfs(path, size):
    os.makedirs(path, exist_ok=True)
    if os.geteuid() != 0:
        raise SkipTest("mounting a tmpfs needs root (running as uid %d)" % os.geteuid())
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%s,mode=0755" % size, "tmpfs", path],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SkipTest("cannot mount a tmpfs here: %s" % r.stderr.strip())
    try:
        yield path
    finally:
        for _ in range(50):
            if subprocess.run(["umount", path], capture_output=True).returncode == 0:
                break
            time.sleep(0.1)


def remount(path, mode):
    r = subprocess.run(["mount", "-o", "remount,%s" % mode, path], capture_output=True, text=True)
    expect(r.returncode == 0, "remount %s %s: %s" % (mode, path, r.stderr))


def is_problem(response):
    return response.headers.get("Content-Type", "").startswith("application/problem+json")


@test()
def a_new_database_in_a_read_only_directory_is_refused_with_a_clear_error(workdir):
    with tmpfs(os.path.join(workdir, "ro"), "1m") as directory:
        remount(directory, "ro")
        db = os.path.join(directory, "jobs.db")
        server = Server(workdir, db=db, workers=1).start(expect_failure=True)
        code = server.proc.wait(15)
        log = server.log_since_start().decode(errors="replace")
        server.log_file.close()
        expect(code != 0, "server started on a read-only directory (exit %s)" % code)
        expect(db in log, "the error does not name the database file:\n%s" % log)
        expect("read-only" in log.lower() or "readonly" in log.lower() or "unable to open" in log.lower(),
               "the error does not say why:\n%s" % log)


@test()
def an_existing_database_in_a_directory_made_read_only_stays_intact(workdir):
    with tmpfs(os.path.join(workdir, "db"), "8m") as directory:
        db = os.path.join(directory, "jobs.db")
        server = Server(workdir, db=db, workers=1).start()
        ids = [server.submit(quick_job(30 + 10 * i), wait=30).json()["id"] for i in range(3)]
        expect(server.stop() == 0, "first run did not stop cleanly")
        before = db_rows(db, "SELECT id, status, result FROM jobs ORDER BY seq")
        remount(directory, "ro")
        server = Server(workdir, db=db, workers=1, name="readonly").start(expect_failure=True)
        print("      read-only start: %s" % ("serving" if server.alive() else "refused"))
        if server.alive():
            # Serving reads from a read-only store is acceptable; a submit must fail clearly.
            r = server.submit(quick_job())
            expect(r.status >= 500 and is_problem(r), "submit on a read-only store: %r" % r)
            detail = r.json().get("detail", "").lower()
            expect("read" in detail, "the problem does not say the store is read-only: %s" % detail)
            expect(server.request("GET", "/v1/jobs/" + ids[0]).status == 200, "reads failed")
            server.stop()
        else:
            log = server.log_since_start().decode(errors="replace")
            server.log_file.close()
            expect(db in log, "the refusal does not name the database:\n%s" % log)
        remount(directory, "rw")
        expect(integrity_check(db) == ["ok"], "integrity_check after the read-only start")
        expect(db_rows(db, "SELECT id, status, result FROM jobs ORDER BY seq") == before, "the jobs changed")


@test()
def a_full_disk_gives_clear_errors_and_an_intact_database(workdir):
    with tmpfs(os.path.join(workdir, "small"), "1m") as directory:
        db = os.path.join(directory, "jobs.db")
        server = Server(workdir, db=db, workers=1).start()
        try:
            accepted, refused = [], []
            # Results of ~100 kB each fill 1 MiB within a few jobs; submits fail once it is full.
            for i in range(40):
                r = server.submit(slow_job(refinement=1, flight_time_s=30 + 10 * (i % 8)), wait=5)
                if r.status in (200, 202):
                    accepted.append(r.json())
                else:
                    refused.append(r)
                if len(refused) >= 3:
                    break
            expect(refused, "the 1 MiB disk never filled (%d jobs accepted)" % len(accepted))
            for r in refused:
                # SQLITE_FULL is mapped to 507 Insufficient Storage (server/http/http_problem.cpp).
                expect(r.status == 507 and is_problem(r), "refusal on a full disk: %r" % r)
                detail = r.json().get("detail", "").lower()
                expect("full" in detail or "space" in detail, "the problem does not say the disk is full: %s" % detail)
            health = server.request("GET", "/v1/health")
            expect(health.status in (200, 503), "health on a full disk: %r" % health)
            for job in accepted:
                r = server.request("GET", "/v1/jobs/" + job["id"])
                expect(r.status == 200, "an accepted job became unreadable: %r" % r)
            expect(server.alive(), "the server died on a full disk")
        finally:
            code = server.stop()
        expect(code == 0, "exit code %s after a full disk" % code)
        expect(integrity_check(db) == ["ok"], "integrity_check after the full disk")
        stored = set(row[0] for row in db_rows(db, "SELECT id FROM jobs"))
        expect(set(j["id"] for j in accepted) <= stored, "an accepted job is missing from the database")


# Storage faults told truthfully ---------------------------------------------------------------

def fill(directory):
    """Writes a file that takes every free byte of the filesystem; its path."""
    path = os.path.join(directory, "filler")
    fd = os.open(path, os.O_WRONLY | os.O_CREAT, 0o644)
    try:
        for size in (65536, 4096, 1):
            block = b"\0" * size
            try:
                while os.write(fd, block) > 0:
                    pass
            except OSError:
                pass
    finally:
        os.close(fd)
    return path


def wait_until(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


def reasons(server):
    health = server.request("GET", "/v1/health").json()
    return health, {r["reason"]: r["detail"] for r in health.get("reasons", [])}


def fill_the_disk_under_a_running_job(server, directory):
    """A long job and three short ones; once the long one runs, the filesystem of `directory` is
    filled. Its result cannot be written: it waits (back in the queue when even that write fits,
    else with its result held by the worker) saying why, and health says so; a submission
    meanwhile answers 507 storage-full (or is accepted if its row still fits).
    Returns (the long job's id, every other job's id, the filler's path, health's reasons)."""
    first = server.submit(slow_job(refinement=100)).json()["id"]
    others = [server.submit(slow_job(refinement=1, flight_time_s=30 + 10 * i)).json()["id"] for i in range(3)]
    wait_until(lambda: server.job(first)["status"] == "running", 30, "the first job to run")
    filler = fill(directory)
    job = wait_until(lambda: (lambda j: j if j.get("waiting") else None)(server.job(first)), 60,
                     "the job to wait for space")
    expect(job["waiting"]["reason"] == "storage-full", "waiting: %r" % job["waiting"])
    expect(job["status"] in ("queued", "running"), "a job waiting for space is %s" % job["status"])
    health, why = reasons(server)
    expect(health["status"] == "degraded" and "storage-full" in why, "health on a full disk: %r" % health)
    print("      %s, waiting: %s; health: %s" % (job["status"], job["waiting"]["detail"], why["storage-full"]))
    r = server.submit(slow_job(refinement=1, flight_time_s=100))
    expect(r.status in (202, 507), "submit on a full disk: %r" % r)
    if r.status == 507:
        expect(is_problem(r) and r.json()["type"].endswith("/storage-full"), "the 507: %r" % r.json())
    else:
        others.append(r.json()["id"])
    return first, others, filler, why


def free_the_disk_and_expect_every_job_to_succeed(server, filler, first, others):
    os.unlink(filler)
    done = server.wait_all_finished([first] + others, timeout=120)
    bad = {i: j for i, j in done.items() if j["status"] != "succeeded"}
    expect(not bad, "jobs did not succeed once there was space: %r" % bad)
    r = server.request("GET", "/v1/jobs/%s/result" % first)
    expect(r.status == 200 and r.json()["kind"] == "impulse_response", "the result: %r" % r)
    health, why = reasons(server)
    expect(health["status"] == "ok", "health once there is space: %r" % health)


@test()
def a_result_that_meets_a_full_disk_waits_in_the_queue_and_runs_once_there_is_space(workdir):
    with tmpfs(os.path.join(workdir, "small"), "6m") as directory:
        db = os.path.join(directory, "jobs.db")
        # --max-attempts 1: a full disk that cost an attempt would fail the job as poison.
        server = Server(workdir, db=db, workers=1, extra_args=["--max-attempts", "1", "--cache-mb", "0", "--grace-s", "2"]).start()
        try:
            first, others, filler, _ = fill_the_disk_under_a_running_job(server, directory)
            time.sleep(2)
            job = server.job(first)
            expect(job["status"] in ("queued", "running") and job.get("waiting"), "the job did not wait: %r" % job)
            free_the_disk_and_expect_every_job_to_succeed(server, filler, first, others)
            rows = db_rows(db, "SELECT attempts, spared_attempts FROM jobs WHERE id = ?", (first,))
            expect(rows[0][0] - rows[0][1] == 1, "counted attempts of the job: %r" % (rows,))
        finally:
            code = server.stop()
        expect(code == 0, "exit code %s" % code)
        expect(integrity_check(db) == ["ok"], "integrity_check after the full disk")


def expect_refused_writes(server, what):
    r = server.submit(quick_job())
    expect(r.status == 503 and is_problem(r), "a submit after the %s: %r" % (what, r))
    expect(r.json()["type"].endswith("/store-replaced"), "problem after the %s: %r" % (what, r.json()))
    health, why = reasons(server)
    expect(health["status"] == "degraded" and "store-replaced" in why, "health after the %s: %r" % (what, health))
    print("      %s: %s" % (what, why["store-replaced"]))


@test()
def a_database_file_deleted_or_replaced_under_the_server_refuses_writes(workdir):
    for case in ("deleted", "replaced", "wal-deleted"):
        db = os.path.join(workdir, case + ".db")
        server = Server(workdir, db=db, workers=1, name=case).start()
        try:
            r = server.submit(quick_job(), wait=30)
            expect(r.status == 200, "a job before the fault: %r" % r)
            if case == "deleted":
                os.unlink(db)
            elif case == "replaced":
                other = os.path.join(workdir, "other.db")
                with open(other, "wb") as f:
                    f.write(open(db, "rb").read())
                os.rename(other, db)
            else:
                expect(os.path.exists(db + "-wal"), "no WAL to delete")
                os.unlink(db + "-wal")
            expect_refused_writes(server, "database file " + case)
            # Nothing is reported succeeded that is not on disk: no job was accepted.
            expect(server.request("GET", "/v1/health").status == 200, "the server stopped serving")
        finally:
            server.stop()


def corrupt_result(db, job_id):
    conn = sqlite3.connect(db, timeout=10)
    try:
        conn.execute("UPDATE jobs SET result = substr(result, 1, length(result) / 2) WHERE id = ?", (job_id,))
        conn.commit()
    finally:
        conn.close()


@test()
def a_damaged_result_is_a_result_corrupt_problem_never_a_200(workdir):
    server = Server(workdir, workers=1, extra_args=["--cache-mb", "0"]).start()
    try:
        small = server.submit(quick_job(), wait=30).json()["id"]
        big_job = dict(slow_job(refinement=1), output_dt_s=0.001)
        big = server.submit(big_job, wait=60).json()["id"]
        size = len(server.request("GET", "/v1/jobs/%s/result" % big).body)
        expect(size > 1 << 20, "the large result is only %d bytes (not streamed)" % size)
        for job_id in (small, big):
            corrupt_result(server.db, job_id)
            for path, headers in (("/v1/jobs/%s/result", None), ("/v1/jobs/%s/result", {"Accept": "text/csv"}),
                                  ("/v1/jobs/%s/result.csv", None), ("/v1/jobs/%s/plots", None)):
                r = server.request("GET", path % job_id, headers=headers)
                expect(r.status == 500 and is_problem(r), "GET %s of a damaged result: %r" % (path % job_id, r))
                expect(r.json()["type"].endswith("/result-corrupt"), "problem: %r" % r.json())
                expect(job_id in r.json()["detail"], "the problem does not name the job: %r" % r.json())
        expect(server.request("GET", "/v1/health").status == 200, "the server stopped serving")
    finally:
        server.stop()


@test()
def a_damaged_cache_entry_is_a_miss_recomputed_and_counted_as_one(workdir):
    server = Server(workdir, workers=1).start()
    try:
        first = server.submit(quick_job(), wait=30)
        expect(first.status == 200, "first run: %r" % first)
        expected = server.request("GET", "/v1/jobs/%s/result" % first.json()["id"]).json()
        expect(expected["cache"]["misses"] >= 1, "the first run used no cache: %r" % expected["cache"])
        conn = sqlite3.connect(server.db, timeout=10)
        try:
            rows = conn.execute("SELECT key, bytes FROM cache_entries").fetchall()
            expect(rows, "nothing was cached")
            for key, blob in rows:  # one byte of a double changed in every entry
                damaged = bytearray(blob)
                damaged[len(damaged) // 2] ^= 0x40
                conn.execute("UPDATE cache_entries SET bytes = ? WHERE key = ?", (bytes(damaged), key))
            conn.commit()
        finally:
            conn.close()
        before = server.request("GET", "/v1/cache").json()
        again = server.submit(quick_job(), wait=30)
        expect(again.status == 200, "second run: %r" % again)
        result = server.request("GET", "/v1/jobs/%s/result" % again.json()["id"]).json()
        expect(result["cache"]["hits"] == 0, "a damaged entry was served as a hit: %r" % result["cache"])
        expect(result["cache"]["misses"] == expected["cache"]["misses"], "misses: %r" % result["cache"])
        after = server.request("GET", "/v1/cache").json()
        expect(after["hits"] == before["hits"] and after["misses"] > before["misses"], "cache counters: %r -> %r" % (before, after))
        expected.pop("cache")
        result.pop("cache")
        expect(result == expected, "the recomputed result differs from the first")
        # Recomputed entries were stored anew: a third run hits.
        third = server.request("GET", "/v1/jobs/%s/result" % server.submit(quick_job(), wait=30).json()["id"]).json()
        expect(third["cache"]["hits"] >= 1 and third["cache"]["misses"] == 0, "third run: %r" % third["cache"])
    finally:
        server.stop()


# The same on PostgreSQL: a real disk_full (SQLSTATE 53100) from the server, its jobs table on a
# tablespace of its own on a small tmpfs that the test fills (the WAL and the catalogs stay on the
# cluster's own disk: PostgreSQL stops with a PANIC when it cannot write its WAL, and that is an
# outage of the store, not a full disk that a write can wait out).

@contextlib.contextmanager
def pg_tablespace_on_tmpfs(pg, size):
    """A tablespace on a tmpfs of `size` inside the cluster's directory; its name."""
    if not pg.dir:
        raise SkipTest("the cluster was started elsewhere without AERORESP_TEST_PG_DIR: no place for a tablespace")
    name = "small_%08x" % random.getrandbits(32)
    with tmpfs(os.path.join(pg.dir, name), size) as directory:
        subprocess.run(["chown", "postgres:", directory], check=True)
        os.chmod(directory, 0o700)
        pg.sql("CREATE TABLESPACE %s LOCATION '%s'" % (name, directory))
        try:
            yield name, directory
        finally:
            with contextlib.suppress(subprocess.CalledProcessError):
                pg.sql("DROP TABLESPACE %s" % name)


@test()
def postgresql_a_result_that_meets_a_full_disk_waits_in_the_queue_and_runs_once_there_is_space(workdir):
    if os.environ.get("AERORESP_SANITIZED") == "1":
        raise SkipTest("PostgreSQL tests run against the Release server only")
    pg = pg_cluster()
    url = pg.database()
    database = url[url.rfind("/") + 1:]
    with pg_tablespace_on_tmpfs(pg, "4m") as (tablespace, directory):
        server = Server(workdir, workers=1, name="pg-full",
                        extra_args=["--store", url, "--node", "pg-full", "--lease-s", "30", "--max-attempts", "1",
                                    "--cache-mb", "0", "--grace-s", "2"]).start()
        try:
            # The schema is the server's: only then can its jobs table (and that table's TOAST,
            # where results go) move onto the small disk.
            pg.sql("ALTER TABLE jobs SET TABLESPACE %s" % tablespace, url)
            first, others, filler, why = fill_the_disk_under_a_running_job(server, directory)
            expect("53100" in why["storage-full"], "health does not say it is PostgreSQL's disk_full: %r" % why)
            time.sleep(2)
            # Still waiting, or run again by the probe claim at the end of a pause (on PostgreSQL a
            # claim's small update may fit where the result did not), its attempt spared.
            job = server.job(first)
            expect((job["status"] == "queued" and job.get("waiting", {}).get("reason") == "storage-full")
                   or (job["status"] == "running" and (job.get("requeued") or {}).get("reason") == "storage-full"),
                   "the job did not wait: %r" % job)
            free_the_disk_and_expect_every_job_to_succeed(server, filler, first, others)
            rows = pg.sql("SELECT attempts, spared_attempts FROM jobs WHERE id = '%s'" % first, url)
            expect(int(rows[0][0]) - int(rows[0][1]) == 1, "counted attempts of the job: %r" % (rows,))
        finally:
            code = server.stop()
            # The database goes with the test: its tablespace (and tmpfs) can then go too.
            with contextlib.suppress(subprocess.CalledProcessError):
                pg.sql("DROP DATABASE %s WITH (FORCE)" % database)
        expect(code == 0, "exit code %s" % code)
