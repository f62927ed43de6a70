#include "core/lifting_surface/mach_box_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aeroresp::flutter {

int MachBoxGrid::wing_box_count() const {
  return static_cast<int>(std::count(region.begin(), region.end(), BoxRegion::Wing));
}

namespace {

void check_grid_inputs(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes) {
  planform.validate();
  if (!(mach > 1.0) || !std::isfinite(mach)) throw std::invalid_argument("Mach box grid: Mach must be > 1");
  if (spanwise_boxes < 2 || spanwise_boxes > 400) throw std::invalid_argument("Mach box grid: spanwise boxes must be in [2, 400]");
}

// dx, dy, the origin and the counts of rows and columns.
struct Layout {
  double beta, dx, dy, x_origin;
  long long rows, columns;
};

Layout layout(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes) {
  Layout l;
  l.beta = std::sqrt(mach * mach - 1.0);
  l.dy = planform.semispan_m / spanwise_boxes;
  l.dx = l.beta * l.dy;
  const double s = planform.semispan_m;
  l.x_origin = std::min(0.0, planform.leading_edge_x(s));
  const double x_end = std::max(planform.root_chord_m, planform.trailing_edge_x(s));
  // Counts beyond 1e9 (a Mach number within 1e-12 of 1, a vanishing semispan) are held at 1e9, so
  // that rows x columns stays a long long and every cap sees them as too many.
  const auto bounded_count = [](double n) { return !(n <= 1e9) ? 1'000'000'000LL : static_cast<long long>(n); };
  l.rows = std::max(1LL, bounded_count(std::ceil((x_end - l.x_origin) / l.dx - 1e-9)));
  // A Mach line from the tip's leading edge moves outboard one column per row.
  const long long outboard = bounded_count(std::ceil((x_end - planform.leading_edge_x(s)) / l.dx)) + 1;
  l.columns = spanwise_boxes + std::max(0LL, outboard);
  return l;
}

}  // namespace

MachBoxGridSize mach_box_grid_size(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes) {
  check_grid_inputs(planform, mach, spanwise_boxes);
  const Layout l = layout(planform, mach, spanwise_boxes);
  return {l.rows, l.columns};
}

MachBoxGrid make_mach_box_grid(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes) {
  check_grid_inputs(planform, mach, spanwise_boxes);
  const Layout l = layout(planform, mach, spanwise_boxes);
  if (l.rows * l.columns > 4'000'000) throw std::invalid_argument("Mach box grid: more than 4e6 boxes (Mach too close to 1)");
  MachBoxGrid g;
  g.planform = planform;
  g.mach = mach;
  g.beta = l.beta;
  g.dy_m = l.dy;
  g.dx_m = l.dx;
  g.x_origin_m = l.x_origin;
  g.rows = static_cast<int>(l.rows);
  g.columns = static_cast<int>(l.columns);
  g.region.assign(static_cast<std::size_t>(g.rows * g.columns), BoxRegion::Diaphragm);
  for (int j = 0; j < spanwise_boxes; ++j) {
    MachBoxStrip strip;
    strip.y_m = g.y_center_m(j);
    strip.leading_edge_x_m = planform.leading_edge_x(strip.y_m);
    strip.trailing_edge_x_m = planform.trailing_edge_x(strip.y_m);
    for (int i = 0; i < g.rows; ++i) {
      const double x = g.x_center_m(i);
      BoxRegion& r = g.region[g.index(i, j)];
      if (x >= strip.leading_edge_x_m && x <= strip.trailing_edge_x_m) {
        r = BoxRegion::Wing;
        if (strip.first_row < 0) strip.first_row = i;
        strip.last_row = i;
      } else if (x > strip.trailing_edge_x_m) {
        r = BoxRegion::Wake;
      }
    }
    g.strips.push_back(strip);
  }
  return g;
}

}  // namespace aeroresp::flutter
