#include "collision/detail/triangle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tvplan::detail {

namespace {

double clamp01(double x) { return x < 0 ? 0 : (x > 1 ? 1 : x); }

const Vec3& vertex(const Triangle& t, int i) { return i == 0 ? t.v0 : (i == 1 ? t.v1 : t.v2); }

Vec3 normal(const Triangle& t) { return (t.v1 - t.v0).cross(t.v2 - t.v0); }

double max_edge_squared(const Triangle& t) {
  return std::max({(t.v1 - t.v0).squaredNorm(), (t.v2 - t.v1).squaredNorm(), (t.v0 - t.v2).squaredNorm()});
}

// A triangle counts as degenerate (a segment or a point) when its area is below 1e-12 of its
// longest edge squared: then its normal carries no direction we could trust. Mesh files do
// contain such slivers; their edges still take part in every test.
bool degenerate(const Triangle& t, const Vec3& n) {
  const double e2 = max_edge_squared(t);
  return n.squaredNorm() <= 1e-24 * e2 * e2 || e2 == 0;
}

// Relative tolerance below which a signed plane distance counts as zero. It only decides
// between "touching" and "just apart" at the level of rounding (1e-12 of the scene scale),
// far below any safety distance or precision the planner uses.
constexpr double kPlaneEps = 1e-12;

// Clips the convex polygon poly (n points) to the half-space m·(x − o) ≥ 0, in place.
int clip(std::array<Vec3, 8>& poly, int n, const Vec3& m, const Vec3& o) {
  std::array<Vec3, 8> out;
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3& P = poly[i];
    const Vec3& Q = poly[(i + 1) % n];
    const double dp = m.dot(P - o), dq = m.dot(Q - o);
    if (dp >= 0) out[k++] = P;
    if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) out[k++] = P + (Q - P) * (dp / (dp - dq));
    if (k >= 7) break;  // a triangle clipped by three planes has at most 6 corners
  }
  for (int i = 0; i < k; ++i) poly[i] = out[i];
  return k;
}

// Intersection of two coplanar triangles: a clipped by the three inner half-spaces of b.
TriangleIntersection coplanar_intersection(const Triangle& a, const Triangle& b, const Vec3& nb) {
  std::array<Vec3, 8> poly{a.v0, a.v1, a.v2};
  int n = 3;
  for (int i = 0; i < 3 && n > 0; ++i) {
    const Vec3& p = vertex(b, i);
    const Vec3& q = vertex(b, (i + 1) % 3);
    n = clip(poly, n, nb.cross(q - p), p);  // nb × edge points into b for counter-clockwise b
  }
  TriangleIntersection x;
  if (n == 0) return x;
  x.coplanar = true;
  x.num_points = std::min(n, 6);
  for (int i = 0; i < x.num_points; ++i) x.p[i] = poly[i];
  return x;
}

// The points where triangle t crosses the plane with signed distances d[i] of its vertices
// (some of different sign or zero): the two extreme points along direction D.
void plane_cut(const Triangle& t, const double d[3], const Vec3& D, Vec3& lo, Vec3& hi, double& slo, double& shi) {
  slo = std::numeric_limits<double>::infinity();
  shi = -slo;
  auto take = [&](const Vec3& p) {
    const double s = D.dot(p);
    if (s < slo) { slo = s; lo = p; }
    if (s > shi) { shi = s; hi = p; }
  };
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] == 0) take(vertex(t, i));
    if ((d[i] > 0 && d[j] < 0) || (d[i] < 0 && d[j] > 0))
      take(vertex(t, i) + (vertex(t, j) - vertex(t, i)) * (d[i] / (d[i] - d[j])));
  }
}

// Signed distances (scaled by |n|) of t's vertices to the plane (n, o).
void plane_distances(const Triangle& t, const Vec3& n, const Vec3& o, double d[3]) {
  for (int i = 0; i < 3; ++i) d[i] = n.dot(vertex(t, i) - o);
}

// The distances d snapped to zero within the rounding tolerance of a plane of normal length
// n_norm. Returns +1 / −1 if all are strictly on one side, else 0.
int snapped_side(double n_norm, double scale, double d[3]) {
  const double eps = kPlaneEps * n_norm * scale;
  int pos = 0, neg = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) <= eps) d[i] = 0;
    pos += d[i] > 0;
    neg += d[i] < 0;
  }
  if (pos == 3) return 1;
  if (neg == 3) return -1;
  return 0;
}

// Signed distances (scaled by |n|) of t's vertices to the plane (n, o), snapped to zero
// within the rounding tolerance. Returns +1 / −1 if all are strictly on one side, else 0.
int plane_side(const Triangle& t, const Vec3& n, double n_norm, const Vec3& o, double scale, double d[3]) {
  plane_distances(t, n, o, d);
  return snapped_side(n_norm, scale, d);
}

// Whether all three distances lie beyond lim on one side (separated_by_planes for one plane).
bool beyond(const double s[3], double lim) {
  return std::min({s[0], s[1], s[2]}) > lim || std::max({s[0], s[1], s[2]}) < -lim;
}

// intersect_triangles of two triangles that are not degenerate, from the unsnapped signed
// distances db of b's vertices to a's plane and da of a's to b's.
TriangleIntersection intersect_from_distances(const PreparedTriangle& pa_, const PreparedTriangle& pb_, double da[3],
                                              double db[3]);

}  // namespace

double segment_segment_closest(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, Vec3& on_p, Vec3& on_q) {
  // Minimise |p0 + s·d1 − q0 − t·d2|² over s, t ∈ [0, 1]: the unconstrained minimiser in s,
  // then t for that s, re-solving s whenever t had to be clamped.
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a == 0 && e == 0) {
    s = t = 0;
  } else if (a == 0) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e == 0) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // ≥ 0; zero for parallel segments
      s = denom > 0 ? clamp01((b * f - c * e) / denom) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  on_p = p0 + d1 * s;
  on_q = q0 + d2 * t;
  return (on_p - on_q).squaredNorm();
}

Vec3 point_segment_closest(const Vec3& p, const Vec3& s0, const Vec3& s1) {
  const Vec3 d = s1 - s0;
  const double l2 = d.squaredNorm();
  if (l2 == 0) return s0;
  return s0 + d * clamp01(d.dot(p - s0) / l2);
}

namespace {
double point_triangle_closest(const Vec3& p, const Triangle& t, bool is_degenerate, Vec3& on_t);
}  // namespace

double point_triangle_closest(const Vec3& p, const Triangle& t, Vec3& on_t) {
  return point_triangle_closest(p, t, degenerate(t, normal(t)), on_t);
}

double point_triangle_closest(const Vec3& p, const PreparedTriangle& t, Vec3& on_t) {
  return point_triangle_closest(p, t.t, t.degenerate, on_t);
}

PreparedTriangle prepare(const Triangle& t) {
  PreparedTriangle r;
  r.t = t;
  r.n = normal(t);
  r.n_norm = r.n.norm();
  r.max_e2 = max_edge_squared(t);
  r.max_edge = std::sqrt(r.max_e2);
  r.degenerate = r.n.squaredNorm() <= 1e-24 * r.max_e2 * r.max_e2 || r.max_e2 == 0;  // as degenerate()
  return r;
}

namespace {
double point_triangle_closest(const Vec3& p, const Triangle& t, bool is_degenerate, Vec3& on_t) {
  const Vec3& a = t.v0;
  const Vec3& b = t.v1;
  const Vec3& c = t.v2;
  if (is_degenerate) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      const Vec3 q = point_segment_closest(p, vertex(t, i), vertex(t, (i + 1) % 3));
      const double s = (q - p).squaredNorm();
      if (s < best) { best = s; on_t = q; }
    }
    return best;
  }
  // Voronoi regions of the vertices, edges and face (Ericson, Real-Time Collision Detection 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) { on_t = a; return (p - a).squaredNorm(); }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) { on_t = b; return (p - b).squaredNorm(); }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    on_t = a + ab * (d1 / (d1 - d3));
    return (p - on_t).squaredNorm();
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) { on_t = c; return (p - c).squaredNorm(); }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    on_t = a + ac * (d2 / (d2 - d6));
    return (p - on_t).squaredNorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    on_t = b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    return (p - on_t).squaredNorm();
  }
  const double denom = 1 / (va + vb + vc);
  on_t = a + ab * (vb * denom) + ac * (vc * denom);
  return (p - on_t).squaredNorm();
}
}  // namespace

TriangleIntersection intersect_triangles(const Triangle& a, const Triangle& b) {
  return intersect_triangles(prepare(a), prepare(b));
}

TriangleIntersection intersect_triangles(const PreparedTriangle& pa_, const PreparedTriangle& pb_) {
  const Triangle& a = pa_.t;
  const Triangle& b = pb_.t;
  TriangleIntersection x;
  const Vec3& na = pa_.n;
  const Vec3& nb = pb_.n;
  const double scale = std::max(pa_.max_edge, pb_.max_edge);  // = √max(e²): √ is monotone and correctly rounded
  if (pa_.degenerate || pb_.degenerate) {
    // A sliver is a segment: it meets the other triangle where their distance vanishes.
    Vec3 pa, pb;
    const double dist = triangle_distance(pa_, pb_, &pa, &pb);
    if (dist <= kPlaneEps * scale) {
      x.num_points = 2;
      x.p[0] = x.p[1] = pa;
    }
    return x;
  }
  double da[3], db[3];
  plane_distances(b, na, a.v0, db);
  plane_distances(a, nb, b.v0, da);
  return intersect_from_distances(pa_, pb_, da, db);
}

bool separated_by_planes_else_intersect(const PreparedTriangle& a, const PreparedTriangle& b, double d,
                                        TriangleIntersection& x) {
  if (a.degenerate || b.degenerate) {
    if (separated_by_planes(a, b, d)) return true;
    x = intersect_triangles(a, b);
    return false;
  }
  // Not degenerate: both normals are non-zero (separated_by_planes's la, lb > 0), and its
  // projections are plane_side's distances before snapping.
  double da[3], db[3];
  plane_distances(b.t, a.n, a.t.v0, db);
  if (beyond(db, d * a.n_norm)) return true;
  plane_distances(a.t, b.n, b.t.v0, da);
  if (beyond(da, d * b.n_norm)) return true;
  x = intersect_from_distances(a, b, da, db);
  return false;
}

namespace {
TriangleIntersection intersect_from_distances(const PreparedTriangle& pa_, const PreparedTriangle& pb_, double da[3],
                                              double db[3]) {
  const Triangle& a = pa_.t;
  const Triangle& b = pb_.t;
  TriangleIntersection x;
  const Vec3& na = pa_.n;
  const Vec3& nb = pb_.n;
  const double scale = std::max(pa_.max_edge, pb_.max_edge);
  if (snapped_side(pa_.n_norm, scale, db) != 0) return x;
  if (snapped_side(pb_.n_norm, scale, da) != 0) return x;
  if (da[0] == 0 && da[1] == 0 && da[2] == 0) return coplanar_intersection(a, b, nb);
  if (db[0] == 0 && db[1] == 0 && db[2] == 0) return coplanar_intersection(b, a, na);
  const Vec3 D = na.cross(nb);  // direction of the line where the two planes meet
  if (D.squaredNorm() == 0) return coplanar_intersection(a, b, nb);
  Vec3 alo, ahi, blo, bhi;
  double salo, sahi, sblo, sbhi;
  plane_cut(a, da, D, alo, ahi, salo, sahi);
  plane_cut(b, db, D, blo, bhi, sblo, sbhi);
  // The intersection is the overlap of the two cuts along the common line.
  const double lo = std::max(salo, sblo), hi = std::min(sahi, sbhi);
  if (lo > hi) return x;
  x.num_points = 2;
  x.p[0] = salo >= sblo ? alo : blo;
  x.p[1] = sahi <= sbhi ? ahi : bhi;
  return x;
}
}  // namespace

double triangle_distance(const Triangle& a, const Triangle& b, Vec3* on_a, Vec3* on_b) {
  return triangle_distance(prepare(a), prepare(b), on_a, on_b);
}

namespace {

/// The candidates of triangle_distance in its order: f(s, p, q) with a squared distance s [m²]
/// between p on a and q on b; their minimum is the squared distance. Intersecting triangles
/// give the one candidate 0. Stops when f returns false.
template <class F>
void for_each_distance_candidate(const PreparedTriangle& pa_, const PreparedTriangle& pb_, F&& f) {
  const Triangle& a = pa_.t;
  const Triangle& b = pb_.t;
  const bool deg = pa_.degenerate || pb_.degenerate;
  if (!deg) {
    // Intersecting triangles are at distance 0; an edge–edge / vertex–face minimum would
    // miss an edge piercing a face. Only triangles that straddle each other's planes can meet.
    const double scale = std::max(pa_.max_edge, pb_.max_edge);  // = √max(e²): √ is monotone and correctly rounded
    double da[3], db[3];
    if (plane_side(b, pa_.n, pa_.n_norm, a.v0, scale, db) == 0 && plane_side(a, pb_.n, pb_.n_norm, b.v0, scale, da) == 0) {
      const TriangleIntersection x = intersect_triangles(pa_, pb_);
      if (x.num_points > 0) {
        f(0.0, x.p[0], x.p[0]);
        return;
      }
    }
  }
  Vec3 pa, pb;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double s = segment_segment_closest(vertex(a, i), vertex(a, (i + 1) % 3), vertex(b, j),
                                               vertex(b, (j + 1) % 3), pa, pb);
      if (!f(s, pa, pb)) return;
    }
  if (deg) {
    // For a sliver, an edge of the other triangle piercing it is an edge–edge contact; its
    // own edges piercing the other (full) triangle are found where they cross its plane.
    const PreparedTriangle& pfull = pa_.degenerate ? pb_ : pa_;
    const Triangle* full = &pfull.t;
    const Triangle* sliver = full == &a ? &b : &a;
    const Vec3& nf = pfull.n;
    if (!pfull.degenerate) {
      for (int i = 0; i < 3; ++i) {
        const Vec3& p = vertex(*sliver, i);
        const Vec3& q = vertex(*sliver, (i + 1) % 3);
        const double dp = nf.dot(p - full->v0), dq = nf.dot(q - full->v0);
        if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0) || dp == dq) continue;
        const Vec3 hit = p + (q - p) * (dp / (dp - dq));
        Vec3 c;
        const double s = point_triangle_closest(hit, *full, false, c);
        if (!(full == &a ? f(s, c, hit) : f(s, hit, c))) return;
      }
    }
  }
  Vec3 c;
  for (int i = 0; i < 3; ++i) {
    const double s = point_triangle_closest(vertex(a, i), b, pb_.degenerate, c);
    if (!f(s, vertex(a, i), c)) return;
    const double r = point_triangle_closest(vertex(b, i), a, pa_.degenerate, c);
    if (!f(r, c, vertex(b, i))) return;
  }
}

}  // namespace

double triangle_distance(const PreparedTriangle& pa_, const PreparedTriangle& pb_, Vec3* on_a, Vec3* on_b) {
  double best = std::numeric_limits<double>::infinity();
  Vec3 pa, pb;
  for_each_distance_candidate(pa_, pb_, [&](double s, const Vec3& p, const Vec3& q) {
    if (s < best) {
      best = s;
      pa = p;
      pb = q;
    }
    return true;
  });
  if (on_a) *on_a = pa;
  if (on_b) *on_b = pb;
  return std::sqrt(best);
}

bool triangles_within(const PreparedTriangle& a, const PreparedTriangle& b, double d) {
  // √ is monotone and correctly rounded, so √(min s) ≤ d iff some candidate has √s ≤ d.
  bool within = false;
  for_each_distance_candidate(a, b, [&](double s, const Vec3&, const Vec3&) {
    within = std::sqrt(s) <= d;
    return !within;
  });
  return within;
}

bool separated_by_planes(const Triangle& a, const Triangle& b, double d) {
  const Vec3 na = normal(a), nb = normal(b);
  const double la = na.norm(), lb = nb.norm();
  PreparedTriangle pa, pb;  // only what the plane test reads
  pa.t = a;
  pa.n = na;
  pa.n_norm = la;
  pb.t = b;
  pb.n = nb;
  pb.n_norm = lb;
  return separated_by_planes(pa, pb, d);
}

bool separated_by_planes(const PreparedTriangle& pa, const PreparedTriangle& pb, double d) {
  const Triangle& a = pa.t;
  const Triangle& b = pb.t;
  const Vec3& na = pa.n;
  const Vec3& nb = pb.n;
  const double la = pa.n_norm, lb = pb.n_norm;
  if (la > 0) {
    const double s0 = na.dot(b.v0 - a.v0), s1 = na.dot(b.v1 - a.v0), s2 = na.dot(b.v2 - a.v0);
    const double lim = d * la;
    if (std::min({s0, s1, s2}) > lim || std::max({s0, s1, s2}) < -lim) return true;
  }
  if (lb > 0) {
    const double s0 = nb.dot(a.v0 - b.v0), s1 = nb.dot(a.v1 - b.v0), s2 = nb.dot(a.v2 - b.v0);
    const double lim = d * lb;
    if (std::min({s0, s1, s2}) > lim || std::max({s0, s1, s2}) < -lim) return true;
  }
  return false;
}

namespace {
/// True if the axis-aligned extents of a and b are more than d apart along some axis; the
/// distance of the triangles is at least that gap (projection onto a unit axis shortens it).
bool separated_by_box_gap(const Triangle& a, const Triangle& b, double d) {
  for (int k = 0; k < 3; ++k) {
    const double a_lo = std::min({a.v0[k], a.v1[k], a.v2[k]}), a_hi = std::max({a.v0[k], a.v1[k], a.v2[k]});
    const double b_lo = std::min({b.v0[k], b.v1[k], b.v2[k]}), b_hi = std::max({b.v0[k], b.v1[k], b.v2[k]});
    if (b_lo - a_hi > d || a_lo - b_hi > d) return true;
  }
  return false;
}
/// True if the projections of a and b on one of the nine axes e_a × e_b (an edge of each) are
/// more than d apart: the edge–edge directions of the separating-axis test (7.2's seventeen
/// projections include them). The gap is measured on the unnormalised axis L and compared
/// with d·|L|, so no square root is taken; a (nearly) parallel pair of edges is skipped.
bool separated_by_edge_axes(const Triangle& a, const Triangle& b, double d) {
  const Vec3 ea[3] = {a.v1 - a.v0, a.v2 - a.v1, a.v0 - a.v2};
  const Vec3 eb[3] = {b.v1 - b.v0, b.v2 - b.v1, b.v0 - b.v2};
  for (const Vec3& u : ea)
    for (const Vec3& v : eb) {
      const Vec3 L = u.cross(v);
      const double l2 = L.squaredNorm();
      if (!(l2 > 1e-24 * u.squaredNorm() * v.squaredNorm())) continue;
      const double a0 = L.dot(a.v0), a1 = L.dot(a.v1), a2 = L.dot(a.v2);
      const double b0 = L.dot(b.v0), b1 = L.dot(b.v1), b2 = L.dot(b.v2);
      const double gap = std::max(std::min({b0, b1, b2}) - std::max({a0, a1, a2}),
                                  std::min({a0, a1, a2}) - std::max({b0, b1, b2}));
      if (gap > 0 && gap * gap > d * d * l2) return true;
    }
  return false;
}
}  // namespace

namespace {
/// True if a vertex of one triangle lies within r of the other (a pair of points within r).
/// Only vertices within r of the other's plane can: the rest are not measured.
bool vertex_within(const PreparedTriangle& pa, const PreparedTriangle& pb, double r) {
  Vec3 on;
  for (int i = 0; i < 3; ++i) {
    const Vec3& v = vertex(pb.t, i);
    if (std::abs(pa.n.dot(v - pa.t.v0)) <= r * pa.n_norm && std::sqrt(point_triangle_closest(v, pa.t, pa.degenerate, on)) <= r)
      return true;
    const Vec3& w = vertex(pa.t, i);
    if (std::abs(pb.n.dot(w - pb.t.v0)) <= r * pb.n_norm && std::sqrt(point_triangle_closest(w, pb.t, pb.degenerate, on)) <= r)
      return true;
  }
  return false;
}

/// triangles_farther_than after the box gap: the plane projections, then a vertex clearly
/// within d (by more than the rounding of the tests: 10⁻⁹ of the scale), where no edge-pair
/// axis could show a gap above d and the answer is "not farther" as the edge axes and the
/// exact distance would give it, found without the nine axes (rotating-cube: of the 3,353
/// pairs that reach the axes, 3,207 are within d, 146 separated); then the edge-pair axes and
/// the exact distance.
bool farther_than_beyond_box_gap(const PreparedTriangle& pa, const PreparedTriangle& pb, double d) {
  if (separated_by_planes(pa, pb, d)) return true;
  const double clear = 1e-9 * std::max({1.0, pa.max_edge, pb.max_edge, pa.t.v0.cwiseAbs().maxCoeff()});
  if (d > clear && vertex_within(pa, pb, d - clear)) return false;
  return separated_by_edge_axes(pa.t, pb.t, d) || !triangles_within(pa, pb, d);
}
}  // namespace

bool triangles_farther_than(const Triangle& a, const Triangle& b, double d) {
  // Cheap sound bounds first (box gap, plane projections, edge-pair axes), which decide most
  // leaf pairs of a tree descent; the exact distance the rest.
  if (separated_by_box_gap(a, b, d)) return true;
  return farther_than_beyond_box_gap(prepare(a), prepare(b), d);
}

bool triangles_farther_than(const PreparedTriangle& a, const Triangle& b, double d) {
  if (separated_by_box_gap(a.t, b, d)) return true;
  return farther_than_beyond_box_gap(a, prepare(b), d);
}

bool triangles_farther_than(const PreparedTriangle& a, const Eigen::AlignedBox3d& box_a, const PreparedTriangle& b,
                            const Eigen::AlignedBox3d& box_b, double d) {
  // separated_by_box_gap on the boxes' corners: the same minima and maxima, the same sums.
  for (int k = 0; k < 3; ++k)
    if (box_b.min()[k] - box_a.max()[k] > d || box_a.min()[k] - box_b.max()[k] > d) return true;
  return farther_than_beyond_box_gap(a, b, d);
}

double distance_to_intersection(const Vec3& p, const TriangleIntersection& x) {
  if (x.num_points == 0) return std::numeric_limits<double>::infinity();
  if (!x.coplanar || x.num_points < 3) {
    const Vec3 q = point_segment_closest(p, x.p[0], x.p[x.num_points > 1 ? 1 : 0]);
    return (q - p).norm();
  }
  // Convex polygon: inside test against its plane (Newell normal), else the nearest edge.
  Vec3 n = Vec3::Zero();
  for (int i = 0; i < x.num_points; ++i) n += x.p[i].cross(x.p[(i + 1) % x.num_points]);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < x.num_points; ++i) {
    const Vec3 q = point_segment_closest(p, x.p[i], x.p[(i + 1) % x.num_points]);
    best = std::min(best, (q - p).norm());
  }
  const double n2 = n.squaredNorm();
  if (n2 == 0) return best;
  const Vec3 proj = p - n * (n.dot(p - x.p[0]) / n2);
  for (int i = 0; i < x.num_points; ++i) {
    const Vec3 e = x.p[(i + 1) % x.num_points] - x.p[i];
    if (n.dot(e.cross(proj - x.p[i])) < 0) return best;
  }
  return std::min(best, (p - proj).norm());
}

}  // namespace tvplan::detail
