// The catalog listings over HTTP: GET /v1/vehicles, /v1/winds and /v1/surfaces keep the names
// (as before) and add each entry's one-line description and key figures, read from the entry's
// own document (the measured flutter point of a surface: MIT/WADC report App. II Table 4).

#include <string>

#include "tests/server/http/http_fixture.hpp"

namespace aeroresp::server {
namespace {

json listing(httplib::Client& client, const std::string& path) {
  const httplib::Result res = client.Get(path.c_str());
  if (!res) {
    ADD_FAILURE() << path << ": " << httplib::to_string(res.error());
    return json();
  }
  EXPECT_EQ(res->status, 200) << res->body;
  return json::parse(res->body);
}

TEST_F(HttpServiceTest, CatalogListingsGiveEachEntrysOneLineDescriptionAndKeyFigures) {
  start(0);
  for (const auto& [path, plural] : {std::pair<std::string, std::string>{"/v1/vehicles", "vehicles"},
                                     {"/v1/winds", "winds"}, {"/v1/surfaces", "surfaces"}}) {
    SCOPED_TRACE(path);
    const json body = listing(*client_, path);
    ASSERT_TRUE(body.at(plural).is_array());
    const json& entries = body.at("entries");
    ASSERT_EQ(entries.size(), body.at(plural).size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
      EXPECT_EQ(entries[i].at("name"), body.at(plural)[i]);
      const std::string line = entries[i].at("description");
      EXPECT_FALSE(line.empty());
      EXPECT_EQ(line.find('\n'), std::string::npos);
      EXPECT_LT(line.size(), 140u) << line;
      EXPECT_TRUE(entries[i].at("key_figures").is_object());
      // The one line is the start of the document's description.
      const json document = listing(*client_, path + "/" + entries[i].at("name").get<std::string>());
      EXPECT_EQ(document.at("description").get<std::string>().rfind(line, 0), 0u) << line;
    }
  }
  const json vehicles = listing(*client_, "/v1/vehicles").at("entries");
  const json& c5 = vehicles.at(0).at("key_figures");
  EXPECT_EQ(vehicles.at(0).at("description"), "Saturn C-5 without fins after NASA CR-326 (Blackburn & St. John, 1965)");
  EXPECT_NEAR(c5.at("length_m").get<double>(), 105.6067, 1e-9);
  EXPECT_EQ(c5.at("bands"), 8);
  EXPECT_EQ(c5.at("bending_modes"), 2);
  EXPECT_EQ(c5.at("slosh_modes"), 2);
  EXPECT_EQ(c5.at("stations").size(), 7u);
  const json winds = listing(*client_, "/v1/winds").at("entries");
  for (const json& w : winds) {
    if (w.at("name") != "profile-1-like") continue;
    EXPECT_EQ(w.at("key_figures").at("peak_mps"), 46.3);
    EXPECT_EQ(w.at("key_figures").at("peak_altitude_m"), 13200);
  }
  bool fluttered = false, quiet = false;
  const json surfaces = listing(*client_, "/v1/surfaces");
  for (const json& s : surfaces.at("entries")) {
    const json& flutter = s.at("key_figures").at("measured_flutter");
    if (s.at("name") == "sws-3d-87") {  // Table 4: M 1.935, 502.92 m/s, 122.2 Hz
      fluttered = true;
      EXPECT_EQ(flutter, json({{"mach", 1.935}, {"speed_mps", 502.92}, {"frequency_hz", 122.2}}));
      EXPECT_EQ(s.at("key_figures").at("pitch_frequency_hz"), 86.7);
    }
    if (s.at("name") == "sws-1-105") {
      quiet = true;
      EXPECT_TRUE(flutter.is_null());
    }
  }
  EXPECT_TRUE(fluttered && quiet);
}

}  // namespace
}  // namespace aeroresp::server
