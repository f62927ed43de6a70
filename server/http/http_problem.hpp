#pragma once
// RFC 9457 problem responses shared by every route of the server (http_service.cpp and
// http_exports.cpp), so one exception maps to one status whichever route raised it.

#include <exception>
#include <string>
#include <string_view>
#include <utility>

#include <httplib.h>

#include "api/validation/problem.hpp"

namespace aeroresp::server {

inline constexpr const char* kProblemContentType = "application/problem+json";

void send_problem(httplib::Response& res, const api::Problem& problem);

// A line on stderr naming the request (method and path, made printable) and `what`.
void log_internal_error(const httplib::Request& req, std::string_view what);

// 500 "internal error" to the client, `what` only to the log: no exception text of a library
// (nlohmann, SQLite, the standard library) reaches a client.
void send_internal_error(const httplib::Request& req, httplib::Response& res, std::string_view what);

// Answers the exception `error` of a route with its problem: a ProblemError as it says, a
// std::invalid_argument as 400, a DatabaseError by its SQLite code (SQLITE_FULL 507; read-only,
// busy or locked 503 with Retry-After; else 500), in our words (SQLite's go to the log).
// Anything else is rethrown for the server's exception handler.
void send_route_problem(const httplib::Request& req, httplib::Response& res, const std::exception_ptr& error);

// Wraps a route so its errors become problems (send_route_problem).
template <typename Fn>
httplib::Server::Handler guarded(Fn fn) {
  return [fn = std::move(fn)](const httplib::Request& req, httplib::Response& res) {
    try {
      fn(req, res);
    } catch (...) {
      send_route_problem(req, res, std::current_exception());
    }
  };
}

}  // namespace aeroresp::server
