#pragma once
// What a flutter solver needs around its solution: the k method's grid of reduced frequencies
// for a speed range, and what a reader of a p-k solution should be told about it (branches
// that collapsed onto one root, so that one mode and its crossings are lost, and points whose
// k iteration did not converge).

#include <utility>
#include <vector>

#include "core/flutter/flutter_solution.hpp"

namespace aeroresp::flutter {

// Reduced frequencies for the k method, descending (ascending speed), spanning the speed range
// for frequencies from a quarter of the lowest to 1.5 times the highest natural frequency:
// 2 count points, at least 50 and at most 4000, evenly spaced in log k.
std::vector<double> k_method_reduced_frequencies(const FlutterModel& model, const SpeedRange& range);

// The reduced frequencies a p-k sweep over the range can reach, for tabulating A(k): from a
// tenth of the lowest natural frequency at the top speed to twice the highest at the lowest
// speed, the top capped at k_cap. {k_min, k_max}; k_max <= k_min when the cap leaves nothing.
std::pair<double, double> pk_reduced_frequency_span(const FlutterModel& model, const SpeedRange& range, double k_cap);

// Two p-k branches that coincide (frequency to 1e-9 relative, damping to 1e-9) from a speed on.
struct CollapsedBranches {
  int first_mode = 0, second_mode = 0;  // FlutterBranch::mode, 0-based
  double from_speed_mps = 0.0;
};

struct PkDiagnostics {
  std::vector<CollapsedBranches> collapsed;
  int unconverged_points = 0;
};

PkDiagnostics diagnose_pk(const FlutterSolution& solution);

}  // namespace aeroresp::flutter
