// Signed distance of every grid node to one cutting surface: exact closest points in a band
// around the surface, signs elsewhere by flooding the grid from the band (no query per node).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/grid.h"
#include "core/surface_query.h"

namespace hexcut {

struct GridField {
  // Signed distance per grid node (negative inside / behind the surface). Exact where
  // |sdf| < band; elsewhere +-band with the right sign.
  std::vector<double> sdf;
  double band = 0;
};

// The trilinear value of `field` at the centre of the cell whose first corner is node n0 (its
// corners at n0 + GridSpec::cell_corner_offsets()).
inline double cell_centre_value(const GridField& field, int32_t n0,
                                const std::array<int32_t, 8>& corner_offset) {
  double sum = 0;
  for (int32_t off : corner_offset) sum += field.sdf[n0 + off];
  return sum / 8;
}

// `band` must be at least the cell diagonal, so that every grid edge the surface crosses has
// both end nodes in the band; then flooding the rest never crosses the surface.
GridField compute_grid_field(const GridSpec& grid, const SurfaceQuery& surface, double band);

}  // namespace hexcut
