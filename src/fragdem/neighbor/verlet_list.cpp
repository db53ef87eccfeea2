#include "fragdem/neighbor/verlet_list.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fragdem::neighbor {

bool HistoryColumns::active(std::size_t k) const {
  const double* h = of(k);
  for (std::size_t c = 0; c < stride; ++c)
    if (h[c] != 0.0) return true;
  return false;
}

const double* KeyedHistory::find(std::uint64_t key) const {
  const auto it = std::lower_bound(keys.begin(), keys.end(), key);
  if (it == keys.end() || *it != key) return nullptr;
  return values.data() + static_cast<std::size_t>(it - keys.begin()) * stride;
}

void KeyedHistory::sort() {
  // (key, entry) pairs sorted in place, then the values gathered: the keys are compared in
  // contiguous memory, not through an index.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(keys.size());
  bool sorted = true;
  for (std::size_t e = 0; e < keys.size(); ++e) {
    order[e] = {keys[e], static_cast<std::uint32_t>(e)};
    sorted = sorted && (e == 0 || keys[e - 1] < keys[e]);
  }
  if (sorted) return;
  std::sort(order.begin(), order.end());
  std::vector<double> v(values.size());
  for (std::size_t e = 0; e < order.size(); ++e) {
    keys[e] = order[e].first;
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(order[e].second * stride), stride,
                v.begin() + static_cast<std::ptrdiff_t>(e * stride));
  }
  values = std::move(v);
}

static std::vector<double> restrided(const std::vector<double>& values, std::size_t from,
                                     std::size_t to) {
  const std::size_t n = from ? values.size() / from : 0;
  std::vector<double> out(n * to, 0.0);
  for (std::size_t e = 0; e < n; ++e)
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(e * from), std::min(from, to),
                out.begin() + static_cast<std::ptrdiff_t>(e * to));
  return out;
}

void KeyedHistory::restride(std::size_t to) {
  values = restrided(values, stride, to);
  stride = to;
}

void VerletList::set_history_stride(std::size_t stride) {
  for (HistoryColumns* h : {&pairs.history, &wall_pairs.history}) {
    if (h->stride == stride) continue;
    h->values = restrided(h->values, h->stride, stride);
    h->stride = stride;
  }
  pending_pairs_.restride(stride);
  pending_walls_.restride(stride);
}

KeyedHistory VerletList::pair_history(const world::ParticleStore& p) const {
  KeyedHistory h;
  h.stride = pairs.history.stride;
  const std::size_t n = pairs.offset.empty() ? 0 : pairs.offset.size() - 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k)
      if (pairs.history.active(k)) {
        h.keys.push_back(pair_key(p.id[i], p.id[pairs.partner[k]]));
        h.values.insert(h.values.end(), pairs.history.of(k), pairs.history.of(k) + h.stride);
      }
  h.sort();
  return h;
}

KeyedHistory VerletList::wall_history(const world::ParticleStore& p) const {
  KeyedHistory h;
  h.stride = wall_pairs.history.stride;
  for (std::size_t k = 0; k < wall_pairs.size(); ++k)
    if (wall_pairs.history.active(k)) {
      h.keys.push_back(wall_key(wall_pairs.wall[k], p.id[wall_pairs.particle[k]]));
      h.values.insert(h.values.end(), wall_pairs.history.of(k),
                      wall_pairs.history.of(k) + h.stride);
    }
  h.sort();
  return h;
}

void VerletList::set_pending_history(KeyedHistory pairs_in, KeyedHistory walls_in) {
  pending_pairs_ = std::move(pairs_in);
  pending_walls_ = std::move(walls_in);
  pending_pairs_.restride(pairs.history.stride);
  pending_walls_.restride(pairs.history.stride);
  has_pending_ = true;
}

bool VerletList::needs_rebuild(const world::ParticleStore& p,
                               const std::vector<world::Wall>& walls) const {
  const std::size_t n = p.size();
  if (x_at_build_.size() != n || wall_at_build_.size() != walls.size() ||
      wall_radius_at_build_.size() != walls.size())
    return true;
  const double half2 = 0.25 * skin * skin;
  double max2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d2 = (p.x[i] - x_at_build_[i]).squaredNorm();
    if (!(d2 <= half2)) return true;  // also true for NaN, so instabilities reach the check
    max2 = std::max(max2, d2);
  }
  const double max_particle = std::sqrt(max2);
  for (std::size_t w = 0; w < walls.size(); ++w)
    if ((walls[w].point - wall_at_build_[w]).norm() +
            std::abs(walls[w].radius - wall_radius_at_build_[w]) + max_particle >
        skin)
      return true;
  return false;
}

void VerletList::rebuild(world::ParticleStore& p, const std::vector<world::Wall>& walls, bool sort,
                         int threads) {
  // 1. Take history out in id form, before any reordering invalidates slots.
  KeyedHistory old_pairs, old_walls;
  if (has_pending_) {
    old_pairs = std::move(pending_pairs_);
    old_walls = std::move(pending_walls_);
    has_pending_ = false;
  } else {
    old_pairs = pair_history(p);
    old_walls = wall_history(p);
  }
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double cell = 2.0 * rmax + skin;
  // 2. Optional spatial sort: slots ordered by cell so that neighbours are near in memory.
  if (sort && p.size() > 1) {
    grid_.build(p.x, cell);
    const auto& cells = grid_.particle_cells();
    std::vector<std::uint32_t> order(p.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return cells[a] < cells[b]; });
    p.permute(order);
  }
  // 3. Build, then hand history to the pairs that still exist.
  build_pairs(p, threads);
  build_wall_pairs(p, walls);
  const std::size_t stride = pairs.history.stride;
  if (old_pairs.size())
    for (std::size_t i = 0; i + 1 < pairs.offset.size(); ++i)
      for (std::uint32_t k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k)
        if (const double* h = old_pairs.find(pair_key(p.id[i], p.id[pairs.partner[k]])))
          std::copy_n(h, stride, pairs.history.of(k));
  if (old_walls.size())
    for (std::size_t k = 0; k < wall_pairs.size(); ++k)
      if (const double* h =
              old_walls.find(wall_key(wall_pairs.wall[k], p.id[wall_pairs.particle[k]])))
        std::copy_n(h, stride, wall_pairs.history.of(k));
  x_at_build_ = p.x;
  wall_at_build_.resize(walls.size());
  wall_radius_at_build_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    wall_at_build_[w] = walls[w].point;
    wall_radius_at_build_[w] = walls[w].radius;
  }
  ++builds;
}

void VerletList::build_pairs(const world::ParticleStore& p, int threads) {
  const std::size_t n = p.size();
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  // Cells sized for the typical pair; each particle searches as far as its own reach needs,
  // so strongly polydisperse packings (10:1) stay correct without 27 huge cells.
  std::vector<double> sorted_r(p.radius.begin(), p.radius.end());
  double rtyp = rmax;
  if (!sorted_r.empty()) {
    std::nth_element(sorted_r.begin(), sorted_r.begin() + n / 2, sorted_r.end());
    rtyp = sorted_r[n / 2];
  }
  grid_.build(p.x, std::max(2.0 * rtyp, rmax) + skin);
  const double h = grid_.cell_size();
  const auto dims = grid_.dims();

  pairs.offset.assign(n + 1, 0);
  int nthreads = 1;
#ifdef _OPENMP
  nthreads = std::max(1, threads);
#else
  (void)threads;
#endif
  // Each thread fills a contiguous range of i into its own buffer; concatenating the buffers
  // in thread order gives the same list as a serial build, whatever the thread count.
  std::vector<std::vector<std::uint32_t>> local(static_cast<std::size_t>(nthreads));
#pragma omp parallel num_threads(nthreads)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    auto& buf = local[static_cast<std::size_t>(t)];
    buf.clear();
    buf.reserve(8 * n / static_cast<std::size_t>(nthreads) + 16);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xi = p.x[i];
      const double reach = p.radius[i] + rmax + skin;
      const auto c = grid_.cell_coords(xi);
      const int span = static_cast<int>(std::ceil(reach / h));
      const int x0 = std::max(0, c[0] - span), x1 = std::min(dims[0] - 1, c[0] + span);
      const int y0 = std::max(0, c[1] - span), y1 = std::min(dims[1] - 1, c[1] + span);
      const int z0 = std::max(0, c[2] - span), z1 = std::min(dims[2] - 1, c[2] + span);
      const std::size_t first = buf.size();
      for (int iz = z0; iz <= z1; ++iz)
        for (int iy = y0; iy <= y1; ++iy)
          for (int ix = x0; ix <= x1; ++ix)
            for (std::uint32_t j : grid_.cell(grid_.linear_index(ix, iy, iz))) {
              if (j <= i) continue;
              const double cut = p.radius[i] + p.radius[j] + skin;
              if ((p.x[j] - xi).squaredNorm() < cut * cut) buf.push_back(j);
            }
      std::sort(buf.begin() + static_cast<std::ptrdiff_t>(first), buf.end());
      pairs.offset[i + 1] = static_cast<std::uint32_t>(buf.size() - first);
    }
  }
  for (std::size_t i = 0; i < n; ++i) pairs.offset[i + 1] += pairs.offset[i];
  pairs.partner.clear();
  pairs.partner.reserve(pairs.offset[n]);
  for (const auto& b : local) pairs.partner.insert(pairs.partner.end(), b.begin(), b.end());
  pairs.partner.shrink_to_fit();
  pairs.history.reset(pairs.partner.size());
}

void VerletList::build_wall_pairs(const world::ParticleStore& p,
                                  const std::vector<world::Wall>& walls) {
  wall_pairs.particle.clear();
  wall_pairs.wall.clear();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t w = 0; w < walls.size(); ++w)
      if (walls[w].probe(p.x[i], p.radius[i], skin)) {
        wall_pairs.particle.push_back(static_cast<std::uint32_t>(i));
        wall_pairs.wall.push_back(static_cast<std::uint32_t>(w));
      }
  wall_pairs.history.stride = pairs.history.stride;
  wall_pairs.history.reset(wall_pairs.particle.size());
}

}  // namespace fragdem::neighbor
