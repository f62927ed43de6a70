#include "core/numerics/cubic_spline.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace aeroresp::numerics {
namespace {

using SplineFactorization = Eigen::SparseLU<Eigen::SparseMatrix<double>>;

// The spline's matrix depends on the knots alone, and a vehicle's mode shapes and moment tables
// share their stations (one band's modes, and every band's): the factorization of the last few
// knot sets is kept and reused. A solve with a kept factorization is the very same arithmetic as
// with a fresh one of the same matrix, so the second derivatives are bit for bit the same. Per
// thread, so nothing is shared between threads.
class SplineFactorizations {
 public:
  const SplineFactorization* find(const std::vector<double>& knots) const {
    for (const Entry& e : entries_) {
      if (e.lu && e.knots == knots) return e.lu.get();
    }
    return nullptr;
  }
  const SplineFactorization& keep(std::vector<double> knots, std::unique_ptr<SplineFactorization> lu) {
    Entry& e = entries_[next_];
    next_ = (next_ + 1) % entries_.size();
    e.knots = std::move(knots);
    e.lu = std::move(lu);
    return *e.lu;
  }

 private:
  struct Entry {
    std::vector<double> knots;
    std::unique_ptr<SplineFactorization> lu;
  };
  std::array<Entry, 4> entries_;
  std::size_t next_ = 0;
};

}  // namespace

CubicSpline::CubicSpline(std::vector<double> knots, std::vector<double> values)
    : x_(std::move(knots)), y_(std::move(values)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("spline needs at least two knots and one value per knot");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i])) {
      throw std::invalid_argument("spline knot " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(x_[i] > x_[i - 1])) {
      throw std::invalid_argument("spline knots must increase strictly (index " + std::to_string(i) + ")");
    }
  }
  m_.assign(n, 0.0);
  if (n == 2) return;  // linear

  // Second derivatives m_i from continuity of the slope at interior knots; the end rows are
  // not-a-knot (third derivative continuous across the first and last interior knots) when
  // there are four or more knots, natural (m = 0) with three.
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<int>(n));
  auto h = [&](std::size_t i) { return x_[i + 1] - x_[i]; };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    rhs[static_cast<int>(i)] = 6.0 * ((y_[i + 1] - y_[i]) / h(i) - (y_[i] - y_[i - 1]) / h(i - 1));
  }
  thread_local SplineFactorizations factorizations;
  const SplineFactorization* lu = factorizations.find(x_);
  if (lu == nullptr) {
    Eigen::SparseMatrix<double> a(static_cast<int>(n), static_cast<int>(n));
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const int r = static_cast<int>(i);
      t.emplace_back(r, r - 1, h(i - 1));
      t.emplace_back(r, r, 2.0 * (h(i - 1) + h(i)));
      t.emplace_back(r, r + 1, h(i));
    }
    if (n == 3) {
      t.emplace_back(0, 0, 1.0);
      t.emplace_back(2, 2, 1.0);
    } else {
      const int last = static_cast<int>(n) - 1;
      t.emplace_back(0, 0, h(1));
      t.emplace_back(0, 1, -(h(0) + h(1)));
      t.emplace_back(0, 2, h(0));
      t.emplace_back(last, last - 2, h(n - 2));
      t.emplace_back(last, last - 1, -(h(n - 3) + h(n - 2)));
      t.emplace_back(last, last, h(n - 3));
    }
    a.setFromTriplets(t.begin(), t.end());
    auto fresh = std::make_unique<SplineFactorization>(a);
    if (fresh->info() != Eigen::Success) throw std::invalid_argument("spline system is singular");
    lu = &factorizations.keep(x_, std::move(fresh));
  }
  const Eigen::VectorXd m = lu->solve(rhs);
  for (std::size_t i = 0; i < n; ++i) m_[i] = m[static_cast<int>(i)];
}

std::size_t CubicSpline::interval(double x) const {
  if (x <= x_.front()) return 0;
  if (x >= x_.back()) return x_.size() - 2;
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  return static_cast<std::size_t>(it - x_.begin()) - 1;
}

double CubicSpline::value(double x) const {
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
}

double CubicSpline::derivative(double x) const {
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return (y_[i + 1] - y_[i]) / h + (-(3.0 * a * a - 1.0) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * h / 6.0;
}

double CubicSpline::second_derivative(double x) const {
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return a * m_[i] + b * m_[i + 1];
}

CubicSpline::Jet CubicSpline::jet(double x) const {
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return {a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0,
          (y_[i + 1] - y_[i]) / h + (-(3.0 * a * a - 1.0) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * h / 6.0,
          a * m_[i] + b * m_[i + 1]};
}

}  // namespace aeroresp::numerics
