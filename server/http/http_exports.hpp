#pragma once
// Routes that present finished results to people, installed beside HttpService's:
//
//   GET /                                  the dashboard (dashboard/index.html)
//   GET /dashboard/{file}                  its static files; /dashboard/examples.json lists the
//                                          embedded example jobs (api/examples/*.json);
//                                          /dashboard/vendor/uplot/* the vendored uPlot (its
//                                          uPlot.iife.min.js, uPlot.min.css and LICENSE)
//   GET /v1/jobs/{id}/plots                the figures and CSV tables of a result, with hrefs
//   GET /v1/jobs/{id}/plots/{name}.svg     one figure (image/svg+xml)
//   GET /v1/jobs/{id}/result.csv?table=T   one table (text/csv); no table = the first listed
//
// Errors are RFC 9457 problems: 404 unknown job, plot, table or file; 409 for a job that has
// not succeeded. Authentication is HttpService's pre-routing check, which covers these routes.

#include <optional>
#include <string>
#include <string_view>

#include <httplib.h>

#include "server/store/job_store.hpp"

namespace aeroresp::server {

// `store` must outlive `server`. Parsed results of the last few jobs asked about are kept in
// memory (results never change once a job has succeeded), so a page that loads every figure
// of a large result parses it once.
void install_export_routes(httplib::Server& server, JobStore& store);

// True when the request's Accept header prefers text/csv to application/json (RFC 9110 §12.5.1:
// the most specific matching range sets each type's quality; a tie keeps JSON).
bool prefers_csv(const httplib::Request& req);

// For GET /v1/jobs/{id}/result: the CSV text of the result's table (?table=, default the first)
// when the request prefers text/csv, nothing otherwise. Throws api::ProblemError 404
// "unknown-table" naming the tables there are, 406 when the result has none.
std::optional<std::string> csv_for_accept(const httplib::Request& req, std::string_view result_text);

// The same for a stored result, sent as it is written (chunked) from a document parsed from the
// store in pieces: true when the response is set, false when the request does not prefer CSV or
// the job has no stored result. Throws as csv_for_accept, and ResultCorrupt before any byte.
bool send_csv_for_accept(const httplib::Request& req, httplib::Response& res, const JobStore& store,
                         const std::string& id);

}  // namespace aeroresp::server
