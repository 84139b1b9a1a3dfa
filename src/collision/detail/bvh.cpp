#include "collision/detail/bvh.h"

#include <fcl/narrowphase/detail/gjk_solver_indep.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/error.h"

namespace tvplan::detail {

namespace {

/// The convex solid of a box, cylinder or sphere shape that contains its triangles, measured
/// from the vertices in the shape frame; none for a mesh.
std::optional<MeshGeometry::ConvexBound> convex_bound(const Shape& shape) {
  MeshGeometry::ConvexBound b;
  b.kind = shape.kind;
  b.X_BS = shape.X_FS;
  Vec3 half = Vec3::Zero();
  double radial = 0, radius = 0;
  for (const Eigen::Vector3d& v : shape.mesh.vertices) {
    half = half.cwiseMax(v.cwiseAbs());
    radial = std::max(radial, v.head<2>().norm());
    radius = std::max(radius, v.norm());
  }
  switch (shape.kind) {
    case Shape::Kind::Box:
      b.half = half;
      return b;
    case Shape::Kind::Cylinder:
      b.half = Vec3(radial, radial, half.z());
      return b;
    case Shape::Kind::Sphere:
      b.half = Vec3::Constant(radius);
      return b;
    case Shape::Kind::Mesh: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::shared_ptr<const MeshGeometry> build_geometry(const std::vector<Shape>& shapes, const std::string& owner) {
  auto g = std::make_shared<MeshGeometry>();
  for (size_t s = 0; s < shapes.size(); ++s) {
    const Shape& shape = shapes[s];
    const int offset = static_cast<int>(g->vertices.size());
    const int nv = static_cast<int>(shape.mesh.vertices.size());
    for (const Eigen::Vector3d& v : shape.mesh.vertices) {
      if (!v.allFinite())
        throw InputError("", shape.source_line, owner + ": a mesh vertex is not a finite number");
      g->vertices.push_back(shape.X_FS * v);
    }
    for (const Eigen::Vector3i& t : shape.mesh.triangles) {
      for (int k = 0; k < 3; ++k)
        if (t[k] < 0 || t[k] >= nv)
          throw InputError("", shape.source_line,
                           owner + ": triangle vertex index " + std::to_string(t[k]) + " outside [0, " +
                               std::to_string(nv) + ")");
      g->triangles.push_back(t + Eigen::Vector3i::Constant(offset));
      g->triangle_shape.push_back(static_cast<int>(s));
    }
  }
  if (g->triangles.empty()) return nullptr;

  // Bounding sphere about the box centre of the vertices: the cheap whole-body bound.
  Eigen::Vector3d lo = g->vertices.front(), hi = lo;
  for (const Vec3& v : g->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  g->sphere_centre = (lo + hi) / 2;
  for (size_t i = 0; i < g->triangles.size(); ++i) {
    g->triangle_boxes.push_back(triangle_box(g->triangle(static_cast<int>(i))));
    g->prepared.push_back(prepare(g->triangle(static_cast<int>(i))));
  }
  for (const Vec3& v : g->vertices) g->sphere_radius = std::max(g->sphere_radius, (v - g->sphere_centre).norm());

  std::vector<fcl::Vector3d> ps(g->vertices.begin(), g->vertices.end());
  std::vector<fcl::Triangle> ts;
  ts.reserve(g->triangles.size());
  for (const Eigen::Vector3i& t : g->triangles)
    ts.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]), static_cast<size_t>(t[2]));
  g->bvh = std::make_shared<Bvh>();
  if (g->bvh->beginModel(static_cast<int>(ts.size()), static_cast<int>(ps.size())) != fcl::BVH_OK ||
      g->bvh->addSubModel(ps, ts) != fcl::BVH_OK || g->bvh->endModel() != fcl::BVH_OK)
    throw InputError(owner + ": FCL could not build the bounding-volume tree");
  g->bvh->computeLocalAABB();
  if (shapes.size() == 1 && shapes.front().kind == Shape::Kind::Box) {
    const Shape& box = shapes.front();
    g->box = MeshGeometry::BoxShape{box.X_FS, box.X_FS.inverse(), box.X_FS.linear() == Eigen::Matrix3d::Identity(),
                                    box.box_size / 2, std::make_shared<const fcl::Boxd>(box.box_size)};
  }
  if (shapes.size() == 1) g->convex = convex_bound(shapes.front());
  if (shapes.size() > 1) {
    int first = 0;
    for (const Shape& shape : shapes) {
      auto part = build_geometry({shape}, owner);
      if (!part) continue;
      const int n = static_cast<int>(part->triangles.size());
      g->parts.push_back({std::move(part), first});
      first += n;
    }
  }
  return g;
}

Eigen::AlignedBox3d triangle_box(const Triangle& t) {
  Eigen::AlignedBox3d b(t.v0);
  b.extend(t.v1);
  b.extend(t.v2);
  return b;
}

bool boxes_separated(const Eigen::Matrix3d& R, const Vec3& T, const Vec3& a, const Vec3& b, double d) {
  // Gottschalk et al.'s fifteen axes with the safety distance d added to the projected radii
  // (section 7.2: "r_A(L) + r_B(L) + d"). For the nine cross axes L = A_i × B_j, the
  // projections are of the unnormalised L, so d is scaled by |L| = sqrt(1 − R_ij²).
  // 1e-6 is added to |R| as FCL does: it widens the radii (never a false "separated") and
  // keeps near-parallel cross axes from deciding on rounding noise.
  constexpr double reps = 1e-6;
  Eigen::Matrix3d Bf = R.cwiseAbs();
  Bf.array() += reps;

  for (int i = 0; i < 3; ++i)
    if (std::abs(T[i]) > a[i] + Bf.row(i).dot(b) + d) return true;
  for (int j = 0; j < 3; ++j)
    if (std::abs(R.col(j).dot(T)) > b[j] + Bf.col(j).dot(a) + d) return true;

  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double t = std::abs(T[i2] * R(i1, j) - T[i1] * R(i2, j));
      const double r = a[i1] * Bf(i2, j) + a[i2] * Bf(i1, j) + b[j1] * Bf(i, j2) + b[j2] * Bf(i, j1);
      // |L|² = 1 − R_ij² for unit axes; the 2e-6 covers rounding in R (it only enlarges d·|L|).
      // d·|L| ≥ 0, so t ≤ r decides "no gap" without it: the square root is only taken where
      // it can matter (the same comparison, so the same answer).
      if (t <= r) continue;
      const double len = d > 0 ? std::sqrt(std::min(1.0, std::max(0.0, 1 - R(i, j) * R(i, j)) + 2e-6)) : 0;
      if (t > r + d * len) return true;
    }
  }
  return false;
}

namespace {
constexpr double kBoxMargin = 1e-12;  // [m], far above the rounding of the triangle tests
}  // namespace

bool boxes_apart(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d) {
  if (!A.box || !B.box) return false;
  const MeshGeometry::BoxShape& a = *A.box;
  const MeshGeometry::BoxShape& b = *B.box;
  if (a.aligned && b.aligned) {
    // Boxes along their bodies' axes (the usual case): B's box in A's box is X_AB shifted.
    const Vec3 T = X_AB.linear() * b.X_BS.translation() + X_AB.translation() - a.X_BS.translation();
    return boxes_separated(X_AB.linear(), T, a.half, b.half, d + kBoxMargin);
  }
  const Pose X_ab = a.X_SB * X_AB * b.X_BS;  // B's box in A's box
  return boxes_separated(X_ab.linear(), X_ab.translation(), a.half, b.half, d + kBoxMargin);
}

namespace {

/// The smallest distance [m] from a corner of box (half-extents `corners`, placed in the
/// other box's frame by X) to the box of half-extents `box` centred at the origin of that
/// frame: each corner against its nearest point of the box (the corner clamped to it).
double nearest_corner_distance(const Pose& X, const Vec3& corners, const Vec3& box) {
  double best = kInfinity;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c((k & 1) ? corners.x() : -corners.x(), (k & 2) ? corners.y() : -corners.y(),
                 (k & 4) ? corners.z() : -corners.z());
    const Vec3 v = X * c;
    best = std::min(best, (v - v.cwiseMax(-box).cwiseMin(box)).squaredNorm());
  }
  return std::sqrt(best);
}

}  // namespace

bool box_corner_within(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d) {
  if (!A.box || !B.box || !(d > kBoxMargin)) return false;
  const MeshGeometry::BoxShape& a = *A.box;
  const MeshGeometry::BoxShape& b = *B.box;
  const Pose X_ab = a.X_SB * X_AB * b.X_BS;  // B's box in A's box
  const double need = d - kBoxMargin;
  return nearest_corner_distance(X_ab, b.half, a.half) < need ||
         nearest_corner_distance(X_ab.inverse(Eigen::Isometry), a.half, b.half) < need;
}

BoxPairAnswer box_pair_answer(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d) {
  constexpr double kMargin = kBoxMargin;
  if (boxes_apart(A, B, X_AB, d)) return BoxPairAnswer::Free;
  // Solids that the separating axes do not show apart overlap (or touch): GJK cannot decide
  // them either (it fails on overlap), so the triangles do.
  if (!boxes_apart(A, B, X_AB, 0)) return BoxPairAnswer::Unknown;
  // Disjoint, and a corner of one within d of the other: too close, without GJK (the usual
  // case of a link's end near a wall; on rotating-cube every pair that reaches here).
  if (box_corner_within(A, B, X_AB, d)) return BoxPairAnswer::TooClose;
  const MeshGeometry::BoxShape& a = *A.box;
  const MeshGeometry::BoxShape& b = *B.box;
  const Pose X_Bb = X_AB * b.X_BS;  // B's box in A's frame
  fcl::detail::GJKSolver_indep<double> gjk;
  // The first direction GJK looks along: between the boxes' centres.
  gjk.enableCachedGuess(true);
  gjk.setCachedGuess(X_Bb.translation() - a.X_BS.translation());
  double distance = 0;
  Vec3 on_a, on_b;
  if (!gjk.shapeDistance(*a.fcl_box, a.X_BS, *b.fcl_box, X_Bb, &distance, &on_a, &on_b))
    return BoxPairAnswer::Unknown;  // overlapping (or GJK failed)
  const Vec3 u = on_b - on_a;
  const double n = u.norm();
  if (!(n > 0) || !std::isfinite(n)) return BoxPairAnswer::Unknown;
  // The projections' gap along e = u/|u|: min over B's box of e·x − max over A's box of e·x.
  const Vec3 e = u / n;
  const double max_a = e.dot(a.X_BS.translation()) + (a.X_BS.linear().transpose() * e).cwiseAbs().dot(a.half);
  const double min_b = e.dot(X_Bb.translation()) - (X_Bb.linear().transpose() * e).cwiseAbs().dot(b.half);
  const double gap = min_b - max_a;
  if (gap > d + kMargin) return BoxPairAnswer::Free;
  if (gap > kMargin && n < d - kMargin) return BoxPairAnswer::TooClose;
  return BoxPairAnswer::Unknown;
}

namespace {

/// The bound's projection on the unit direction e (body frame): its centre's e·t and its
/// half-width r, so that max over the bound of e·x (the support function) is e·t + r, and
/// that of −e is (−e·t) + r — the same numbers as computing along −e, which only flips signs.
struct Projection {
  double centre = 0, radius = 0;
};
Projection project(const MeshGeometry::ConvexBound& b, const Vec3& e) {
  const Vec3 l = b.X_BS.linear().transpose() * e;  // e in the shape frame
  Projection p;
  switch (b.kind) {
    case Shape::Kind::Box: p.radius = l.cwiseAbs().dot(b.half); break;
    case Shape::Kind::Cylinder: p.radius = std::abs(l.z()) * b.half.z() + b.half.x() * l.head<2>().norm(); break;
    case Shape::Kind::Sphere: p.radius = b.half.x() * l.norm(); break;
    case Shape::Kind::Mesh: p.radius = std::numeric_limits<double>::infinity(); break;
  }
  p.centre = e.dot(b.X_BS.translation());
  return p;
}

/// Whether the projections of a (below) and b (above) on the unit direction e are more than
/// `need` apart — the gap is a lower bound of the distance of any point of a from any point of
/// b when positive — or, with `both`, also a above and b below (along −e).
bool projections_apart(const MeshGeometry::ConvexBound& a, const MeshGeometry::ConvexBound& b, const Vec3& e,
                       double need, bool both = false) {
  const Projection pa = project(a, e), pb = project(b, e);
  if (-(-pb.centre + pb.radius) - (pa.centre + pa.radius) > need) return true;
  return both && -(pb.centre + pb.radius) - (-pa.centre + pa.radius) > need;
}

}  // namespace

bool convex_bounds_apart(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d) {
  if (!A.convex || !B.convex) return false;
  const MeshGeometry::ConvexBound& a = *A.convex;
  const MeshGeometry::ConvexBound b{B.convex->kind, X_AB * B.convex->X_BS, B.convex->half};  // in A's frame
  // Candidate directions, each tried both ways: the line of the centres, then the axes of
  // boxes (a face normal separates a body from a wall) and of cylinders. A direction is only
  // a candidate; the proof is the gap of the projections (the bounds contain the triangles).
  const double need = d + kBoxMargin;
  const Vec3 c = b.X_BS.translation() - a.X_BS.translation();
  const double n = c.norm();
  if (n > 0 && std::isfinite(n) && projections_apart(a, b, c / n, need)) return true;
  auto axes_separate = [&](const MeshGeometry::ConvexBound& k) {
    switch (k.kind) {
      case Shape::Kind::Box:
        for (int i = 0; i < 3; ++i) {
          const Vec3 e = k.X_BS.linear().col(i);
          if (projections_apart(a, b, e, need, true)) return true;
        }
        return false;
      case Shape::Kind::Cylinder: {
        const Vec3 e = k.X_BS.linear().col(2);
        return projections_apart(a, b, e, need, true);
      }
      case Shape::Kind::Sphere:
      case Shape::Kind::Mesh: return false;
    }
    return false;
  };
  return axes_separate(b) || axes_separate(a);
}

namespace {

/// Whether the bounding spheres of A and of B (its centre cB in A's frame) are farther apart
/// than d: |cB − c_A| − r_A − r_B > d, exactly as written. The squared distance decides first
/// where it is clear by a relative 10⁻⁹ either way (no square root: this test opens every
/// free_with_distance); only the rest takes the root.
bool spheres_apart(const MeshGeometry& A, const MeshGeometry& B, const Vec3& cB, double d) {
  const double reach = d + A.sphere_radius + B.sphere_radius;
  const double squared = (cB - A.sphere_centre).squaredNorm();
  if (reach < 0) return true;
  if (squared > reach * reach * (1 + 1e-9)) return true;
  if (squared < reach * reach * (1 - 1e-9)) return false;
  return std::sqrt(squared) - A.sphere_radius - B.sphere_radius > d;
}

/// free_with_distance of two bodies of one shape each, or of a shape and a whole body: their
/// bounding spheres (unless the caller has just tested them: `spheres_tested`), then the
/// descent of their trees. `found` receives the pair too close.
bool shapes_free_with_distance(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d,
                               bool spheres_tested, TraversalScratch& scratch, TraversalCounters& count,
                               std::pair<int, int>& found) {
  if (!spheres_tested && spheres_apart(A, B, X_AB * B.sphere_centre, d)) return true;
  if (A.box && B.box) {
    const BoxPairAnswer answer = box_pair_answer(A, B, X_AB, d);
    if (answer == BoxPairAnswer::Free) return true;
    if (answer == BoxPairAnswer::TooClose) return false;  // no triangle pair to name
  } else if (convex_bounds_apart(A, B, X_AB, d)) {
    return true;
  }
  bool free = true;
  const Eigen::Matrix3d R0 = X_AB.linear();
  const Vec3 T0 = X_AB.translation();
  auto leaf = [&](int ia, int ib) {
    ++count.triangle_tests;
    const TraversalScratch::PlacedLeaf& b = placed_leaf(B, ib, R0, T0, scratch);
    const size_t a = static_cast<size_t>(ia);
    if (triangles_farther_than(A.prepared[a], A.triangle_boxes[a], b.triangle, b.box, d)) return true;
    free = false;
    found = {ia, ib};
    return false;
  };
  // A leaf pair goes to the triangle test without its boxes' test: that test is exact and
  // starts with the triangles' own box gap, as cheap as the boxes' fifteen axes. Nearer
  // children first: most descents here end at a pair too close.
  ++count.descents;
  descend</*test_leaf_pairs=*/false, /*nearer_first=*/true>(
      A, B, X_AB, scratch,
      [d](const fcl::OBBd& a, const Eigen::Matrix3d& Rb, const Vec3& cb, const Vec3& eb) {
        return placed_nodes_separated(a, Rb, cb, eb, d);
      },
      leaf);
  return free;
}

/// The part (MeshGeometry::parts) holding triangle t of G; 0 for a body of one shape.
size_t part_of(const MeshGeometry& G, int t) {
  const auto after = std::upper_bound(G.parts.begin(), G.parts.end(), t,
                                      [](int x, const MeshGeometry::Part& p) { return x < p.first; });
  return after == G.parts.begin() ? 0 : static_cast<size_t>(after - G.parts.begin() - 1);
}

}  // namespace

bool free_with_distance(const MeshGeometry& A, const MeshGeometry& B, const Pose& X_AB, double d,
                        TraversalScratch& scratch, TraversalCounters* counters, std::pair<int, int>* witness) {
  // Whole-body bound first: bounding spheres farther apart than d.
  if (spheres_apart(A, B, X_AB * B.sphere_centre, d)) return true;
  TraversalCounters count;
  Triangle ta, tb;
  if (witness && witness_triangles(A, B, *witness, X_AB.linear(), X_AB.translation(), ta, tb)) {
    ++count.triangle_tests;
    // A's prepared triangle is prepare(ta) (make_mesh_geometry), made once instead of per test.
    if (!triangles_farther_than(A.prepared[static_cast<size_t>(witness->first)], tb, d)) {
      if (counters) counters->add(count);
      return false;
    }
  }
  // Shape by shape (MeshGeometry::parts); a body of one shape is its own only part.
  const MeshGeometry::Part whole{nullptr, 0};
  const size_t na = std::max<size_t>(1, A.parts.size()), nb = std::max<size_t>(1, B.parts.size());
  // The witness's part pair first (its triangles were tested above and were not too close,
  // but a pair too close is most likely near them), then the others in order: the answer is
  // the same in any order, only the pair that decides "too close" may differ.
  const size_t start = witness && witness->first >= 0 && witness->second >= 0
                           ? part_of(A, witness->first) * nb + part_of(B, witness->second)
                           : 0;
  bool free = true;
  for (size_t n = 0; n < na * nb && free; ++n) {
    const size_t k = n == 0 ? start : n - 1 < start ? n - 1 : n;
    const MeshGeometry::Part& pa = A.parts.empty() ? whole : A.parts[k / nb];
    const MeshGeometry::Part& pb = B.parts.empty() ? whole : B.parts[k % nb];
    std::pair<int, int> found{-1, -1};
    // Two whole bodies: their spheres were tested above.
    if (shapes_free_with_distance(pa.geometry ? *pa.geometry : A, pb.geometry ? *pb.geometry : B, X_AB, d,
                                  !pa.geometry && !pb.geometry, scratch, count, found))
      continue;
    free = false;
    if (witness && found.first >= 0) *witness = {found.first + pa.first, found.second + pb.first};
  }
  if (counters) counters->add(count);
  return free;
}

}  // namespace tvplan::detail
