// Recompression of low-rank factors against blocks whose singular values
// are known by construction: the truncated rank is the exact one, the
// error stays within the tolerance, and factors whose Gram matrix is
// singular (repeated columns) take the Householder path to the same result.
#include "low_rank.h"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <random>

namespace adit::bem {
namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = n(gen);
  return m;
}

Eigen::MatrixXd orthonormal(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(random_matrix(rows, cols, seed));
  return qr.householderQ() * Eigen::MatrixXd::Identity(rows, cols);
}

// A = X diag(s) Y^T with s_j = 10^(-j/2), handed over as skewed factors
// U = X diag(s) M, V = Y M^-T (M random, so U and V are far from orthogonal).
struct KnownBlock {
  Eigen::MatrixXd exact;
  Eigen::VectorXd s;
  LowRank factors;
};

KnownBlock known_block(Eigen::Index m, Eigen::Index n, Eigen::Index k, unsigned seed) {
  KnownBlock b;
  b.s.resize(k);
  for (Eigen::Index j = 0; j < k; ++j) b.s(j) = std::pow(10.0, -0.5 * double(j));
  const Eigen::MatrixXd X = orthonormal(m, k, seed), Y = orthonormal(n, k, seed + 1);
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(k, k) + 0.3 * random_matrix(k, k, seed + 2);
  b.exact = X * b.s.asDiagonal() * Y.transpose();
  b.factors.U = X * b.s.asDiagonal() * M;
  b.factors.V = Y * M.inverse().transpose();
  return b;
}

// The smallest rank whose discarded singular values hold at most eps^2 of
// the squared norm.
Eigen::Index exact_rank(const Eigen::VectorXd& s, double eps) {
  Eigen::Index r = s.size();
  double tail = 0;
  while (r > 0 && tail + s(r - 1) * s(r - 1) <= eps * eps * s.squaredNorm()) {
    --r;
    tail += s(r) * s(r);
  }
  return r;
}

TEST_CASE("recompression keeps the exact truncation rank of blocks with known singular values") {
  // Tolerances between two singular values (a power of ten would sit on
  // one); the finest is below what the Gram path resolves, so QR takes it.
  for (double eps : {2e-3, 2.5e-6, 3e-8}) {
    KnownBlock b = known_block(96, 120, 30, 7);
    recompress(b.factors, eps);
    const double error = (b.exact - b.factors.U * b.factors.V.transpose()).norm() / b.exact.norm();
    CHECK(b.factors.rank() == exact_rank(b.s, eps));
    CHECK(error <= eps);
    // The discarded part is what remains, to rounding.
    const double tail = b.s.tail(b.s.size() - b.factors.rank()).norm() / b.s.norm();
    CHECK(std::fabs(error - tail) <= 1e-3 * tail + 1e-12);
  }
}

TEST_CASE("recompression of factors with a repeated column falls back to Householder QR") {
  KnownBlock b = known_block(90, 75, 12, 21);
  // U V^T unchanged with column 0 split into two equal halves: a singular Gram matrix.
  LowRank& f = b.factors;
  f.U.conservativeResize(Eigen::NoChange, 13);
  f.V.conservativeResize(Eigen::NoChange, 13);
  f.U.col(12) = f.U.col(0);
  f.V.col(0) *= 0.5;
  f.V.col(12) = f.V.col(0);
  REQUIRE((b.exact - f.U * f.V.transpose()).norm() < 1e-12 * b.exact.norm());
  const double eps = 2e-4;
  recompress(f, eps);
  CHECK(f.rank() == exact_rank(b.s, eps));
  CHECK((b.exact - f.U * f.V.transpose()).norm() / b.exact.norm() <= eps);
}

}  // namespace
}  // namespace adit::bem
