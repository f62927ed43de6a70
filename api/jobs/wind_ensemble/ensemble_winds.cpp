#include "api/jobs/wind_ensemble/ensemble_winds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "api/inputs/field_reader.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/inputs/wind_json.hpp"
#include "api/inputs/wind_profile_set.hpp"
#include "core/statistics/ensemble_statistics.hpp"
#include "core/wind/spectral_wind_model.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

// The parameters `vary` may draw, and the model field each replaces.
const char* const kVaried[] = {"peak_mps", "peak_altitude_m", "rms_mps", "shear_rms_mps"};

// One draw of `dist` from its own stream (uniform: min + (max - min) u; normal: mean + sd z,
// redrawn until it lies in [min, max]).
double draw(const json& dist, std::uint64_t stream_seed) {
  wind::SplitMix64 rng(stream_seed);
  const double lo = dist.at("min").get<double>(), hi = dist.at("max").get<double>();
  if (dist.at("distribution") == "uniform") return lo + (hi - lo) * rng.uniform();
  const double mean = dist.at("mean").get<double>(), sd = dist.at("sd").get<double>();
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const auto z = wind::box_muller(rng);
    for (double x : {mean + sd * z.first, mean + sd * z.second}) {
      if (x >= lo && x <= hi) return x;
    }
  }
  return std::clamp(mean, lo, hi);  // unreachable for the ranges the constructor accepts
}

}  // namespace

EnsembleWinds::EnsembleWinds(const json& winds, const std::string& pointer) : pointer_(pointer) {
  if (winds.contains("generator")) {
    source_ = "generator";
    const json& g = winds.at("generator");
    const std::string gp = pointer + "/generator";
    const json model_spec = g.value("model", json("profile-1-like"));
    if (model_spec.is_string()) {
      const json* doc = catalog_wind_document(model_spec.get<std::string>());
      if (doc == nullptr || !(doc->contains("model") || doc->contains("generator_model"))) {
        throw_problem("unknown-wind", "no catalog wind with a spectral model named " + model_spec.dump(), gp + "/model");
      }
      // A generator model lacks its amplitude: the probe below names the missing field.
      model_ = doc->contains("model") ? doc->at("model") : doc->at("generator_model");
    } else {
      model_ = expand_spectral_model(model_spec, gp + "/model");  // {"base": <catalog wind>, ...}
    }
    model_["seed"] = 0;  // replaced per profile
    count_ = g.at("count").get<std::size_t>();
    seed_ = g.value("seed", std::uint64_t{1});
    vary_ = g.value("vary", json::object());
    for (const auto& [name, dist] : vary_.items()) {
      const std::string vp = gp + "/vary/" + name;
      // One amplitude: rms_mps (the two-range spectrum's) or shear_rms_mps (the calibrated form's).
      const char* other = name == "rms_mps" ? "shear_rms_mps" : name == "shear_rms_mps" ? "rms_mps" : nullptr;
      if (other != nullptr && model_.contains(other)) {
        invalid_value(vp, "the model's amplitude is '" + std::string(other) + "': vary that, not '" + name + "'");
      }
      const double lo = dist.at("min").get<double>(), hi = dist.at("max").get<double>();
      if (!(lo < hi)) invalid_value(vp + "/max", "max must exceed min");
      if (dist.at("distribution") == "normal") {
        const double mean = dist.at("mean").get<double>(), sd = dist.at("sd").get<double>();
        if (!(lo <= mean + 3.0 * sd && hi >= mean - 3.0 * sd)) {
          invalid_value(vp, "[min, max] must overlap mean +- 3 sd (the truncated normal is drawn by rejection)");
        }
      }
    }
    // One model checked up front (its parameters, not a realization: generating is the
    // worker's): a bad parameter is the job's error, not profile 0's.
    json probe = model_;
    probe["seed"] = seed_;
    const WindOutline outline = outline_wind(json{{"model", probe}}, gp + "/model");
    generation_work_ = outline.work * static_cast<double>(g.at("count").get<double>());
    generation_memory_bytes_ = outline.memory_bytes;
    for (std::size_t i = 0; i < count_; ++i) ids_.push_back("seed-" + std::to_string(seed_ + i));
    return;
  }
  if (winds.contains("profiles")) {
    source_ = "profiles";
    const json& list = winds.at("profiles");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string ip = pointer + "/profiles/" + std::to_string(i);
      WindOutline outline = outline_wind(list[i], ip);
      generation_work_ += outline.work;
      generation_memory_bytes_ = std::max(generation_memory_bytes_, outline.memory_bytes);
      model_specs_.push_back(outline.profile ? json() : list[i]);
      extents_.emplace_back(outline.min_altitude_m, outline.max_altitude_m);
      parsed_.push_back(std::move(outline.profile));
      std::string id = list[i].is_string() ? list[i].get<std::string>()
                                           : list[i].value("name", "profile-" + std::to_string(i));
      if (!seen.insert(id).second) id += "#" + std::to_string(i);  // a catalog name given twice
      ids_.push_back(std::move(id));
    }
  } else {
    source_ = "csv";
    for (auto& p : parse_wind_profile_set(winds, pointer)) {
      ids_.push_back(std::move(p.id));
      parsed_.push_back(std::make_shared<const wind::WindProfile>(std::move(p.profile)));
    }
  }
  count_ = parsed_.size();
}

std::string EnsembleWinds::pointer_of(std::size_t i) const {
  if (source_ == "profiles") return pointer_ + "/profiles/" + std::to_string(i);
  return pointer_ + (source_ == "generator" ? "/generator" : "/csv");
}

json EnsembleWinds::generated_model(std::size_t i) const {
  json m = model_;
  const std::uint64_t seed = seed_ + i;
  m["seed"] = seed;
  for (const char* name : kVaried) {
    if (vary_.contains(name)) m[name] = draw(vary_.at(name), statistics::statistic_seed(seed, std::string("vary/") + name));
  }
  if (vary_.contains("peak_altitude_m")) {
    // The model puts the peak on a grid altitude: round it there so the table says where it is.
    const double from = m.at("from_m").get<double>(), step = m.value("step_m", 25.0);
    m["peak_altitude_m"] = from + step * std::round((m["peak_altitude_m"].get<double>() - from) / step);
  }
  return m;
}

std::shared_ptr<const wind::WindProfile> EnsembleWinds::profile(std::size_t i) const {
  if (source_ == "profiles" && parsed_.at(i) == nullptr) return resolve_wind(model_specs_.at(i), pointer_of(i));
  if (source_ != "generator") return parsed_.at(i);
  const json m = generated_model(i);
  try {
    return std::make_shared<const wind::WindProfile>(parse_wind(json{{"model", m}}, pointer_of(i) + "/model"));
  } catch (const ProblemError& e) {
    invalid_value(pointer_of(i), "profile " + std::to_string(i) + " (" + ids_[i] + ", model " + m.dump() +
                               "): " + e.problem().detail);
  }
}

std::vector<double> EnsembleWinds::start_altitudes_m() const {
  if (source_ == "generator") return {model_.at("from_m").get<double>()};
  std::set<double> starts;
  if (source_ == "profiles") {
    for (const auto& [lowest, highest] : extents_) starts.insert(lowest);
    return {starts.begin(), starts.end()};
  }
  for (const auto& p : parsed_) starts.insert(p->min_altitude_m());
  return {starts.begin(), starts.end()};
}

std::pair<double, double> EnsembleWinds::extent(std::size_t i) const {
  if (source_ == "generator") return {model_.at("from_m").get<double>(), model_.at("to_m").get<double>()};
  if (source_ == "profiles") return extents_.at(i);
  return {parsed_.at(i)->min_altitude_m(), parsed_.at(i)->max_altitude_m()};
}

double EnsembleWinds::highest_start_m() const { return start_altitudes_m().back(); }

double EnsembleWinds::lowest_top_m() const {
  if (source_ == "generator") return model_.at("to_m").get<double>();
  double top = std::numeric_limits<double>::infinity();
  if (source_ == "profiles") {
    for (const auto& [lowest, highest] : extents_) top = std::min(top, highest);
    return top;
  }
  for (const auto& p : parsed_) top = std::min(top, p->max_altitude_m());
  return top;
}

}  // namespace aeroresp::api
