// The compressed (hierarchical-matrix) solver: its cluster trees and
// low-rank blocks on their own, then whole solves against the dense solver,
// the thread-count determinism and the memory refusal.
#include "bem_solution.h"
#include "cluster_tree.h"
#include "kelvin_kernels.h"
#include "low_rank.h"
#include "solve_helpers.h"
#include "test_meshes.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace adit::bem::test {
namespace {

const Material kRock{30000.0, 0.2};

std::vector<Vec3> random_points(std::size_t n, Vec3 lo, Vec3 hi, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> p(n);
  for (Vec3& x : p)
    x = {lo.x + (hi.x - lo.x) * u(gen), lo.y + (hi.y - lo.y) * u(gen),
         lo.z + (hi.z - lo.z) * u(gen)};
  return p;
}

std::vector<Box> point_boxes(const std::vector<Vec3>& p) {
  std::vector<Box> b(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) b[k].add(p[k]);
  return b;
}

TEST_CASE("cluster tree: every entity once, small leaves, boxes around their entities") {
  const auto points = random_points(1000, {0, 0, 0}, {10, 3, 1}, 7);
  const ClusterTree tree = build_cluster_tree(points, point_boxes(points), 20);
  std::vector<std::uint32_t> sorted = tree.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) REQUIRE(sorted[k] == k);
  std::size_t covered = 0;
  for (int leaf : tree.leaves) {
    const Cluster& c = tree.clusters[leaf];
    CHECK(c.size() <= 20);
    CHECK(c.begin == covered);  // leaves tile the order in sequence
    covered = c.end;
  }
  CHECK(covered == points.size());
  for (const Cluster& c : tree.clusters)
    for (std::uint32_t q = c.begin; q < c.end; ++q) {
      const Vec3 p = points[tree.order[q]];
      CHECK((p.x >= c.box.lo.x && p.x <= c.box.hi.x && p.y >= c.box.lo.y && p.y <= c.box.hi.y &&
             p.z >= c.box.lo.z && p.z <= c.box.hi.z));
    }
  for (std::size_t k = 0; k < points.size(); ++k) CHECK(tree.order[tree.position[k]] == k);
}

TEST_CASE("block leaves cover the matrix exactly once, and admissible ones are well separated") {
  const auto rows_p = random_points(600, {0, 0, 0}, {10, 10, 1}, 3);
  const auto cols_p = random_points(900, {0, 0, 0}, {10, 10, 1}, 4);
  const ClusterTree rows = build_cluster_tree(rows_p, point_boxes(rows_p), 16);
  const ClusterTree cols = build_cluster_tree(cols_p, point_boxes(cols_p), 16);
  const double eta = 1.0;
  const std::vector<BlockLeaf> leaves = build_block_leaves(rows, cols, eta);
  std::vector<int> hits(rows_p.size() * cols_p.size(), 0);
  std::size_t admissible = 0;
  for (const BlockLeaf& l : leaves) {
    const Cluster& r = rows.clusters[l.row];
    const Cluster& c = cols.clusters[l.col];
    for (std::uint32_t i = r.begin; i < r.end; ++i)
      for (std::uint32_t j = c.begin; j < c.end; ++j) ++hits[i * cols_p.size() + j];
    if (l.admissible) {
      ++admissible;
      CHECK(std::min(r.box.diameter(), c.support.diameter()) <= eta * r.box.distance(c.support));
    } else {
      CHECK((r.leaf() || c.leaf()));
    }
  }
  CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
  CHECK(admissible > leaves.size() / 4);
}

// 1 / |x - y| between two point clouds, one dof per entity.
class CoulombKernel final : public StripKernel {
 public:
  CoulombKernel(const std::vector<Vec3>& x, const std::vector<Vec3>& y, const ClusterTree& rx,
                const ClusterTree& cy)
      : x_(x), y_(y), rx_(rx), cy_(cy) {}
  double entry(std::uint32_t i, std::uint32_t j) const { return 1.0 / norm(x_[i] - y_[j]); }
  int row_dofs() const override { return 1; }
  int col_dofs() const override { return 1; }
  void row_strip(std::uint32_t p, const Cluster& cols,
                 Eigen::Ref<Eigen::MatrixXd> out) const override {
    for (std::uint32_t q = cols.begin; q < cols.end; ++q)
      out(0, q - cols.begin) = entry(rx_.order[p], cy_.order[q]);
  }
  void col_strip(std::uint32_t q, const Cluster& rows,
                 Eigen::Ref<Eigen::MatrixXd> out) const override {
    for (std::uint32_t p = rows.begin; p < rows.end; ++p)
      out(p - rows.begin, 0) = entry(rx_.order[p], cy_.order[q]);
  }

 private:
  const std::vector<Vec3>&x_, &y_;
  const ClusterTree &rx_, &cy_;
};

TEST_CASE("ACA+ and recompression reproduce a smooth kernel block to the tolerance") {
  const auto x = random_points(300, {0, 0, 0}, {1, 1, 1}, 11);
  const auto y = random_points(400, {3, 0.5, 0}, {4, 2, 1}, 12);
  const ClusterTree rx = build_cluster_tree(x, point_boxes(x), 1000),
                    cy = build_cluster_tree(y, point_boxes(y), 1000);
  const CoulombKernel kernel(x, y, rx, cy);
  Eigen::MatrixXd exact(300, 400);
  for (std::uint32_t p = 0; p < 300; ++p)
    for (std::uint32_t q = 0; q < 400; ++q) exact(p, q) = kernel.entry(rx.order[p], cy.order[q]);
  for (double eps : {1e-4, 1e-7}) {
    LowRank lr;
    REQUIRE(cross_approximation(kernel, rx.clusters[0], cy.clusters[0], eps, 170, lr));
    const double aca_error = (exact - lr.U * lr.V.transpose()).norm() / exact.norm();
    const Eigen::Index aca_rank = lr.rank();
    recompress(lr, eps);
    const double error = (exact - lr.U * lr.V.transpose()).norm() / exact.norm();
    std::printf("ACA+ eps %.0e: rank %ld -> %ld after recompression, error %.2e -> %.2e\n", eps,
                long(aca_rank), long(lr.rank()), aca_error, error);
    CHECK(aca_error < 3 * eps);
    CHECK(error < 5 * eps);
    CHECK(lr.rank() <= aca_rank);
    CHECK(lr.rank() < 60);
  }
  // A rank cap below what the accuracy needs is reported, not truncated silently.
  LowRank capped;
  CHECK_FALSE(cross_approximation(kernel, rx.clusters[0], cy.clusters[0], 1e-10, 3, capped));
}

// The Kelvin traction kernel T(x - y) for a fixed normal between two point
// clouds: 3 x 3 dofs per pair of entities, not symmetric.
class TractionCloudKernel final : public StripKernel {
 public:
  TractionCloudKernel(const std::vector<Vec3>& x, const std::vector<Vec3>& y, const ClusterTree& rx,
                      const ClusterTree& cy)
      : x_(x), y_(y), rx_(rx), cy_(cy) {}
  Mat3 entry(std::uint32_t i, std::uint32_t j) const {
    Mat3 T;
    kelvin_t(elastic_, y_[j] - x_[i], Vec3{0.6, 0.0, 0.8}, T);
    return T;
  }
  int row_dofs() const override { return 3; }
  int col_dofs() const override { return 3; }
  void row_strip(std::uint32_t p, const Cluster& cols,
                 Eigen::Ref<Eigen::MatrixXd> out) const override {
    for (std::uint32_t q = cols.begin; q < cols.end; ++q) {
      const Mat3 T = entry(rx_.order[p], cy_.order[q]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out(r, 3 * (q - cols.begin) + c) = T[3 * r + c];
    }
  }
  void col_strip(std::uint32_t q, const Cluster& rows,
                 Eigen::Ref<Eigen::MatrixXd> out) const override {
    for (std::uint32_t p = rows.begin; p < rows.end; ++p) {
      const Mat3 T = entry(rx_.order[p], cy_.order[q]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out(3 * (p - rows.begin) + r, c) = T[3 * r + c];
    }
  }

 private:
  const std::vector<Vec3>&x_, &y_;
  const ClusterTree &rx_, &cy_;
  ElasticConstants elastic_{30000.0, 0.2};
};

TEST_CASE("ACA+ by entity: three dofs per entity from one strip each, to the tolerance") {
  const auto x = random_points(150, {0, 0, 0}, {1, 1, 1}, 21);
  const auto y = random_points(200, {0.5, 2.5, 0}, {2, 3.5, 1}, 22);
  const ClusterTree rx = build_cluster_tree(x, point_boxes(x), 1000),
                    cy = build_cluster_tree(y, point_boxes(y), 1000);
  const TractionCloudKernel kernel(x, y, rx, cy);
  Eigen::MatrixXd exact(450, 600);
  for (std::uint32_t p = 0; p < 150; ++p)
    for (std::uint32_t q = 0; q < 200; ++q) {
      const Mat3 T = kernel.entry(rx.order[p], cy.order[q]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) exact(3 * p + r, 3 * q + c) = T[3 * r + c];
    }
  for (double eps : {1e-4, 2.5e-6, 1e-8}) {
    LowRank lr;
    REQUIRE(cross_approximation(kernel, rx.clusters[0], cy.clusters[0], eps, 250, lr));
    const double aca_error = (exact - lr.U * lr.V.transpose()).norm() / exact.norm();
    const Eigen::Index aca_rank = lr.rank();
    recompress(lr, eps);
    const double error = (exact - lr.U * lr.V.transpose()).norm() / exact.norm();
    std::printf(
        "ACA+ by entity eps %.0e: rank %ld -> %ld after recompression, error %.2e -> %.2e\n", eps,
        long(aca_rank), long(lr.rank()), aca_error, error);
    CHECK(aca_error < 3 * eps);
    CHECK(error < 5 * eps);
    CHECK(lr.rank() <= aca_rank);
  }
}

std::vector<double> wall_field(const Solution& s, const char* name) {
  std::vector<double> all;
  for (const TriangleSurface& w : s.wall_results()) {
    const Field* f = w.point_fields.find(name);
    REQUIRE(f != nullptr);
    all.insert(all.end(), f->values.begin(), f->values.end());
  }
  return all;
}

double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::fabs(a[i] - b[i]));
    scale = std::max(scale, std::fabs(a[i]));
  }
  return diff / scale;
}

// Two spheres and a short tunnel near each other.
std::vector<TriangleSurface> cluster_of_openings() {
  TriangleSurface tunnel = cylinder(1.0, -3.0, 3.0, 16);
  for (Vec3& v : tunnel.vertices) v = v + Vec3{1.0, -5.0, 0.0};
  return {icosphere(2.0, 3), icosphere(1.5, 3, {6.0, 1.0, 0.5}), tunnel};
}

FieldStress general_field() {
  FieldStress f;
  f.stress = {20, 12, 30, 3, -2, 4};  // compression positive, MPa
  return f;
}

ParamValues with_method(const std::string& method, double tolerance = 1e-5) {
  ParamValues p;
  p.set("method", method);
  p.set("tolerance", tolerance);
  return p;
}

TEST_CASE("compressed and dense solves agree within ten times the tolerance") {
  const double tolerance = 1e-5;
  const auto shapes = cluster_of_openings();
  const auto dense = run_solver(shapes, general_field(), kRock, with_method("lu"));
  const auto compressed =
      run_solver(shapes, general_field(), kRock, with_method("compressed", tolerance));
  REQUIRE(compressed->stats().method.find("compressed") != std::string::npos);
  const auto& figures = dynamic_cast<const BemSolution&>(*compressed).data().compressed;
  std::printf(
      "compressed %zu nodes: %zu low-rank blocks (mean rank %.1f, max %d), %.0f%% of dense memory, "
      "%d "
      "iterations\n",
      compressed->stats().nodes, figures.low_rank_blocks, figures.mean_rank, figures.max_rank,
      100 * figures.matrix_bytes / figures.dense_bytes, compressed->stats().iterations);
  CHECK(figures.low_rank_blocks > 0);
  CHECK(figures.matrix_bytes < 0.8 * figures.dense_bytes);
  CHECK(compressed->stats().iterations > 0);
  const double du = relative_difference(wall_field(*dense, "displacement"),
                                        wall_field(*compressed, "displacement"));
  const double ds =
      relative_difference(wall_field(*dense, "stress"), wall_field(*compressed, "stress"));
  std::vector<Vec3> points = shell_points(3.0, 30);
  for (const Vec3& p : shell_points(2.5, 20, {6.0, 1.0, 0.5})) points.push_back(p);
  SilentProgress progress;
  const auto rd = dense->evaluate(points, progress), rc = compressed->evaluate(points, progress);
  std::vector<double> sd, sc, ud, uc;
  for (std::size_t k = 0; k < points.size(); ++k) {
    REQUIRE_FALSE(rd[k].inside);
    sd.insert(sd.end(), rd[k].stress.begin(), rd[k].stress.end());
    sc.insert(sc.end(), rc[k].stress.begin(), rc[k].stress.end());
    ud.insert(ud.end(), {rd[k].displacement.x, rd[k].displacement.y, rd[k].displacement.z});
    uc.insert(uc.end(), {rc[k].displacement.x, rc[k].displacement.y, rc[k].displacement.z});
  }
  const double dsi = relative_difference(sd, sc), dui = relative_difference(ud, uc);
  std::printf(
      "compressed vs dense: wall u %.2e, wall stress %.2e, interior stress %.2e, interior u %.2e\n",
      du, ds, dsi, dui);
  CHECK(du < 10 * tolerance);
  CHECK(ds < 10 * tolerance);
  CHECK(dsi < 10 * tolerance);
  CHECK(dui < 10 * tolerance);
}

TEST_CASE("compressed solve: the same result for one or two threads, auto takes it where it pays") {
  ParamValues one = with_method("compressed"), two = with_method("compressed");
  one.set("threads", 1LL);
  two.set("threads", 2LL);
  // 2,562 nodes: enough rows for the products of H to use both threads.
  const auto a = run_solver({icosphere(1.0, 4)}, general_field(), kRock, one);
  const auto b = run_solver({icosphere(1.0, 4)}, general_field(), kRock, two);
  CHECK(wall_field(*a, "displacement") == wall_field(*b, "displacement"));
  CHECK(wall_field(*a, "stress") == wall_field(*b, "stress"));
  // Above compressed_min_nodes, auto takes the compressed solver when its
  // estimated matrix holds below 50% of the dense one's numbers: four spheres far apart
  // (mostly low-rank interactions), not one sphere of as many nodes.
  ParamValues automatic;
  automatic.set("compressed_min_nodes", 600LL);
  std::vector<TriangleSurface> apart;
  for (int k = 0; k < 4; ++k) apart.push_back(icosphere(1.0, 3, {12.0 * k, 0, 0}));
  CHECK(run_solver(apart, general_field(), kRock, automatic)->stats().method.find("compressed") ==
        0);
  const std::string one_sphere =
      run_solver({icosphere(1.0, 4)}, general_field(), kRock, automatic)->stats().method;
  CHECK(one_sphere == "GMRES + block Jacobi");  // the dense GMRES above lu_max_nodes
  CHECK(run_solver({icosphere(1.0, 2)}, general_field(), kRock, automatic)->stats().method ==
        "dense LU");
}

// Two stopes (closed boxes) with a 10 m pillar between them: flat faces
// facing each other need higher ranks than a sphere.
std::vector<TriangleSurface> two_stopes() {
  return {closed_box({0, 0, 0}, {15, 25, 30}, 2.5), closed_box({25, 0, 0}, {40, 25, 30}, 2.5)};
}

TEST_CASE("two stopes: compressed and dense LU agree within ten times the tolerance") {
  const double tolerance = 1e-5;
  const auto dense = run_solver(two_stopes(), general_field(), kRock, with_method("lu"));
  const auto compressed =
      run_solver(two_stopes(), general_field(), kRock, with_method("compressed", tolerance));
  const double ds =
      relative_difference(wall_field(*dense, "stress"), wall_field(*compressed, "stress"));
  const double du = relative_difference(wall_field(*dense, "displacement"),
                                        wall_field(*compressed, "displacement"));
  // In the pillar between them and above the block.
  std::vector<Vec3> points;
  for (int k = 0; k < 5; ++k) points.push_back({17.0 + 1.5 * k, 12.5, 15.0});
  for (int k = 0; k < 5; ++k) points.push_back({8.0 * k, 12.0, 38.0});
  SilentProgress progress;
  const auto rd = dense->evaluate(points, progress), rc = compressed->evaluate(points, progress);
  std::vector<double> sd, sc;
  for (std::size_t k = 0; k < points.size(); ++k) {
    REQUIRE_FALSE(rd[k].inside);
    sd.insert(sd.end(), rd[k].stress.begin(), rd[k].stress.end());
    sc.insert(sc.end(), rc[k].stress.begin(), rc[k].stress.end());
  }
  const double dsi = relative_difference(sd, sc);
  std::printf("two stopes, compressed vs LU: wall stress %.2e, wall u %.2e, rock stress %.2e\n", ds,
              du, dsi);
  CHECK(ds < 10 * tolerance);
  CHECK(du < 10 * tolerance);
  CHECK(dsi < 10 * tolerance);
}

TEST_CASE("the estimate of the matrix is never below what is stored, and close to it") {
  const auto model = GENERATE(as<std::string>{}, "sphere", "openings", "stopes");
  const std::vector<TriangleSurface> shapes = model == "sphere"     ? std::vector{icosphere(1.0, 4)}
                                              : model == "openings" ? cluster_of_openings()
                                                                    : two_stopes();
  const auto solution = run_solver(shapes, general_field(), kRock, with_method("compressed"));
  const auto& f = dynamic_cast<const BemSolution&>(*solution).data().compressed;
  std::printf("%s, %zu nodes: H estimated %.1f MB, stored %.1f MB (mean rank %.1f)\n",
              model.c_str(), solution->stats().nodes, f.estimated_matrix_bytes / 1e6,
              f.matrix_bytes / 1e6, f.mean_rank);
  CHECK(f.estimated_matrix_bytes >= f.matrix_bytes);
  CHECK(f.estimated_matrix_bytes <= 1.2 * f.matrix_bytes);
  CHECK(f.estimated_bytes > f.estimated_matrix_bytes);  // the Krylov basis and Jacobi on top
}

TEST_CASE("a model that would not fit in memory is refused with the estimate and what to change") {
  ParamValues tight = with_method("compressed");
  tight.set("memory_limit", 0.001);  // 1 MB
  CHECK_THROWS_WITH(
      run_solver({icosphere(1.0, 3)}, general_field(), kRock, tight),
      Catch::Contains("compressed solver needs about") && Catch::Contains("tolerance"));
  tight.set("method", std::string("dense"));
  CHECK_THROWS_WITH(
      run_solver({icosphere(1.0, 3)}, general_field(), kRock, tight),
      Catch::Contains("dense LU solver needs about") && Catch::Contains("compressed"));
  // auto falls back to the compressed solver when only that fits.
  ParamValues fits;
  fits.set("memory_limit", 0.05);  // 50 MB: dense LU of 642 nodes needs 59 MB
  CHECK(run_solver({icosphere(1.0, 3)}, general_field(), kRock, fits)
            ->stats()
            .method.find("compressed") == 0);
}

}  // namespace
}  // namespace adit::bem::test
