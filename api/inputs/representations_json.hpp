#pragma once
// The representations a job runs (job["aero"]) and the reference among them (job["reference"]):
// one reader for every kind that compares representations (CR-326 §III.A: II, PP, PWLG).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/aero/growth_functions.hpp"

namespace aeroresp::api {

struct JobRepresentations {
  std::vector<aero::Representation> reps;  // in the job's order
  std::vector<std::string> codes;          // their codes, in the same order
  std::string reference;                   // one of codes (empty: the kind has no reference)
};

// job["aero"]: schema-checked codes; default every representation, II, PP, PWLG.
JobRepresentations read_job_representations(const nlohmann::json& job);
// The same and job["reference"] (default PWLG): 422 "invalid-value" at /reference when the
// reference is not among the representations run.
JobRepresentations read_job_representations_and_reference(const nlohmann::json& job);

}  // namespace aeroresp::api
