#include "core/lifting_surface/mach_box_lifting_surface.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "core/lifting_surface/mach_box_influence.hpp"

namespace aeroresp::flutter {
namespace {

using cd = std::complex<double>;

// The trailing-edge potential from the strip's last wing boxes: linear through the last two
// centres (exact for the two-dimensional steady phi ~ x), or from the leading edge (phi = 0)
// through a single centre, its gain capped where the centre sits very near the leading edge.
Eigen::RowVectorXcd trailing_edge_potential(const MachBoxGrid& grid, const MachBoxStrip& s, const Eigen::MatrixXcd& phi,
                                            int column) {
  if (s.first_row < 0) return Eigen::RowVectorXcd::Zero(phi.cols());
  const double x_last = grid.x_center_m(s.last_row);
  const Eigen::RowVectorXcd last = phi.row(grid.index(s.last_row, column));
  if (s.last_row > s.first_row) {
    const Eigen::RowVectorXcd previous = phi.row(grid.index(s.last_row - 1, column));
    return last + ((s.trailing_edge_x_m - x_last) / grid.dx_m) * (last - previous);
  }
  const double gain = std::min(3.0, (s.trailing_edge_x_m - s.leading_edge_x_m) /
                                        std::max(1e-300, x_last - s.leading_edge_x_m));
  return gain * last;
}

}  // namespace

std::vector<PlanformMode> rigid_plunge_and_pitch(double pitch_axis_x_m) {
  return {[](double, double) { return SurfaceDeflection{1.0, 0.0}; },
          [pitch_axis_x_m](double x, double) { return SurfaceDeflection{x - pitch_axis_x_m, 1.0}; }};
}

MachBoxLiftingSurface::MachBoxLiftingSurface(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes)
    : grid_(make_mach_box_grid(planform, mach, spanwise_boxes)) {
  wing_slot_.assign(static_cast<std::size_t>(grid_.box_count()), -1);
  for (int b = 0; b < grid_.box_count(); ++b) {
    if (grid_.region[b] == BoxRegion::Wing) {
      wing_slot_[b] = static_cast<int>(wing_boxes_.size());
      wing_boxes_.push_back(b);
    }
  }
}

std::vector<double> MachBoxLiftingSurface::strip_nodes(int strip) const {
  const MachBoxStrip& s = grid_.strips.at(static_cast<std::size_t>(strip));
  std::vector<double> x{s.leading_edge_x_m};
  if (s.first_row >= 0) {
    for (int i = s.first_row; i <= s.last_row; ++i) x.push_back(grid_.x_center_m(i));
  }
  x.push_back(s.trailing_edge_x_m);
  return x;
}

SampledModes MachBoxLiftingSurface::sample(const std::vector<PlanformMode>& modes) const {
  SampledModes out;
  out.count = static_cast<int>(modes.size());
  const int n = out.count;
  out.center_w.resize(static_cast<Eigen::Index>(wing_boxes_.size()), n);
  out.center_w_x.resizeLike(out.center_w);
  for (std::size_t b = 0; b < wing_boxes_.size(); ++b) {
    const int row = wing_boxes_[b] / grid_.columns, column = wing_boxes_[b] % grid_.columns;
    for (int j = 0; j < n; ++j) {
      const SurfaceDeflection d = modes[j](grid_.x_center_m(row), grid_.y_center_m(column));
      out.center_w(static_cast<Eigen::Index>(b), j) = d.w;
      out.center_w_x(static_cast<Eigen::Index>(b), j) = d.w_x;
    }
  }
  for (std::size_t s = 0; s < grid_.strips.size(); ++s) {
    const std::vector<double> x = strip_nodes(static_cast<int>(s));
    Eigen::MatrixXd w(static_cast<Eigen::Index>(x.size()), n), w_x(static_cast<Eigen::Index>(x.size()), n);
    for (std::size_t p = 0; p < x.size(); ++p) {
      for (int j = 0; j < n; ++j) {
        const SurfaceDeflection d = modes[j](x[p], grid_.strips[s].y_m);
        w(static_cast<Eigen::Index>(p), j) = d.w;
        w_x(static_cast<Eigen::Index>(p), j) = d.w_x;
      }
    }
    out.node_w.push_back(std::move(w));
    out.node_w_x.push_back(std::move(w_x));
  }
  return out;
}

namespace {

// A box's motions side by side, boxes in grid order.
using UpwashRows = Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Upwash W/U = -(i omega w + dw/dx) on the wing boxes; zero elsewhere until the march solves it.
UpwashRows wing_upwash(const MachBoxGrid& grid, const std::vector<int>& wing_boxes, const SampledModes& modes, cd i_omega) {
  UpwashRows upwash = UpwashRows::Zero(grid.box_count(), modes.count);
  for (std::size_t b = 0; b < wing_boxes.size(); ++b) {
    const auto e = static_cast<Eigen::Index>(b);
    upwash.row(wing_boxes[b]) = -(i_omega * modes.center_w.row(e).cast<cd>() + modes.center_w_x.row(e).cast<cd>());
  }
  return upwash;
}

// The columns of each row whose upwash is not zero so far (wing boxes and the disturbed
// diaphragm and wake boxes); the rest of the grid is undisturbed and is skipped as a source.
struct SourceColumns {
  std::vector<int> first, last;
  void add(int row, int column) {
    first[row] = std::min(first[row], column);
    last[row] = std::max(last[row], column);
  }
};

// The influence at box (row, column) of the sources in its forward Mach cone: rows up to this
// one, |column offset| <= row offset, and the mirrored half's boxes at offset column + source + 1.
void mach_cone_sum(const MachBoxGrid& grid, const Eigen::MatrixXcd& table, const UpwashRows& upwash,
                   const SourceColumns& sources, int row, int column, Eigen::RowVectorXcd& sum) {
  const auto n = static_cast<int>(upwash.cols());
  sum.setZero();
  for (int source_row = 0; source_row <= row; ++source_row) {
    const int m = row - source_row;
    const int lo = std::max(sources.first[source_row], column - m);
    const int hi = std::min(sources.last[source_row], column + m);
    for (int sc = lo; sc <= hi; ++sc) {
      const int mirrored = column + sc + 1;
      const cd c = table(m, std::abs(column - sc)) + (mirrored <= m ? table(m, mirrored) : cd(0.0));
      const cd* w = upwash.data() + static_cast<std::ptrdiff_t>(grid.index(source_row, sc)) * n;
      for (int j = 0; j < n; ++j) sum(j) += c * w[j];
    }
  }
}

// Marches the grid row by row: the potential of every wing box from its Mach cone, and off the
// wing the upwash that gives the prescribed potential (zero on the diaphragm, the trailing
// edge's carried downstream in the wake). Fills out.potential and out.strip_potential_te.
void march_potential(const MachBoxGrid& grid, const Eigen::MatrixXcd& table, double scale, cd i_omega, UpwashRows& upwash,
                     LiftingSurfaceSolution& out) {
  const int n = static_cast<int>(upwash.cols()), columns = grid.columns;
  out.potential = Eigen::MatrixXcd::Zero(grid.box_count(), n);
  out.strip_potential_te = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(grid.strips.size()), n);
  std::vector<bool> te_known(grid.strips.size(), false);
  SourceColumns sources{std::vector<int>(static_cast<std::size_t>(grid.rows), columns),
                        std::vector<int>(static_cast<std::size_t>(grid.rows), -1)};
  Eigen::RowVectorXcd sum(n);
  int reach = -1;  // the outermost column a disturbance can have reached (one column per row)
  for (int row = 0; row < grid.rows; ++row) {
    if (row > 0) reach = std::max(reach, sources.last[row - 1]) + 1;
    for (int column = 0; column < columns; ++column) {
      const int r = grid.index(row, column);
      const BoxRegion region = grid.region[r];
      if (column > reach && region != BoxRegion::Wing && region != BoxRegion::Wake) continue;
      if (region == BoxRegion::Wing) sources.add(row, column);
      mach_cone_sum(grid, table, upwash, sources, row, column, sum);
      if (region == BoxRegion::Wing) {
        out.potential.row(r) = scale * sum;
        continue;
      }
      // Off the wing the potential is prescribed and the box's own upwash is the unknown
      // (its own contribution is table(0, 0) times it; sum holds it as zero so far).
      Eigen::RowVectorXcd target = Eigen::RowVectorXcd::Zero(n);
      if (region == BoxRegion::Wake) {
        const MachBoxStrip& s = grid.strips[static_cast<std::size_t>(column)];
        if (!te_known[column]) {
          out.strip_potential_te.row(column) = trailing_edge_potential(grid, s, out.potential, column);
          te_known[column] = true;
        }
        target = out.strip_potential_te.row(column) * std::exp(-i_omega * (grid.x_center_m(row) - s.trailing_edge_x_m));
      }
      upwash.row(r) = (target / scale - sum) / table(0, 0);
      out.potential.row(r) = target;
      if (upwash.row(r).cwiseAbs().maxCoeff() > 0.0) sources.add(row, column);
    }
  }
  for (std::size_t s = 0; s < grid.strips.size(); ++s) {
    if (!te_known[s]) out.strip_potential_te.row(static_cast<Eigen::Index>(s)) =
                          trailing_edge_potential(grid, grid.strips[s], out.potential, static_cast<int>(s));
  }
}

// One strip's generalized forces Q_ij: F_i = -2 rho Int [ i omega phi w_i + U phi_x w_i ] dA,
// by parts along the strip (phi = 0 at the leading edge): Int phi_x w_i dx = phi_te w_i(te) -
// Int phi w_i,x dx, and the chord integrals by the trapezoidal rule through the nodes `x`.
Eigen::MatrixXcd strip_generalized_forces(const MachBoxGrid& grid, std::size_t s, const std::vector<double>& x,
                                          const Eigen::MatrixXd& w, const Eigen::MatrixXd& w_x,
                                          const LiftingSurfaceSolution& out, cd i_omega,
                                          const LocalPistonThickness& thickness) {
  const MachBoxStrip& strip = grid.strips[s];
  const auto n = out.potential.cols();
  const auto nodes = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(nodes, n);
  if (strip.first_row >= 0) {
    for (int i = strip.first_row; i <= strip.last_row; ++i)
      phi.row(i - strip.first_row + 1) = out.potential.row(grid.index(i, static_cast<int>(s)));
  }
  phi.row(nodes - 1) = out.strip_potential_te.row(static_cast<Eigen::Index>(s));
  // The local piston factor f(x) = 1 + kappa dz_t/dx of the thickness (1 for the flat plate):
  // Int f (i omega phi + phi_x) w dx = i omega Int f phi w + f_te phi_te w_te - Int f phi w_x
  //   + (f_front - f_aft) phi(x_r) w(x_r), the last term from f's step at the ridge x_r.
  const double chord = strip.trailing_edge_x_m - strip.leading_edge_x_m;
  const double kappa = 0.5 * (thickness.gamma + 1.0) * grid.mach;
  const double r = thickness.ridge_chord_fraction;
  const bool thick = thickness.thickness_ratio > 0.0 && chord > 0.0;
  const double f_front = thick ? 1.0 + kappa * thickness.thickness_ratio / (2.0 * r) : 1.0;
  const double f_aft = thick ? 1.0 - kappa * thickness.thickness_ratio / (2.0 * (1.0 - r)) : 1.0;
  const double x_ridge = strip.leading_edge_x_m + r * chord;
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nodes);  // trapezoidal weights, times f
  for (Eigen::Index p = 0; p + 1 < nodes; ++p) {
    const double h = 0.5 * (x[p + 1] - x[p]);
    const double f = 0.5 * (x[p] + x[p + 1]) < x_ridge ? f_front : f_aft;
    weight(p) += h * f;
    weight(p + 1) += h * f;
  }
  const Eigen::MatrixXcd with_shape = w.transpose().cast<cd>() * weight.asDiagonal() * phi;
  const Eigen::MatrixXcd with_slope = w_x.transpose().cast<cd>() * weight.asDiagonal() * phi;
  Eigen::MatrixXcd boundary = f_aft * w.row(nodes - 1).transpose().cast<cd>() * phi.row(nodes - 1);
  if (thick) {
    Eigen::Index p = 0;
    while (p + 2 < nodes && x[p + 1] < x_ridge) ++p;
    const double t = std::clamp((x_ridge - x[p]) / std::max(1e-300, x[p + 1] - x[p]), 0.0, 1.0);
    const Eigen::RowVectorXcd phi_r = (1.0 - t) * phi.row(p) + t * phi.row(p + 1);
    const Eigen::RowVectorXd w_r = (1.0 - t) * w.row(p) + t * w.row(p + 1);
    boundary += (f_front - f_aft) * w_r.transpose().cast<cd>() * phi_r;
  }
  return (-4.0 * grid.dy_m) * (i_omega * with_shape + boundary - with_slope);
}

}  // namespace

LiftingSurfaceSolution MachBoxLiftingSurface::solve(const SampledModes& modes, double omega,
                                                    const LocalPistonThickness& thickness) const {
  if (!(omega >= 0.0) || !std::isfinite(omega)) throw std::invalid_argument("lifting surface: omega/U must be >= 0");
  if (modes.center_w.rows() != static_cast<Eigen::Index>(wing_boxes_.size()))
    throw std::invalid_argument("lifting surface: modes were sampled on another grid");
  const cd i_omega(0.0, omega);
  const double scaled_frequency = omega * grid_.mach * grid_.mach / (grid_.beta * grid_.beta) * grid_.dx_m;
  const Eigen::MatrixXcd table = mach_box_influence(grid_.rows, 2 * grid_.columns, scaled_frequency, grid_.mach);
  const double scale = -grid_.dx_m / (std::numbers::pi * grid_.beta);

  UpwashRows upwash = wing_upwash(grid_, wing_boxes_, modes, i_omega);
  LiftingSurfaceSolution out;
  march_potential(grid_, table, scale, i_omega, upwash, out);
  out.Q = Eigen::MatrixXcd::Zero(modes.count, modes.count);
  for (std::size_t s = 0; s < grid_.strips.size(); ++s) {
    Eigen::MatrixXcd q = strip_generalized_forces(grid_, s, strip_nodes(static_cast<int>(s)), modes.node_w[s],
                                                  modes.node_w_x[s], out, i_omega, thickness);
    out.Q += q;
    out.strip_Q.push_back(std::move(q));
  }
  return out;
}

Eigen::VectorXcd MachBoxLiftingSurface::pressure_jump(const LiftingSurfaceSolution& solution, int motion,
                                                      double omega) const {
  Eigen::VectorXcd dcp = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(wing_boxes_.size()));
  const cd i_omega(0.0, omega);
  for (std::size_t s = 0; s < grid_.strips.size(); ++s) {
    const MachBoxStrip& strip = grid_.strips[s];
    if (strip.first_row < 0) continue;
    const std::vector<double> x = strip_nodes(static_cast<int>(s));
    std::vector<cd> phi(x.size(), 0.0);
    for (int i = strip.first_row; i <= strip.last_row; ++i)
      phi[static_cast<std::size_t>(i - strip.first_row + 1)] = solution.potential(grid_.index(i, static_cast<int>(s)), motion);
    phi.back() = solution.strip_potential_te(static_cast<Eigen::Index>(s), motion);
    for (std::size_t p = 1; p + 1 < x.size(); ++p) {
      const cd slope = (phi[p + 1] - phi[p - 1]) / (x[p + 1] - x[p - 1]);
      const int box = grid_.index(strip.first_row + static_cast<int>(p) - 1, static_cast<int>(s));
      dcp(wing_slot_[box]) = 4.0 * (i_omega * phi[p] + slope);
    }
  }
  return dcp;
}

}  // namespace aeroresp::flutter
