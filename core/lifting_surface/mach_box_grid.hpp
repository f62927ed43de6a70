#pragma once
// The characteristic-box grid of the supersonic Mach box method (Pines, Dugundji & Neuringer
// 1955; Zartarian & Hsu 1956; docs/physics/lifting-surface.md): boxes dx by dy with
// dx = beta dy, aligned with the root (y = 0) and the tip (y = s, dy = s / spanwise_boxes)
// and starting at the most forward leading-edge point. A box belongs to the region its centre
// lies in:
//   wing       on the planform: the upwash is given by the motion;
//   diaphragm  off the planform and off its wake, beside a subsonic side edge or ahead of a
//              subsonic leading edge: the potential is zero (it is odd in z and continuous
//              there), which fixes the box's unknown upwash;
//   wake       behind the trailing edge: no pressure jump, so the potential is the trailing
//              edge's convected downstream, phi = phi_te e^{-i omega (x - x_te)/U}.
// Columns extend outboard of the tip as far as the Mach line from the tip's leading edge can
// reach before the last trailing-edge point; beyond it the flow is undisturbed.

#include <vector>

#include "core/flutter/trapezoidal_planform.hpp"

namespace aeroresp::flutter {

enum class BoxRegion { Wing, Diaphragm, Wake };

// One spanwise strip of the half wing (one column of boxes inside the span).
struct MachBoxStrip {
  double y_m = 0.0;       // strip centre
  double leading_edge_x_m = 0.0;
  double trailing_edge_x_m = 0.0;
  int first_row = -1;     // wing boxes of the strip: rows first_row..last_row (-1: none)
  int last_row = -1;
};

struct MachBoxGrid {
  TrapezoidalPlanform planform;
  double mach = 0.0;
  double beta = 0.0;
  double dx_m = 0.0, dy_m = 0.0;
  double x_origin_m = 0.0;  // forward edge of row 0
  int rows = 0;
  int columns = 0;          // strips (the first spanwise_boxes) and diaphragm columns outboard
  std::vector<BoxRegion> region;  // row-major: index row * columns + column
  std::vector<MachBoxStrip> strips;

  int index(int row, int column) const { return row * columns + column; }
  double x_center_m(int row) const { return x_origin_m + (row + 0.5) * dx_m; }
  double y_center_m(int column) const { return (column + 0.5) * dy_m; }
  int box_count() const { return rows * columns; }
  int wing_box_count() const;
};

// Rows and columns the grid would have (nothing allocated), to bound a job's cost first.
struct MachBoxGridSize {
  long long rows = 0, columns = 0;
  long long boxes() const { return rows * columns; }
};
MachBoxGridSize mach_box_grid_size(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes);

// Throws std::invalid_argument for an invalid planform, mach <= 1 or spanwise_boxes outside
// [2, 400].
MachBoxGrid make_mach_box_grid(const TrapezoidalPlanform& planform, double mach, int spanwise_boxes);

}  // namespace aeroresp::flutter
