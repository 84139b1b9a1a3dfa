// The free plane's wavefront for DKP's fallback pass (tvplan's addition, issue 16; see
// dkp/detail/wavefront.h).
#include <algorithm>
#include <cmath>
#include <queue>

#include "dkp/detail/wavefront.h"

namespace tvplan::dkp_detail {

Wavefront make_wavefront(const PlanarWorld& world, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double R,
                         double cell) {
  Wavefront w;
  w.goal = goal;
  Eigen::Vector2d lo = world.lower, hi = world.upper;
  if (!lo.allFinite() || !hi.allFinite()) {  // unbounded: the box of what matters, with room to pass around
    Eigen::Vector2d blo = start.cwiseMin(goal), bhi = start.cwiseMax(goal);
    for (const PlanarShape& s : world.shapes)
      for (const auto& v : s.fixed.vertices) blo = blo.cwiseMin(v), bhi = bhi.cwiseMax(v);
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(2 * R + 1);
    for (int i = 0; i < 2; ++i) {
      if (!std::isfinite(lo[i])) lo[i] = blo[i] - margin[i];
      if (!std::isfinite(hi[i])) hi[i] = bhi[i] + margin[i];
    }
  }
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(Eigen::Vector2d::Constant(1e-6));
  w.cell = std::max(cell, std::sqrt(extent.x() * extent.y() / 4e6));
  w.origin = lo;
  w.nx = static_cast<int>(std::ceil(extent.x() / w.cell)), w.ny = static_cast<int>(std::ceil(extent.y() / w.cell));
  const size_t cells = static_cast<size_t>(w.nx) * static_cast<size_t>(w.ny);
  w.free.assign(cells, 1);
  w.distance.assign(cells, kInfinity);
  w.next.assign(cells, -1);
  auto index = [&](int i, int j) { return i * w.ny + j; };
  for (int i = 0; i < w.nx; ++i)
    for (int j = 0; j < w.ny; ++j) {
      const Eigen::Vector2d c = w.centre(index(i, j));
      if ((c.array() > hi.array()).any() || (c.array() < lo.array()).any()) w.free[static_cast<size_t>(index(i, j))] = 0;
    }
  // Block the cells whose centre lies within R of a static polygon, polygon by polygon over its
  // grown bounding box only.
  for (const PlanarShape& s : world.shapes) {
    if (s.fixed.vertices.empty()) continue;
    Eigen::Vector2d plo = s.fixed.vertices.front(), phi = plo;
    for (const auto& v : s.fixed.vertices) plo = plo.cwiseMin(v), phi = phi.cwiseMax(v);
    const int i0 = std::max(0, static_cast<int>(std::floor((plo.x() - R - lo.x()) / w.cell)));
    const int i1 = std::min(w.nx - 1, static_cast<int>(std::floor((phi.x() + R - lo.x()) / w.cell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((plo.y() - R - lo.y()) / w.cell)));
    const int j1 = std::min(w.ny - 1, static_cast<int>(std::floor((phi.y() + R - lo.y()) / w.cell)));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        if (signed_distance(s.fixed, w.centre(index(i, j))) < R) w.free[static_cast<size_t>(index(i, j))] = 0;
  }
  // Dijkstra from the goal: its cell and free neighbours start at their distance to the goal.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int gi = std::clamp(static_cast<int>(std::floor((goal.x() - lo.x()) / w.cell)), 0, w.nx - 1);
  const int gj = std::clamp(static_cast<int>(std::floor((goal.y() - lo.y()) / w.cell)), 0, w.ny - 1);
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) {
      const int a = gi + di, b = gj + dj;
      if (a < 0 || b < 0 || a >= w.nx || b >= w.ny) continue;
      const size_t c = static_cast<size_t>(index(a, b));
      if (!w.free[c] && (di || dj)) continue;
      w.free[c] = 1;  // the goal's own cell, whatever its centre
      w.distance[c] = (w.centre(index(a, b)) - goal).norm();
      open.push({w.distance[c], index(a, b)});
    }
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > w.distance[static_cast<size_t>(c)]) continue;
    const int i = c / w.ny, j = c % w.ny;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if ((!di && !dj) || a < 0 || b < 0 || a >= w.nx || b >= w.ny) continue;
        const size_t n = static_cast<size_t>(index(a, b));
        if (!w.free[n]) continue;
        const double nd = d + w.cell * ((di && dj) ? M_SQRT2 : 1.0);
        if (nd < w.distance[n]) w.distance[n] = nd, w.next[n] = c, open.push({nd, index(a, b)});
      }
  }
  return w;
}

double Wavefront::distance_at(const Eigen::Vector2d& x, int* via) const {
  const int i = static_cast<int>(std::floor((x.x() - origin.x()) / cell));
  const int j = static_cast<int>(std::floor((x.y() - origin.y()) / cell));
  double best = kInfinity;
  for (int a = std::max(0, i - 1); a <= std::min(nx - 1, i + 1); ++a)
    for (int b = std::max(0, j - 1); b <= std::min(ny - 1, j + 1); ++b) {
      const int c = a * ny + b;
      const double d = distance[static_cast<size_t>(c)] + (x - centre(c)).norm();
      if (d < best) {
        best = d;
        if (via) *via = c;
      }
    }
  return best;
}

Eigen::Vector2d Wavefront::ahead(const Eigen::Vector2d& x, double lookahead) const {
  int c = -1;
  if (!std::isfinite(distance_at(x, &c))) return x;
  double travelled = (x - centre(c)).norm();
  while (travelled < lookahead) {
    const int n = next[static_cast<size_t>(c)];
    if (n < 0) return goal;
    travelled += (centre(n) - centre(c)).norm();
    c = n;
  }
  return centre(c);
}

}  // namespace tvplan::dkp_detail
