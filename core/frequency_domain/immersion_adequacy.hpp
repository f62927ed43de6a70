#pragma once
// When is instantaneous immersion adequate? (CR-326 §VI, recommendations 1 and 4, answered in
// the frequency domain.) Per output of a band's turbulence response: at each
// coupled mode's frequency the ratio |H_II / H_ref| and the phase of H_II against H_ref, the
// lowest grid frequency at which |H_II| and |H_ref| differ by more than `tolerance` (of |H_ref|),
// and the turbulence rms ratio sigma_II / sigma_ref. A stationary random input sees |H|^2 only,
// so instantaneous immersion "suffices" for a mode when |H_II / H_ref| is within 1 +- tolerance
// at its frequency, and for the output when the rms ratio is; the phase (penetration delays the
// forces against the flow sensor's input) and the complex difference |H_II - H_ref| / |H_ref|
// are reported beside it, since a discrete gust or a wind profile sees them too.

#include <optional>
#include <string>
#include <vector>

#include "core/frequency_domain/turbulence_response.hpp"

namespace aeroresp::response {

struct ModeAdequacy {
  std::string mode;
  double frequency_hz = 0.0;
  double magnitude_ratio = 0.0;        // |H_II| / |H_ref|
  double phase_difference_deg = 0.0;   // arg(H_II / H_ref), in (-180, 180]
  double relative_difference = 0.0;    // |H_II - H_ref| / |H_ref|
  bool suffices = false;
};

struct OutputAdequacy {
  std::string coordinate;
  std::vector<ModeAdequacy> modes;
  std::optional<double> first_difference_hz;  // nothing when they agree over the whole grid
  double rms_ratio = 0.0;
  bool suffices = false;
};

// The relative difference of |H| below which instantaneous immersion suffices.
inline constexpr double kImmersionTolerance = 0.05;

// Needs II and `reference` among the response's representations (std::invalid_argument otherwise).
std::vector<OutputAdequacy> immersion_adequacy(const BandTurbulenceResponse& response,
                                               aero::Representation reference,
                                               double tolerance = kImmersionTolerance);

}  // namespace aeroresp::response
