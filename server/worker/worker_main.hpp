#pragma once
// The worker process: `aeroresp-server --worker --fd N --parent PID ...`, started by
// the supervisor (server/worker/worker_process.*) on one end of a socketpair. It runs the jobs it is
// sent one after another, each under the per-job limits, and talks only to the supervisor: no
// database, no network. It ends when the socket closes or its parent dies.
//
// Limits (the flags are the server's, passed on by the supervisor):
// - --job-memory-mb M: RLIMIT_AS = the worker's address space at start + M MiB, so the job may
//   add M MiB. An allocation beyond it fails (std::bad_alloc); the job fails with
//   "job-limit-exceeded" (limit "memory") and the worker exits so the next job gets a fresh
//   heap. Not applied in builds with AddressSanitizer (its shadow memory needs terabytes of
//   address space).
// - --job-cpu-s S: before each job the soft RLIMIT_CPU is set to the CPU time used so far + S
//   (the limit counts the whole process; the hard limit stays unlimited so it can be raised
//   again for the next job). Over it the kernel sends SIGXCPU, whose default action ends the
//   worker; the supervisor reports limit "cpu".
// - core dumps off (RLIMIT_CORE 0): a crash must not write gigabytes.
//
// --test-faults JSON (hidden; only the server's --test-worker-faults sets it, no client can): a
// list of {"match": {top-level request members}, "action": "segv" | "abort" | "exit" | "spin" |
// "allocate"}; a job whose request has every member of a "match" runs the action instead:
// raise SIGSEGV / SIGABRT with the default handler, exit(3) without an answer, loop forever
// without reporting progress, or allocate and touch memory until the limit stops it. For the
// tests of crashes, poison jobs, DELETE and limits with jobs that pass validation.

namespace aeroresp::server {

// True when the command line asks for the worker (its first argument is --worker).
bool is_worker_command_line(int argc, char** argv);

// The worker's main; the process's exit code.
int worker_main(int argc, char** argv);

}  // namespace aeroresp::server
