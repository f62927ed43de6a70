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
  Layout out;
  out.beta = std::sqrt(mach * mach - 1.0);
  out.dy = planform.semispan_m / spanwise_boxes;
  out.dx = out.beta * out.dy;
  const double s = planform.semispan_m;
  out.x_origin = std::min(0.0, planform.leading_edge_x(s));
  const double x_end = std::max(planform.root_chord_m, planform.trailing_edge_x(s));
  // Counts beyond 1e9 (a Mach number within 1e-12 of 1, a vanishing semispan) are held at 1e9, so
  // that rows x columns stays a long long and every cap sees them as too many.
  const auto bounded_count = [](double n) { return !(n <= 1e9) ? 1'000'000'000LL : static_cast<long long>(n); };
  out.rows = std::max(1LL, bounded_count(std::ceil((x_end - out.x_origin) / out.dx - 1e-9)));
  // A Mach line from the tip's leading edge moves outboard one column per row.
  const long long outboard = bounded_count(std::ceil((x_end - planform.leading_edge_x(s)) / out.dx)) + 1;
  out.columns = spanwise_boxes + std::max(0LL, outboard);
  return out;
}

}  // namespace

MachBoxGridSize mach_box_grid_size(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes) {
  check_grid_inputs(planform, mach, spanwise_boxes);
  const Layout sizes = layout(planform, mach, spanwise_boxes);
  return {sizes.rows, sizes.columns};
}

MachBoxGrid make_mach_box_grid(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes) {
  check_grid_inputs(planform, mach, spanwise_boxes);
  const Layout sizes = layout(planform, mach, spanwise_boxes);
  if (sizes.rows * sizes.columns > 4'000'000) throw std::invalid_argument("Mach box grid: more than 4e6 boxes (Mach too close to 1)");
  MachBoxGrid grid;
  grid.planform = planform;
  grid.mach = mach;
  grid.beta = sizes.beta;
  grid.dy_m = sizes.dy;
  grid.dx_m = sizes.dx;
  grid.x_origin_m = sizes.x_origin;
  grid.rows = static_cast<int>(sizes.rows);
  grid.columns = static_cast<int>(sizes.columns);
  grid.region.assign(static_cast<std::size_t>(grid.rows * grid.columns), BoxRegion::Diaphragm);
  for (int j = 0; j < spanwise_boxes; ++j) {
    MachBoxStrip strip;
    strip.y_m = grid.y_center_m(j);
    strip.leading_edge_x_m = planform.leading_edge_x(strip.y_m);
    strip.trailing_edge_x_m = planform.trailing_edge_x(strip.y_m);
    for (int i = 0; i < grid.rows; ++i) {
      const double x = grid.x_center_m(i);
      BoxRegion& r = grid.region[grid.index(i, j)];
      if (x >= strip.leading_edge_x_m && x <= strip.trailing_edge_x_m) {
        r = BoxRegion::Wing;
        if (strip.first_row < 0) strip.first_row = i;
        strip.last_row = i;
      } else if (x > strip.trailing_edge_x_m) {
        r = BoxRegion::Wake;
      }
    }
    grid.strips.push_back(strip);
  }
  return grid;
}

}  // namespace aeroresp::flutter
