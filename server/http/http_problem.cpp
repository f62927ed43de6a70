#include "server/http/http_problem.hpp"

#include <sqlite3.h>

#include <iostream>
#include <stdexcept>

#include "api/outputs/json_writer.hpp"
#include "api/validation/utf8_text.hpp"
#include "api/validation/problem_types.hpp"
#include "server/store/job_store.hpp"
#include "server/store/sqlite/sqlite_database.hpp"

namespace aeroresp::server {

void send_problem(httplib::Response& res, const api::Problem& problem) {
  res.status = problem.status;
  res.set_content(api::dump_json(problem.to_json()), kProblemContentType);
}

void log_internal_error(const httplib::Request& req, std::string_view what) {
  // One line, bounded, printable: the request's own bytes are not trusted here either.
  std::cerr << "aeroresp-server: internal error on " + api::echo_text(req.method, 16) + " " +
                   api::echo_text(req.path, 200) + ": " + api::echo_text(what, 2000) + "\n";
}

void send_internal_error(const httplib::Request& req, httplib::Response& res, std::string_view what) {
  log_internal_error(req, what);
  send_problem(res, api::make_problem("internal",
                                      "internal error; the server's log has the details"));
}

void send_route_problem(const httplib::Request& req, httplib::Response& res, const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const api::ProblemError& e) {
    send_problem(res, e.problem());
  } catch (const std::invalid_argument& e) {
    // Our own argument checks (the store's list limits); the text is ours, bounded by to_json.
    send_problem(res, api::make_problem("bad-request", e.what()));
  } catch (const ResultCorrupt& e) {
    log_internal_error(req, e.what());
    send_problem(res, api::make_problem("result-corrupt", e.what()));
  } catch (const StorageFull& e) {
    log_internal_error(req, e.what());
    send_problem(res, api::make_problem("storage-full",
                                        "the job store has no room (its disk is full or it is out of resources); nothing "
                                        "was written (retry when space is freed)"));
  } catch (const StoreReplaced& e) {
    log_internal_error(req, e.what());
    send_problem(res, api::make_problem("store-replaced", e.what()));
  } catch (const StoreUnavailable& e) {
    // The database is down or restarting: an outage of the queue, the process carries on.
    log_internal_error(req, e.what());
    res.set_header("Retry-After", "5");
    send_problem(res, api::make_problem("store-unavailable",
                                        "the job store is unavailable; retry later"));
  } catch (const DatabaseError& e) {
    // A storage condition is not a server fault: say which, so clients can tell. The SQLite
    // message goes to the log, the client gets our words.
    const int primary = e.code() & 0xff;
    if (primary == SQLITE_FULL) {
      log_internal_error(req, e.what());
      send_problem(res, api::make_problem("storage-full",
                                          "the database's disk is full; nothing was written (retry when space is freed)"));
    } else if (primary == SQLITE_READONLY || primary == SQLITE_BUSY || primary == SQLITE_LOCKED) {
      log_internal_error(req, e.what());
      res.set_header("Retry-After", "10");
      if (primary == SQLITE_READONLY) {
        send_problem(res, api::make_problem("read-only-store",
                                            "the database is read-only: jobs can be read, not written"));
      } else {
        send_problem(res, api::make_problem("store-busy", "the database is busy; retry later"));
      }
    } else {
      send_internal_error(req, res, e.what());
    }
  }
}

}  // namespace aeroresp::server
