// The sun sweep map (see sun_sweep.h). A ray leaving cell B at a height >=
// the terrain's lowest point stays below its top for a horizontal run of at
// most reach = (max - min) / tan(elevation); on the way it only crosses cells
// within sqrt(2) cells (the half diagonals of both) of the run from B's
// centre. It can meet cell T only if it starts below T's highest corner
// minus the rise over the shortest run from B to T.
#include "engine/sim/sun_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <mutex>
#include <utility>

namespace nadir::sim {
namespace {

struct Offset {
  int dj, di;
  double drop_m;  // the least rise of the ray before it reaches that cell
};

// The cells a ray from cell (0, 0) can cross before it is above the
// terrain's top: within sqrt(2) cells of the run from the centre.
std::vector<Offset> sweep_offsets(const Eigen::Vector3d& sun, double reach_cells, double cell_m) {
  const double horiz = std::hypot(sun.x(), sun.y());
  const double ux = horiz > 0 ? sun.x() / horiz : 0, uy = horiz > 0 ? sun.y() / horiz : 0;
  const double rise_per_m = horiz > 1e-12 ? sun.z() / horiz : 0;
  std::vector<Offset> offsets;
  const int lo_j = int(std::floor(std::min(0.0, reach_cells * ux))) - 2;
  const int hi_j = int(std::ceil(std::max(0.0, reach_cells * ux))) + 2;
  const int lo_i = int(std::floor(std::min(0.0, reach_cells * uy))) - 2;
  const int hi_i = int(std::ceil(std::max(0.0, reach_cells * uy))) + 2;
  for (int di = lo_i; di <= hi_i; ++di)
    for (int dj = lo_j; dj <= hi_j; ++dj) {
      const double along = std::clamp(dj * ux + di * uy, 0.0, reach_cells);
      if (std::hypot(dj - along * ux, di - along * uy) > std::sqrt(2.0) + 1e-9) continue;
      // Nearest approach along the sun between the two squares: centre
      // distance minus both squares' half extents along the direction.
      const double run_m =
          std::max(0.0, cell_m * (dj * ux + di * uy - std::abs(ux) - std::abs(uy)));
      offsets.push_back({dj, di, run_m * rise_per_m});
    }
  return offsets;
}

std::shared_ptr<SunSweep> build(const Terrain& terrain, const Eigen::Vector3d& sun) {
  const Terrain::Grid g = terrain.grid();
  auto s = std::make_shared<SunSweep>();
  s->blocks_x = g.nx - 1;  // one block per cell
  s->blocks_y = g.ny - 1;
  const double reach = (terrain.max_height_m() - terrain.min_height_m()) *
                       std::hypot(sun.x(), sun.y()) / sun.z() / g.cell_m;
  const std::vector<Offset> offsets = sweep_offsets(sun, reach, g.cell_m);
  int pad = 0;
  for (const Offset& o : offsets) pad = std::max({pad, std::abs(o.dj), std::abs(o.di)});
  // Highest corner of each cell, in a frame of -inf cells so the offsets
  // need no bounds checks.
  const int wx = s->blocks_x + 2 * pad, wy = s->blocks_y + 2 * pad;
  std::vector<float> cell_max(size_t(wx) * wy, -std::numeric_limits<float>::infinity());
  for (int i = 0; i + 1 < g.ny; ++i) {
    const float* r0 = g.h + size_t(i) * g.nx;
    const float* r1 = r0 + g.nx;
    float* out = cell_max.data() + size_t(i + pad) * wx + pad;
    for (int j = 0; j + 1 < g.nx; ++j)
      out[j] = std::max(std::max(r0[j], r0[j + 1]), std::max(r1[j], r1[j + 1]));
  }
  // Offset by offset over whole rows (vectorisable), in float: rounding is
  // covered by the margin added at the end.
  constexpr float kMargin_m = 1e-6f;
  s->clear.assign(size_t(s->blocks_x) * s->blocks_y, -std::numeric_limits<float>::infinity());
  for (const Offset& o : offsets) {
    const float drop = float(o.drop_m);
    for (int i = 0; i < s->blocks_y; ++i) {
      const float* src = cell_max.data() + size_t(i + pad + o.di) * wx + size_t(pad + o.dj);
      float* dst = s->clear.data() + size_t(i) * s->blocks_x;
      for (int j = 0; j < s->blocks_x; ++j) dst[j] = std::max(dst[j], src[j] - drop);
    }
  }
  for (float& c : s->clear) c += kMargin_m;
  return s;
}

struct Entry {
  std::weak_ptr<const Terrain> terrain;
  Eigen::Vector3d sun;
  std::shared_ptr<const SunSweep> sweep;
};

}  // namespace

std::shared_ptr<const SunSweep> sun_sweep(const std::shared_ptr<const Terrain>& terrain,
                                          const Eigen::Vector3d& sun) {
  if (!terrain || !terrain->grid().h || !(sun.z() > 1e-6)) return nullptr;
  // A few terrains live at a time (a mission's, an experiment's); ownership,
  // not the address, identifies one (a freed terrain's entry just expires).
  static std::mutex mutex;
  static std::vector<Entry> cache;
  std::lock_guard<std::mutex> lock(mutex);
  std::erase_if(cache, [](const Entry& e) { return e.terrain.expired(); });
  for (const Entry& e : cache)
    if (!e.terrain.owner_before(terrain) && !terrain.owner_before(e.terrain) && e.sun == sun)
      return e.sweep;
  std::shared_ptr<const SunSweep> s = build(*terrain, sun);
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.push_back({terrain, sun, s});
  return s;
}

}  // namespace nadir::sim
