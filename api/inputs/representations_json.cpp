#include "api/inputs/representations_json.hpp"

#include <algorithm>

#include "api/inputs/field_reader.hpp"

namespace aeroresp::api {

JobRepresentations read_job_representations(const nlohmann::json& job) {
  JobRepresentations r;
  for (const auto& code : job.value("aero", nlohmann::json::array({"II", "PP", "PWLG"}))) {
    r.reps.push_back(*aero::parse_representation(code.get<std::string>()));
    r.codes.push_back(code.get<std::string>());
  }
  return r;
}

JobRepresentations read_job_representations_and_reference(const nlohmann::json& job) {
  JobRepresentations r = read_job_representations(job);
  r.reference = job.value("reference", std::string("PWLG"));
  if (std::find(r.codes.begin(), r.codes.end(), r.reference) == r.codes.end()) {
    invalid_value("/reference", "the reference representation '" + r.reference + "' is not among the representations run (aero)");
  }
  return r;
}

}  // namespace aeroresp::api
