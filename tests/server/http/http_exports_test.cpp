// The export routes over real HTTP on loopback, as HttpService::install sets them up beside its
// own routes: the dashboard's files, the plot list, every SVG parsed as XML, the
// CSV tables, their problems, the Accept: text/csv negotiation and the token.

#include "server/http/http_exports.hpp"

#include <algorithm>
#include <string>

#include "api/validation/problem.hpp"
#include "tests/api/outputs/plots/xml_testing.hpp"
#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

// The shared loopback fixture, with a submit-and-wait helper and problem checks by type.
class HttpExportsTest : public HttpServiceTest {
 protected:
  // Submits and waits for the end; the job object.
  json run(const std::string& body, const httplib::Headers& headers = {}) {
    const httplib::Result res = client_->Post("/v1/jobs?wait=30", headers, body, "application/json");
    EXPECT_TRUE(res);
    if (!res) return json();
    EXPECT_EQ(res->status, 200) << res->body;
    return json::parse(res->body);
  }

  static void expect_problem(const httplib::Result& res, int status, const std::string& type_slug = "") {
    HttpServiceTest::expect_problem(res, status);
    if (res && !type_slug.empty()) EXPECT_EQ(json::parse(res->body).at("type"), api::problem_type(type_slug));
  }
};

TEST_F(HttpExportsTest, DashboardPageAssetsAndExamplesAreServed) {
  start(0);
  const httplib::Result page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(page->body.find("<title>aeroresp dashboard</title>"), std::string::npos);
  EXPECT_NE(page->body.find("/dashboard/app.js"), std::string::npos);

  const httplib::Result script = client_->Get("/dashboard/app.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(script->get_header_value("X-Content-Type-Options"), "nosniff");
  const httplib::Result style = client_->Get("/dashboard/style.css");
  ASSERT_TRUE(style);
  EXPECT_EQ(style->get_header_value("Content-Type"), "text/css; charset=utf-8");

  const httplib::Result examples = client_->Get("/dashboard/examples.json");
  ASSERT_TRUE(examples);
  ASSERT_EQ(examples->status, 200);
  const json list = json::parse(examples->body).at("examples");
  bool growth = false;
  for (const json& e : list) {
    EXPECT_EQ(e.at("job").at("kind").is_string(), true);
    growth = growth || (e.at("name") == "growth_functions" && e.at("job").at("kind") == "growth_functions");
  }
  EXPECT_TRUE(growth) << list.dump();

  expect_problem(client_->Get("/dashboard/nothing.js"), 404, "not-found");
  expect_problem(client_->Get("/dashboard/..%2Fapi%2Fopenapi.yaml"), 404);

  // The vendored uPlot comes from the server itself, with its licence; npm's
  // own files in dashboard/ are not embedded.
  const httplib::Result uplot = client_->Get("/dashboard/vendor/uplot/uPlot.iife.min.js");
  ASSERT_TRUE(uplot);
  EXPECT_EQ(uplot->status, 200);
  EXPECT_EQ(uplot->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(uplot->body.rfind("/*! https://github.com/leeoniya/uPlot (v", 0), 0u) << uplot->body.substr(0, 80);
  const httplib::Result uplot_css = client_->Get("/dashboard/vendor/uplot/uPlot.min.css");
  ASSERT_TRUE(uplot_css);
  EXPECT_EQ(uplot_css->get_header_value("Content-Type"), "text/css; charset=utf-8");
  const httplib::Result licence = client_->Get("/dashboard/vendor/uplot/LICENSE");
  ASSERT_TRUE(licence);
  EXPECT_EQ(licence->get_header_value("Content-Type"), "text/plain; charset=utf-8");
  EXPECT_NE(licence->body.find("MIT License"), std::string::npos);
  EXPECT_NE(page->body.find("/dashboard/vendor/uplot/uPlot.iife.min.js"), std::string::npos);
  expect_problem(client_->Get("/dashboard/package.json"), 404, "not-found");
  expect_problem(client_->Get("/dashboard/vendor/uplot/..%2F..%2Fapp.js"), 404);
  expect_problem(client_->Get("/dashboard/vendor/../app.js"), 404);
}

TEST_F(HttpExportsTest, PlotsAreListedWithHrefsAndEachIsWellFormedSvg) {
  start(1);
  const json job = run(kGrowthJob);
  ASSERT_EQ(job.at("status"), "succeeded");
  const std::string id = job.at("id");
  const httplib::Result listing = client_->Get(("/v1/jobs/" + id + "/plots").c_str());
  ASSERT_TRUE(listing);
  ASSERT_EQ(listing->status, 200) << listing->body;
  const json body = json::parse(listing->body);
  EXPECT_EQ(body.at("job"), id);
  EXPECT_EQ(body.at("kind"), "growth_functions");
  ASSERT_EQ(body.at("plots").size(), 4u);  // N, M, Q1, Q2
  for (const json& plot : body.at("plots")) {
    const std::string href = plot.at("href");
    EXPECT_EQ(href, "/v1/jobs/" + id + "/plots/" + plot.at("name").get<std::string>() + ".svg");
    const httplib::Result svg = client_->Get(href.c_str());
    ASSERT_TRUE(svg);
    ASSERT_EQ(svg->status, 200) << href;
    EXPECT_EQ(svg->get_header_value("Content-Type"), "image/svg+xml");
    const auto root = aeroresp::testing::parse_xml(svg->body);
    EXPECT_EQ(root->name, "svg");
    EXPECT_EQ(root->with_class("series").size(), 3u) << href;  // PWLG, PP, II
    EXPECT_EQ(root->with_class("title").front()->all_text(), plot.at("title").get<std::string>());
  }
  const json& tables = body.at("tables");
  ASSERT_FALSE(tables.empty());
  EXPECT_EQ(tables.front().at("name"), "series");
  EXPECT_EQ(tables.front().at("href"), "/v1/jobs/" + id + "/result.csv?table=series");

  expect_problem(client_->Get(("/v1/jobs/" + id + "/plots/nothing.svg").c_str()), 404, "unknown-plot");
  expect_problem(client_->Get("/v1/jobs/nope/plots"), 404, "unknown-job");
  expect_problem(client_->Get("/v1/jobs/nope/plots/moment.svg"), 404, "unknown-job");
}

TEST_F(HttpExportsTest, CsvTablesByNameAndTheFirstByDefault) {
  start(1);
  const std::string id = run(kGrowthJob).at("id");
  const httplib::Result first = client_->Get(("/v1/jobs/" + id + "/result.csv").c_str());
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200) << first->body;
  EXPECT_EQ(first->get_header_value("Content-Type"), "text/csv; charset=utf-8; header=present");
  EXPECT_EQ(first->body.substr(0, first->body.find("\r\n")),
            "time_s [s],PWLG N [N/(m/s)],PWLG M [N*m/(m/s)],PWLG Q1 [N/(m/s)],PWLG Q2 [N/(m/s)],"
            "PP N [N/(m/s)],PP M [N*m/(m/s)],PP Q1 [N/(m/s)],PP Q2 [N/(m/s)],"
            "II N [N/(m/s)],II M [N*m/(m/s)],II Q1 [N/(m/s)],II Q2 [N/(m/s)]");
  // 0.1 s at 0.001 s: 101 samples and the header.
  EXPECT_EQ(std::count(first->body.begin(), first->body.end(), '\n'), 102);
  EXPECT_NE(first->get_header_value("Content-Disposition").find(id + "-series.csv"), std::string::npos);

  const httplib::Result fits = client_->Get(("/v1/jobs/" + id + "/result.csv?table=mode_fits").c_str());
  ASSERT_TRUE(fits);
  EXPECT_EQ(fits->status, 200);
  EXPECT_EQ(fits->body.rfind("mode,x_start_m [m]", 0), 0u) << fits->body.substr(0, 80);

  const httplib::Result bad = client_->Get(("/v1/jobs/" + id + "/result.csv?table=nope").c_str());
  expect_problem(bad, 404, "unknown-table");
  EXPECT_NE(json::parse(bad->body).at("detail").get<std::string>().find("series, steady_state, mode_fits"),
            std::string::npos);
}

TEST_F(HttpExportsTest, UnfinishedJobsHaveNoPlotsOrTables) {
  start(0);  // no workers: the job stays queued
  const httplib::Result res = client_->Post("/v1/jobs", kGrowthJob, "application/json");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 202);
  const std::string id = json::parse(res->body).at("id");
  expect_problem(client_->Get(("/v1/jobs/" + id + "/plots").c_str()), 409, "job-not-finished");
  expect_problem(client_->Get(("/v1/jobs/" + id + "/plots/moment.svg").c_str()), 409, "job-not-finished");
  expect_problem(client_->Get(("/v1/jobs/" + id + "/result.csv").c_str()), 409, "job-not-finished");
}

TEST_F(HttpExportsTest, ExportRoutesNeedTheTokenWhenOneIsSet) {
  HttpServiceOptions options;
  options.token = "s3cret";
  start(1, options);
  const httplib::Headers auth = {{"Authorization", "Bearer s3cret"}};
  const std::string id = run(kGrowthJob, auth).at("id");
  expect_problem(client_->Get(("/v1/jobs/" + id + "/plots").c_str()), 401);
  expect_problem(client_->Get(("/v1/jobs/" + id + "/result.csv").c_str()), 401);
  const httplib::Result ok = client_->Get(("/v1/jobs/" + id + "/plots/moment.svg").c_str(), auth);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
}

TEST(CsvNegotiation, TextCsvMustBePreferredToJson) {
  const auto with_accept = [](const std::string& accept) {
    httplib::Request req;
    if (!accept.empty()) req.headers.emplace("Accept", accept);
    return prefers_csv(req);
  };
  EXPECT_FALSE(with_accept(""));
  EXPECT_FALSE(with_accept("*/*"));
  EXPECT_FALSE(with_accept("application/json"));
  EXPECT_TRUE(with_accept("text/csv"));
  EXPECT_TRUE(with_accept("text/csv, application/json;q=0.5"));
  EXPECT_TRUE(with_accept("TEXT/CSV;charset=utf-8"));
  EXPECT_TRUE(with_accept("text/*, application/json;q=0.9"));
  EXPECT_FALSE(with_accept("application/json, text/csv"));  // a tie keeps JSON
  EXPECT_FALSE(with_accept("text/csv;q=0, */*"));
  EXPECT_TRUE(with_accept("text/csv, */*;q=0.8"));
}

TEST(CsvNegotiation, CsvForAcceptGivesTheAskedTableOrAProblem) {
  const std::string result = R"({"kind":"extremes","extremes":{"PWLG":{"eta1":{"points":[],"excursions":[0.1,0.2],)"
                             R"("gumbel":{"a":0.1,"b":0.05},"count":2}}}})";
  httplib::Request json_req;
  json_req.headers.emplace("Accept", "application/json");
  EXPECT_FALSE(csv_for_accept(json_req, result));

  httplib::Request req;
  req.headers.emplace("Accept", "text/csv");
  const std::optional<std::string> first = csv_for_accept(req, result);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->rfind("flight_time_s [s],representation,coordinate,count", 0), 0u) << *first;

  req.params.emplace("table", "excursions");
  const std::optional<std::string> excursions = csv_for_accept(req, result);
  ASSERT_TRUE(excursions);
  EXPECT_NE(excursions->find(",PWLG,eta1,2,"), std::string::npos) << *excursions;

  httplib::Request bad;
  bad.headers.emplace("Accept", "text/csv");
  bad.params.emplace("table", "nope");
  try {
    csv_for_accept(bad, result);
    ADD_FAILURE() << "no problem for an unknown table";
  } catch (const api::ProblemError& e) {
    EXPECT_EQ(e.problem().status, 404);
    EXPECT_EQ(e.problem().type, api::problem_type("unknown-table"));
  }
}

}  // namespace
}  // namespace aeroresp::server
