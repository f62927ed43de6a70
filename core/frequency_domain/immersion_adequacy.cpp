#include "core/frequency_domain/immersion_adequacy.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace aeroresp::response {

std::vector<OutputAdequacy> immersion_adequacy(const BandTurbulenceResponse& r, aero::Representation reference,
                                               double tolerance) {
  const auto ii = r.representations.find(aero::Representation::InstantaneousImmersion);
  const auto ref = r.representations.find(reference);
  if (ii == r.representations.end() || ref == r.representations.end()) {
    throw std::invalid_argument("immersion adequacy needs II and the reference representation");
  }
  std::vector<OutputAdequacy> out;
  for (std::size_t i = 0; i < r.outputs.names.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    OutputAdequacy a;
    a.coordinate = r.outputs.names[i];
    for (std::size_t m = 0; m < r.modes.size(); ++m) {
      const auto col = static_cast<Eigen::Index>(m);
      const std::complex<double> hi = ii->second.mode_response(row, col), hr = ref->second.mode_response(row, col);
      ModeAdequacy ma;
      ma.mode = r.modes[m].label;
      ma.frequency_hz = r.modes[m].frequency_hz;
      ma.magnitude_ratio = std::abs(hi) / std::abs(hr);
      ma.phase_difference_deg = std::arg(hi / hr) * 180.0 / std::numbers::pi;
      ma.relative_difference = std::abs(hi - hr) / std::abs(hr);
      ma.suffices = std::abs(ma.magnitude_ratio - 1.0) <= tolerance;
      a.modes.push_back(std::move(ma));
    }
    for (std::size_t k = 0; k < r.frequency_hz.size(); ++k) {
      const auto col = static_cast<Eigen::Index>(k);
      const auto hi = ii->second.frequency_response(row, col), hr = ref->second.frequency_response(row, col);
      if (std::abs(std::abs(hi) - std::abs(hr)) > tolerance * std::abs(hr)) {
        a.first_difference_hz = r.frequency_hz[k];
        break;
      }
    }
    a.rms_ratio = ii->second.statistics[i].rms / ref->second.statistics[i].rms;
    a.suffices = std::abs(a.rms_ratio - 1.0) <= tolerance;
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace aeroresp::response
