#include "api/jobs/cached_kernels.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "core/dynamics/equations_of_motion.hpp"
#include "core/response/band_wind_response.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

class Writer {
 public:
  void count(std::size_t n) { raw(static_cast<std::uint64_t>(n)); }
  void number(double x) { raw(x); }
  void numbers(const double* x, std::size_t n) {
    count(n);
    if (n > 0) bytes_.append(reinterpret_cast<const char*>(x), n * sizeof(double));  // x may be null when empty
  }
  void numbers(const std::vector<double>& x) { numbers(x.data(), x.size()); }
  void tag(std::uint64_t value) { raw(value); }
  void text(std::string_view s) {
    count(s.size());
    bytes_.append(s);
  }
  std::string take() { return std::move(bytes_); }

 private:
  template <typename T>
  void raw(T value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  bool count(std::size_t& n) {
    std::uint64_t v = 0;
    if (!raw(v) || v > bytes_.size()) return false;  // no count can exceed the bytes left
    n = static_cast<std::size_t>(v);
    return true;
  }
  bool number(double& x) { return raw(x); }
  bool numbers(double* out, std::size_t expected) {
    std::size_t n = 0;
    if (!count(n) || n != expected || bytes_.size() - at_ < n * sizeof(double)) return false;
    if (n > 0) std::memcpy(out, bytes_.data() + at_, n * sizeof(double));  // out is null for an empty matrix
    at_ += n * sizeof(double);
    return true;
  }
  bool vector(std::vector<double>& out) {
    std::size_t n = 0;
    const std::size_t mark = at_;
    if (!count(n)) return false;
    at_ = mark;
    out.resize(n);
    return numbers(out.data(), n);
  }
  bool tag(std::uint64_t& value) { return raw(value); }
  bool text(std::string& out) {
    std::size_t n = 0;
    if (!count(n) || bytes_.size() - at_ < n) return false;
    out.assign(bytes_.data() + at_, n);
    at_ += n;
    return true;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  template <typename T>
  bool raw(T& value) {
    if (bytes_.size() - at_ < sizeof value) return false;
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return true;
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

const char* integrator_name(dynamics::Integrator integrator) {
  return integrator == dynamics::Integrator::Exact ? "exact" : "rk4-paper";
}

json settings_material(const dynamics::GustEntryOptions& s) {
  json m = {{"integrator", integrator_name(s.integrator)},
            {"duration_s", s.duration_s}};
  if (s.integrator == dynamics::Integrator::Exact) {
    m["hold"] = s.hold == dynamics::ForcingHold::Quadratic ? "quadratic" : "first_order";
    m["fine_dt_s"] = s.fine_dt_s;
    m["coarse_dt_s"] = s.coarse_dt_s;
    m["onset_step_fraction"] = s.onset_step_fraction;
    m["onset_window"] = s.onset_window;
  } else {
    m["rk4_refinement"] = s.rk4_refinement;
    const auto& t = s.schedule;
    m["schedule"] = {t.dt1_s, t.t1_s, t.dt2_s, t.t2_s, t.dt3_s};
  }
  return m;
}

}  // namespace

namespace {

json spline_material(const numerics::CubicSpline& spline) {
  return {{"knots", spline.knots()}, {"values", spline.values()}};
}

json band_fields_material(const vehicle::VehicleBand& b) {
  json modes = json::array();
  for (const auto& m : b.bending_modes) {
    modes.push_back({{"frequency_hz", m.frequency_hz},
                     {"damping_ratio", m.damping_ratio},
                     {"generalized_mass_kg", m.generalized_mass_kg},
                     {"shape", {{"stations_m", m.shape.stations_m()}, {"deflections", m.shape.deflections()}}},
                     {"bending_moment_nm", spline_material(m.bending_moment_nm)}});
  }
  json slosh = json::array();
  for (const auto& s : b.slosh_modes) {
    slosh.push_back({s.mass_kg, s.station_m, s.frequency_hz, s.damping_ratio});
  }
  const auto& c = b.control;
  const auto& e = b.engine;
  const auto& r = b.rk4_schedule;
  json window = nullptr;
  if (b.wind_window) {
    const auto& w = *b.wind_window;
    window = {w.from_s, w.to_s, w.altitude_from_m, w.altitude_to_m, w.response_increment_m};
  }
  return {{"flight_time_s", b.flight_time_s},
          {"valid_s", {b.valid_from_s, b.valid_to_s}},
          {"altitude_m", b.altitude_m},
          {"mach", b.mach},
          {"velocity_mps", b.velocity_mps},
          {"dynamic_pressure_pa", b.dynamic_pressure_pa},
          {"mass_kg", b.mass_kg},
          {"pitch_inertia_kgm2", b.pitch_inertia_kgm2},
          {"cg_station_m", b.cg_station_m},
          {"thrust_n", b.thrust_n},
          {"swivel_thrust_fraction", b.swivel_thrust_fraction},
          {"gimbal_station_m", b.gimbal_station_m},
          {"gravity_mps2", b.gravity_mps2},
          {"bending_modes", std::move(modes)},
          {"slosh_modes", std::move(slosh)},
          {"control", {{"a0", c.a0}, {"a1", c.a1}, {"b0", c.b0}, {"abar", c.abar},
                       {"sensor_stations_m", {c.attitude_sensor_station_m, c.flow_sensor_station_m}}}},
          {"engine", {{"mass_kg", e.mass_kg}, {"first_moment_kgm", e.first_moment_kgm}, {"inertia_kgm2", e.inertia_kgm2},
                      {"compliance_stiffness_nm_per_rad",
                       e.compliance_stiffness_nm_per_rad ? json(*e.compliance_stiffness_nm_per_rad) : json(nullptr)},
                      {"compliance_damping_nms_per_rad", e.compliance_damping_nms_per_rad}}},
          {"rk4_schedule", {r.dt1_s, r.t1_s, r.dt2_s, r.t2_s, r.dt3_s}},
          {"wind_window", std::move(window)}};
}

json stations_material(const std::vector<vehicle::NamedStation>& stations) {
  json material = json::array();
  for (const auto& s : stations) material.push_back({s.name, s.station_m});
  return material;
}

// The value the cache holds for `kind` and `material`, decoded; else computed and stored.
template <typename Value, typename Decode, typename Encode>
Value cached_or_computed(std::string_view kind, JobContext& context, const std::string& material,
                         const std::function<Value()>& compute, Decode decode, Encode encode) {
  if (auto bytes = context.cache_find(kind, material)) {
    if (auto decoded = decode(*bytes)) return std::move(*decoded);
  }
  Value value = compute();
  if (context.has_cache()) context.cache_store(kind, material, encode(value));
  return value;
}

}  // namespace

json band_key_material(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band) {
  return {{"body", {{"stations_m", vehicle.body.stations_m()}, {"radii_m", vehicle.body.radii_m()}}},
          {"band", band_fields_material(band)}};
}

std::string encode_gust_entry_response(const dynamics::GustEntryResponse& r) {
  Writer w;
  w.number(r.forcing_end_s);
  w.numbers(r.initial_state.data(), static_cast<std::size_t>(r.initial_state.size()));
  w.numbers(r.trajectory.time_s.data(), r.trajectory.time_s.size());
  w.count(static_cast<std::size_t>(r.trajectory.states.rows()));
  w.numbers(r.trajectory.states.data(), static_cast<std::size_t>(r.trajectory.states.size()));
  // Of the rates x' = [z'; z''] only z'' is kept: z' is the states' lower half (F = [0 I; ...]),
  // so an entry is 1.5 times the states, not twice.
  const Eigen::Index n = r.trajectory.states.rows() / 2;
  const bool rates = r.trajectory.rates.cols() == r.trajectory.states.cols() && r.trajectory.rates.cols() > 0;
  const Eigen::MatrixXd accelerations = rates ? Eigen::MatrixXd(r.trajectory.rates.bottomRows(n)) : Eigen::MatrixXd();
  w.count(static_cast<std::size_t>(accelerations.rows()));
  w.numbers(accelerations.data(), static_cast<std::size_t>(accelerations.size()));
  return w.take();
}

std::optional<dynamics::GustEntryResponse> decode_gust_entry_response(std::string_view bytes) {
  Reader r(bytes);
  dynamics::GustEntryResponse out;
  std::vector<double> initial;
  std::size_t rows = 0, rate_rows = 0;
  if (!r.number(out.forcing_end_s) || !r.vector(initial) || !r.vector(out.trajectory.time_s) || !r.count(rows)) {
    return std::nullopt;
  }
  const std::size_t times = out.trajectory.time_s.size();
  out.initial_state = Eigen::Map<const Eigen::VectorXd>(initial.data(), static_cast<Eigen::Index>(initial.size()));
  out.trajectory.states.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(times));
  if (!r.numbers(out.trajectory.states.data(), rows * times) || !r.count(rate_rows)) return std::nullopt;
  if (rate_rows != 0 && 2 * rate_rows != rows) return std::nullopt;
  Eigen::MatrixXd accelerations(static_cast<Eigen::Index>(rate_rows), rate_rows == 0 ? 0 : static_cast<Eigen::Index>(times));
  if (!r.numbers(accelerations.data(), static_cast<std::size_t>(accelerations.size())) || !r.done()) return std::nullopt;
  if (rate_rows > 0) {
    const auto n = static_cast<Eigen::Index>(rate_rows);
    out.trajectory.rates.resize(2 * n, static_cast<Eigen::Index>(times));
    out.trajectory.rates.topRows(n) = out.trajectory.states.bottomRows(n);
    out.trajectory.rates.bottomRows(n) = accelerations;
  }
  return out;
}

std::string encode_growth_series(const aero::GrowthSeries& s) {
  Writer w;
  w.numbers(s.normal_force.data(), s.normal_force.size());
  w.numbers(s.moment.data(), s.moment.size());
  w.count(s.modal.size());
  for (const auto& q : s.modal) w.numbers(q.data(), q.size());
  return w.take();
}

std::optional<aero::GrowthSeries> decode_growth_series(std::string_view bytes) {
  Reader r(bytes);
  aero::GrowthSeries s;
  std::size_t modes = 0;
  if (!r.vector(s.normal_force) || !r.vector(s.moment) || !r.count(modes)) return std::nullopt;
  s.modal.resize(modes);
  for (auto& q : s.modal) {
    if (!r.vector(q)) return std::nullopt;
  }
  if (!r.done()) return std::nullopt;
  return s;
}

dynamics::GustEntryResponse cached_gust_entry_response(JobContext& context, const json& band_material,
                                                       aero::Representation representation, aero::WindInput input,
                                                       const dynamics::GustEntryOptions& settings,
                                                       const std::function<dynamics::GustEntryResponse()>& compute) {
  // Without a cache the lookup is a miss whatever the key: no key material, no encoding.
  const std::string material = !context.has_cache() ? std::string()
                               : json{{"version", kKernelCacheVersion},
                                    {"what", "gust_entry_response"},
                                    {"vehicle", band_material},
                                    {"representation", aero::representation_code(representation)},
                                    {"input", input == aero::WindInput::Impulse ? "impulse" : "step"},
                                    {"settings", settings_material(settings)}}
                                   .dump();
  return cached_or_computed("gust_entry_response", context, material, compute, decode_gust_entry_response,
                            encode_gust_entry_response);
}

BandKernelSize band_kernel_size(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                const dynamics::GustEntryOptions& settings) {
  const double states = 2.0 * static_cast<double>(dynamics::model_outline(band).size());
  double segments = 0.0;
  for (const auto& seg : vehicle.body.segments()) segments += seg.carries_wind_force() ? 1.0 : 0.0;
  double stations = 0.0;
  for (const auto& mode : band.bending_modes) stations += static_cast<double>(mode.shape.stations_m().size());
  BandKernelSize size;
  size.steps = settings.integration_steps();
  // A propagation of the 2n states per step (about 4.4 (1 + (2n)^2 / 500) units with the
  // forcing); the lifting segments' onsets and regions, fitted on 50-800 segments as
  // 2,200 n + 11 n^2 units and taken as 5,000 n + 30 n^2 (1,000 segments: 10 s for three
  // representations); the mode fits over the shape stations.
  size.work = 4.4 * size.steps * (1.0 + states * states / 500.0) + 5000.0 * segments + 30.0 * segments * segments +
              2.0 * stations * (segments + 1.0);
  // The trajectory (time, states and rates at every step), the integrator's stages and the
  // encoding: about five copies of the states at every step (rk4-paper refinement 10: 18 MB).
  size.memory_bytes = size.steps * (states + 1.0) * 8.0 * 5.0;
  return size;
}

BandKernelSize band_kernel_size(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band, double duration_s) {
  auto settings = response::WindResponseOptions{}.kernel;
  settings.duration_s = 10.0 * std::ceil((duration_s + 1e-9) / 10.0);
  return band_kernel_size(vehicle, band, settings);
}

response::ImpulseResponses cached_band_impulse_responses(JobContext& context, const vehicle::Vehicle& vehicle,
                                                         const vehicle::VehicleBand& band,
                                                         const std::vector<aero::Representation>& reps,
                                                         double duration_s,
                                                         const dynamics::GustEntryOptions& kernel_settings,
                                                         const std::function<void(std::size_t)>& on_kernel) {
  auto settings = kernel_settings;
  settings.duration_s = 10.0 * std::ceil((duration_s + 1e-9) / 10.0);
  const json band_material = context.has_cache() ? band_key_material(vehicle, band) : json();
  // The model and growth functions are built only if some kernel has to be computed.
  std::optional<dynamics::SecondOrderModel> model;
  std::optional<dynamics::LinearSystem> system;
  std::optional<aero::GrowthFunctions> growth;
  std::optional<dynamics::QuadraticHoldCache> steps;  // shared by the representations computed
  response::ImpulseResponses kernels;
  for (std::size_t i = 0; i < reps.size(); ++i) {
    kernels.emplace(reps[i], cached_gust_entry_response(context, band_material, reps[i], aero::WindInput::Impulse,
                                                        settings, [&] {
                                                          if (!model) {
                                                            model = dynamics::assemble_equations_of_motion(
                                                                band, vehicle.body);
                                                            system = model->state_space();
                                                            growth = dynamics::band_growth_functions(vehicle, band);
                                                            steps.emplace(*system);
                                                          }
                                                          return dynamics::gust_entry_response(
                                                              *model, *system, *growth, reps[i],
                                                              aero::WindInput::Impulse, settings, &*steps);
                                                        }));
    if (on_kernel) on_kernel(i + 1);
  }
  return kernels;
}

response::ImpulseResponses cached_band_impulse_responses(JobContext& context, const json& /*job*/,
                                                         const vehicle::Vehicle& vehicle,
                                                         const vehicle::VehicleBand& band,
                                                         const std::vector<aero::Representation>& reps,
                                                         double duration_s,
                                                         const dynamics::GustEntryOptions& kernel_settings,
                                                         const std::function<void(std::size_t)>& on_kernel) {
  return cached_band_impulse_responses(context, vehicle, band, reps, duration_s, kernel_settings, on_kernel);
}

std::string encode_prepared_kernels(const std::vector<response::PreparedKernel>& kernels) {
  Writer w;
  w.tag(kPreparedKernelsFormat);
  w.count(kernels.size());
  for (const auto& k : kernels) {
    w.text(k.representation);
    w.text(k.coordinate);
    w.number(k.settle_time_s);
    w.number(k.instantaneous);
    w.number(k.rate_first);
    for (const auto* v : {&k.at_window, &k.re, &k.im, &k.rate_at_window, &k.rate_re, &k.rate_im}) w.numbers(*v);
  }
  return w.take();
}

std::optional<std::vector<response::PreparedKernel>> decode_prepared_kernels(std::string_view bytes) {
  Reader r(bytes);
  std::uint64_t format = 0;
  std::size_t count = 0;
  if (!r.tag(format) || format != kPreparedKernelsFormat || !r.count(count)) return std::nullopt;
  // Each kernel takes at least its 11 counts and numbers: a count beyond that is no encoding.
  if (count > bytes.size() / (11 * sizeof(double))) return std::nullopt;
  std::vector<response::PreparedKernel> kernels(count);
  for (auto& k : kernels) {
    if (!r.text(k.representation) || !r.text(k.coordinate) || !r.number(k.settle_time_s) ||
        !r.number(k.instantaneous) || !r.number(k.rate_first)) {
      return std::nullopt;
    }
    for (auto* v : {&k.at_window, &k.re, &k.im, &k.rate_at_window, &k.rate_re, &k.rate_im}) {
      if (!r.vector(*v)) return std::nullopt;
    }
  }
  if (!r.done()) return std::nullopt;
  return kernels;
}

response::BandKernelBank cached_band_kernel_bank(JobContext& context, const vehicle::Vehicle& vehicle,
                                                 const vehicle::VehicleBand& band,
                                                 const std::vector<aero::Representation>& reps,
                                                 const std::vector<std::string>& coordinates,
                                                 const response::WindResponseOptions& settings,
                                                 double start_altitude_m,
                                                 const std::function<void(std::size_t)>& on_kernel) {
  const auto grid = response::convolution_grid(band, response::band_window(band), start_altitude_m, settings.max_step_s);
  const double needed_s = static_cast<double>(grid.samples - 1) * grid.step_s;
  auto kernel_settings = settings.kernel;
  kernel_settings.duration_s = 10.0 * std::ceil((needed_s + 1e-9) / 10.0);  // as cached_band_impulse_responses
  json codes = json::array();
  for (const auto rep : reps) codes.push_back(aero::representation_code(rep));
  const std::string material = !context.has_cache() ? std::string()  // without a cache: a miss, whatever the key
                               : json{{"version", kKernelCacheVersion},
                                    {"format", kPreparedKernelsFormat},
                                    {"what", "band_kernel_bank"},
                                    {"vehicle", band_key_material(vehicle, band)},
                                    {"stations", stations_material(vehicle.stations)},
                                    {"representations", codes},
                                    {"coordinates", coordinates},
                                    {"start_altitude_m", start_altitude_m},
                                    {"max_step_s", settings.max_step_s},
                                    {"settle_fraction", settings.settle_fraction},
                                    {"kernel", settings_material(kernel_settings)}}
                                   .dump();
  if (auto bytes = context.cache_find("band_kernel_bank", material)) {
    if (auto prepared = decode_prepared_kernels(*bytes)) {
      try {
        response::BandKernelBank bank(band, settings, start_altitude_m, std::move(*prepared));
        if (on_kernel) on_kernel(reps.size());
        return bank;
      } catch (const std::invalid_argument&) {
        // Sizes that do not fit this grid: a miss, recomputed below.
      }
    }
  }
  const auto kernels =
      cached_band_impulse_responses(context, vehicle, band, reps, needed_s, settings.kernel, on_kernel);
  response::BandKernelBank bank(vehicle, band, reps, coordinates, settings, kernels, start_altitude_m);
  if (context.has_cache()) context.cache_store("band_kernel_bank", material, encode_prepared_kernels(bank.prepared()));
  return bank;
}

aero::GrowthSeries cached_growth_series(JobContext& context, const json& band_material, aero::GrowthMethod method,
                                        aero::Representation representation, aero::WindInput input, double dt_s,
                                        std::size_t samples, const std::function<aero::GrowthSeries()>& compute) {
  const std::string material = !context.has_cache() ? std::string()
                               : json{{"version", kKernelCacheVersion},
                                    {"what", "growth_series"},
                                    {"vehicle", band_material},
                                    {"method", method == aero::GrowthMethod::ClosedForm ? "closed_form" : "quadrature"},
                                    {"representation", aero::representation_code(representation)},
                                    {"input", input == aero::WindInput::Impulse ? "impulse" : "step"},
                                    {"dt_s", dt_s},
                                    {"samples", samples}}
                                   .dump();
  return cached_or_computed("growth_series", context, material, compute, decode_growth_series, encode_growth_series);
}

}  // namespace aeroresp::api
