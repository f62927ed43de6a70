#include "server/http/http_exports.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/csv_export.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/outputs/plots/plot_catalog.hpp"
#include "api/outputs/json_writer.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/resources.hpp"
#include "api/validation/utf8_text.hpp"
#include "server/http/http_problem.hpp"
#include "server/http/stored_result_document.hpp"

namespace aeroresp::server {
namespace {

using httplib::Request;
using httplib::Response;
using json = nlohmann::json;

constexpr const char* kCsvContentType = "text/csv; charset=utf-8; header=present";
constexpr std::string_view kDashboardPrefix = "dashboard/";
constexpr std::string_view kExamplesPrefix = "api/examples/";
constexpr std::size_t kParsedResultsKept = 4;
// Only results up to this size stay parsed between requests: a document of a large result is
// held for the request that needs it and no longer (docs/reliability.md, the server's memory).
constexpr std::size_t kKeptResultBytes = std::size_t{1} << 20;
// In a larger result, an array of at least this many numbers, or of this many objects, stays in
// the store until a figure or a table reads it (api/outputs/deferred_result.hpp): a request holds the rest of the document
// and what it draws or writes.
constexpr std::size_t kDeferredArrayElements = 256;

// A job's request and parsed result, shared by every route that reads the same job.
struct FinishedJob {
  std::string id;
  std::string kind;
  json request;
  std::shared_ptr<const api::DeferredResult> result;
};

// The parsed results of the jobs asked about most recently.
class ParsedResults {
 public:
  explicit ParsedResults(JobStore& store) : store_(store) {}

  // The job's request and result; ProblemError 404 for an unknown job, 409 for one that has not
  // succeeded (with what it did instead).
  FinishedJob get(const std::string& id) {
    const std::optional<JobRecord> job = store_.get(id, false);
    if (!job) api::throw_problem("unknown-job", "no job has the id '" + api::echo_text(id) + "'");
    if (job->status != "succeeded") {
      api::throw_problem("job-not-finished",
                         "job '" + id + "' is " + job->status + "; plots and tables need a succeeded job");
    }
    FinishedJob finished{id, job->kind, job->request, lookup(id)};
    if (!finished.result) {
      // Parsed from the store in pieces, never read into one string first: a small result whole
      // (and kept), a larger one with its long arrays left in the store, for this request only.
      const std::optional<std::size_t> size = store_.result_size(id);
      const bool keep = size && *size <= kKeptResultBytes;
      finished.result = parse_stored_result(store_, id, keep ? 0 : kDeferredArrayElements);
      if (!finished.result) {
        api::throw_problem("internal", "job '" + id + "' succeeded but has no stored result");
      }
      if (keep) remember(id, finished.result);
    }
    return finished;
  }

 private:
  std::shared_ptr<const api::DeferredResult> lookup(const std::string& id) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [key, value] : entries_) {
      if (key == id) return value;
    }
    return nullptr;
  }
  void remember(const std::string& id, std::shared_ptr<const api::DeferredResult> result) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [key, value] : entries_) {
      if (key == id) return;  // another request parsed it meanwhile
    }
    entries_.emplace_front(id, std::move(result));
    if (entries_.size() > kParsedResultsKept) entries_.pop_back();
  }

  JobStore& store_;
  std::mutex mutex_;
  std::deque<std::pair<std::string, std::shared_ptr<const api::DeferredResult>>> entries_;
};

std::string content_type_for(std::string_view file) {
  const auto ends = [&](std::string_view suffix) {
    return file.size() >= suffix.size() && file.substr(file.size() - suffix.size()) == suffix;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".json")) return "application/json";
  if (ends(".svg")) return "image/svg+xml";
  if (ends("/LICENSE") || ends(".txt")) return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

// {"examples": [{"name": "wind_response", "job": {...}}, ...]}: every registered kind's example
// jobs, in the registry's order.
json examples_document() {
  json list = json::array();
  for (const api::JobKind& kind : api::job_kind_registry()) {
    for (const std::string_view example : kind.examples) {
      const std::string name(example);
      const std::optional<std::string_view> text = api::resource(std::string(kExamplesPrefix) + name + ".json");
      if (!text) continue;
      list.push_back({{"name", name}, {"job", json::parse(*text)}});
    }
  }
  return {{"examples", std::move(list)}};
}

// The dashboard keeps the token in localStorage and has submit and cancel buttons: no other
// site may frame it (clickjacking), and it runs only this server's scripts. Inline styles stay
// allowed (the progress bars and uPlot set element styles); plots are shown from blob: URLs.
constexpr const char* kDashboardContentSecurityPolicy =
    "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' blob: data:; "
    "connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";

void serve_dashboard_file(std::string_view file, Response& res) {
  res.set_header("X-Content-Type-Options", "nosniff");
  res.set_header("Content-Security-Policy", kDashboardContentSecurityPolicy);
  res.set_header("X-Frame-Options", "DENY");
  res.set_header("Cache-Control", "no-cache");
  if (file == "examples.json") {
    res.set_content(api::dump_json(examples_document()), "application/json");
    return;
  }
  const std::optional<std::string_view> body = api::resource(std::string(kDashboardPrefix) + std::string(file));
  if (!body) {
    api::throw_problem("not-found", "the dashboard has no file '" + api::echo_text(file) + "'");
  }
  res.set_content(std::string(*body), content_type_for(file));
}

std::string table_list_text(const std::vector<std::string>& tables) {
  std::string text;
  for (const std::string& t : tables) text += (text.empty() ? "" : ", ") + t;
  return text.empty() ? "none" : text;
}

// The name of `table` (empty = the first one) when the result has it, else ProblemError 404 /
// 406.
std::string table_name_of(const json& result, const std::string& table) {
  const std::vector<std::string> tables = api::csv_tables(result);
  if (tables.empty()) {
    api::throw_problem("not-acceptable", "this result has no table to give as CSV");
  }
  const std::string& name = table.empty() ? tables.front() : table;
  if (std::find(tables.begin(), tables.end(), name) == tables.end()) {
    api::throw_problem("unknown-table",
                       "the result has no table '" + api::echo_text(name) + "'; its tables: " + table_list_text(tables));
  }
  return name;
}

// The CSV of `table` (empty = the first one), or ProblemError 404 / 406.
std::string csv_of(const json& result, const std::string& table) {
  std::optional<std::string> csv = api::render_csv(result, table_name_of(result, table));
  return std::move(*csv);
}

// Sends the table (a name table_name_of accepted) as it is written, in chunks of about 256 KiB:
// the CSV of a large result is never held whole, and its long columns are read from the store as
// the rows are written. The document (and the store's reader) stays alive with the response.
void send_csv_table(Response& res, std::shared_ptr<const api::DeferredResult> result, std::string table,
                    const char* content_type) {
  res.status = 200;
  res.set_chunked_content_provider(
      content_type, [result = std::move(result), table = std::move(table)](std::size_t, httplib::DataSink& sink) {
        struct ClientGone {};
        try {
          const api::PresentedResult presented(*result);
          api::write_csv(result->document(), table, [&sink](std::string_view piece) {
            if (!sink.write(piece.data(), piece.size())) throw ClientGone{};
          });
        } catch (...) {
          return false;  // the client went away, or a writer failed after the status was sent
        }
        sink.done();
        return true;
      });
}

// A plot name as one path segment: RFC 3986 unreserved characters and '@' (a pchar) as they are,
// every other byte percent-encoded ('+' of a station in metres, "1e+1", becomes %2B: some
// proxies read a raw '+' as a space). The server decodes the path before routing, so the raw
// name and any encoding of it reach the same figure.
std::string plot_path_segment(std::string_view name) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.' || c == '_' || c == '~' || c == '@') {
      out += c;
    } else {
      out += '%';
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Each media range of an Accept header with its quality (default 1).
std::vector<std::pair<std::string, double>> media_ranges(const std::string& header) {
  std::vector<std::pair<std::string, double>> ranges;
  std::size_t start = 0;
  while (start <= header.size()) {
    std::size_t end = header.find(',', start);
    if (end == std::string::npos) end = header.size();
    const std::string part = header.substr(start, end - start);
    start = end + 1;
    const std::size_t semicolon = part.find(';');
    std::string type = part.substr(0, semicolon);
    type.erase(0, type.find_first_not_of(" \t"));
    type.erase(type.find_last_not_of(" \t") + 1);
    if (type.empty()) continue;
    double q = 1.0;
    if (semicolon != std::string::npos) {
      const std::string params = lower(part.substr(semicolon));
      const std::size_t at = params.find("q=");
      if (at != std::string::npos) q = std::strtod(params.c_str() + at + 2, nullptr);
    }
    ranges.emplace_back(lower(type), q);
  }
  return ranges;
}

// The quality the header gives `type` ("text/csv"): from the most specific range that matches.
double quality(const std::vector<std::pair<std::string, double>>& ranges, const std::string& type) {
  const std::string family = type.substr(0, type.find('/')) + "/*";
  int best = -1;
  double q = 0.0;
  for (const auto& [range, value] : ranges) {
    const int specificity = range == type ? 2 : range == family ? 1 : range == "*/*" ? 0 : -1;
    if (specificity > best) {
      best = specificity;
      q = value;
    }
  }
  return q;
}

}  // namespace

bool prefers_csv(const Request& req) {
  if (!req.has_header("Accept")) return false;
  const auto ranges = media_ranges(req.get_header_value("Accept"));
  const double csv = quality(ranges, "text/csv");
  const double json_q = quality(ranges, "application/json");
  return csv > 0.0 && csv > json_q;
}

std::optional<std::string> csv_for_accept(const Request& req, std::string_view result_text) {
  if (!prefers_csv(req)) return std::nullopt;
  const json result = json::parse(result_text.begin(), result_text.end());
  return csv_of(result, req.has_param("table") ? req.get_param_value("table") : "");
}

bool send_csv_for_accept(const Request& req, Response& res, const JobStore& store, const std::string& id) {
  if (!prefers_csv(req)) return false;
  const std::optional<std::size_t> size = store.result_size(id);
  const std::shared_ptr<const api::DeferredResult> result =
      parse_stored_result(store, id, size && *size <= kKeptResultBytes ? 0 : kDeferredArrayElements);
  if (!result) return false;
  std::string table;
  {
    const api::PresentedResult presented(*result);
    table = table_name_of(result->document(), req.has_param("table") ? req.get_param_value("table") : "");
  }
  send_csv_table(res, result, std::move(table), "text/csv; charset=utf-8");
  return true;
}

void install_export_routes(httplib::Server& server, JobStore& store) {
  auto results = std::make_shared<ParsedResults>(store);

  server.Get("/", guarded([](const Request&, Response& res) { serve_dashboard_file("index.html", res); }));
  // One optional level of vendor/<library>/ (dashboard/vendor/uplot/, docs/dashboard.md); no dots
  // in directory names, so no path can climb out of dashboard/.
  server.Get(R"(/dashboard/((?:vendor/[a-z0-9-]+/)?[A-Za-z0-9_-][A-Za-z0-9_.-]*))", guarded([](const Request& req, Response& res) {
               serve_dashboard_file(req.matches[1].str(), res);
             }));

  server.Get(R"(/v1/jobs/([A-Za-z0-9_.-]+)/plots)", guarded([results](const Request& req, Response& res) {
               const FinishedJob job = results->get(req.matches[1]);
               const api::PresentedResult presented(*job.result);
               const json& result = job.result->document();
               const std::string base = "/v1/jobs/" + job.id;
               json plots = json::array();
               for (const api::plots::PlotInfo& p : api::plots::plots_for(job.request, result)) {
                 plots.push_back({{"name", p.name},
                                  {"title", p.title},
                                  {"kind", p.kind},
                                  {"href", base + "/plots/" + plot_path_segment(p.name) + ".svg"}});
               }
               json tables = json::array();
               for (const std::string& t : api::csv_tables(result)) {
                 tables.push_back({{"name", t}, {"href", base + "/result.csv?table=" + t}});
               }
               res.set_content(api::dump_json(json{{"job", job.id}, {"kind", job.kind}, {"plots", std::move(plots)},
                                                   {"tables", std::move(tables)}}),
                               "application/json");
             }));

  // Any name of one path segment (decoded): a figure's name carries its coordinate's, which may
  // hold '@' and '+' (bending_moment@sic_sii_interstage, lateral_acceleration@1e+1); the name is
  // looked up, never interpreted.
  server.Get(R"(/v1/jobs/([A-Za-z0-9_.-]+)/plots/([^/]+)\.svg)",
             guarded([results](const Request& req, Response& res) {
               const FinishedJob job = results->get(req.matches[1]);
               const std::string name = req.matches[2];
               std::optional<std::string> svg;
               {
                 const api::PresentedResult presented(*job.result);
                 svg = api::plots::render_plot(job.request, job.result->document(), name);
               }
               if (!svg) {
                 api::throw_problem("unknown-plot",
                                    "job '" + job.id + "' has no plot '" + api::echo_text(name) + "'; GET /v1/jobs/" + job.id +
                                        "/plots lists them");
               }
               res.set_header("X-Content-Type-Options", "nosniff");
               res.set_header("Cache-Control", "private, max-age=3600");
               res.set_content(std::move(*svg), "image/svg+xml");
             }));

  server.Get(R"(/v1/jobs/([A-Za-z0-9_.-]+)/result\.csv)", guarded([results](const Request& req, Response& res) {
               const FinishedJob job = results->get(req.matches[1]);
               std::string name;
               {
                 const api::PresentedResult presented(*job.result);
                 name = table_name_of(job.result->document(), req.has_param("table") ? req.get_param_value("table") : "");
               }
               res.set_header("Content-Disposition", "inline; filename=\"" + job.id + "-" + name + ".csv\"");
               send_csv_table(res, job.result, std::move(name), kCsvContentType);
             }));
}

}  // namespace aeroresp::server
