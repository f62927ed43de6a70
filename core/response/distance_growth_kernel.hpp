#pragma once
// The generalized wind forces N, M, Q_m on a body flying into a wind given against altitude,
// with the penetration and the growth of lift following the distance the vehicle has travelled
// (CR-326 §III.B: a station x aft of the nose meets the air the nose met x metres earlier;
// lift grows over a distance of order M R). In vertical flight the distance travelled is the
// altitude gained, so with sigma the distance behind the nose's present altitude s,
//
//     u(s) = int_0^inf K(sigma) W(s - sigma) d sigma,   K(sigma) = N_i(sigma / U) / U,
//
// N_i the impulsive growth functions of the flight condition (Mach, U, q, modes). The step
// growth functions are K's integral, K1(sigma) = N_s(sigma / U), and the ramp's are K1's,
// K2(sigma) = int_0^sigma K1 = sigma K1 - S1 with S1 = int_0^sigma sigma' K(sigma') d sigma'.
// A wind that is linear between the table's altitudes (slope g_i above altitude a_i) is, from
// the lowest altitude the kernel reaches, a value and a slope there plus a ramp starting at
// every table node with the change of slope; so, exactly for that wind,
//
//     u(s) = W(b) K1(s - b) + g(b) K2(s - b) + sum_{b < a_i < s} (g_i - g_{i-1}) K2(s - a_i),
//
// b = max(record start, s - reach): no quadrature of the wind, and one kernel evaluation per
// table node within the kernel's reach. K1 and S1 are tabulated once, on nodes at every
// penetration event and lift-growth onset, and interpolated by cubic Hermite (their
// derivatives K and sigma K are known on both sides of each node); K2 = sigma K1 - S1 is
// then a quartic on each node interval, kept as its coefficients. The wind is zero below
// `start_m` (the record starts there: a wind switched on at the start, as a band's record
// starts at its table's lowest altitude).
//
// II (instantaneous immersion) has no penetration: u(s) = N_inf W(s) (CR-326 II-69 to II-71).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/aero/growth_functions.hpp"
#include "core/wind/wind_profile.hpp"

namespace aeroresp::response {

class DistanceGrowthKernel {
 public:
  // `tolerance`: the kernel is cut where the lift growth's tail has fallen below it.
  DistanceGrowthKernel(const aero::GrowthFunctions& growth, aero::Representation representation,
                       double tolerance = 1e-9);

  // Where earlier evaluations found each wind-table node among the kernel's nodes (sigma =
  // s - altitude of the node). The forces at nearby altitudes (consecutive stages of a time
  // step move s by a metre or so) find each node's interval a step or two from there, instead
  // of searching. One per kernel and wind table; the values do not depend on it.
  struct SearchHints {
    std::vector<std::size_t> interval;  // per wind-table node, then one for the record's start
  };

  // N, M, Q_1..Q_n (2 + modes values) at nose altitude s_m, into `out`. Throws
  // std::out_of_range when s_m lies above the wind table.
  void forces(const wind::WindProfile& wind, double start_m, double s_m, Eigen::Ref<Eigen::VectorXd> out,
              SearchHints* hints = nullptr) const;

  std::size_t force_count() const { return static_cast<std::size_t>(steady_.size()); }
  double reach_m() const { return reach_m_; }  // sigma beyond which K is cut
  std::size_t nodes() const { return sigma_.size(); }

 private:
  // The node interval [sigma_j, sigma_j+1) holding sigma (0 < sigma < the last node), walked
  // to from `hint` (a node interval near sigma's; none: a binary search), which is set to it.
  std::size_t interval_of(double sigma, std::size_t& hint) const;
  // K1 at sigma (>= 0) into k1.
  void step_at(double sigma, double* __restrict k1, std::size_t& hint) const;
  // K2 at sigma (>= 0), times `weight`, added to `sum`.
  void add_ramp_at(double sigma, double weight, double* __restrict sum, std::size_t& hint) const;

  bool immersion_ = false;
  Eigen::VectorXd steady_;
  std::vector<double> sigma_;
  Eigen::MatrixXd k1_, k_right_, k_left_;  // forces x nodes
  // K2 on node interval j as sum_k c_k t^k, t = (sigma - sigma_j) / (sigma_j+1 - sigma_j):
  // c_k of force f at [(5 j + k) forces + f]; beyond the last node K2 = sigma K1 - S1 there.
  std::vector<double> ramp_;
  Eigen::VectorXd k1_end_, s1_end_;
  double reach_m_ = 0.0;
};

}  // namespace aeroresp::response
