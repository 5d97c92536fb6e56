// The SuiteSparse LDL^T behind Ipopt: residuals and inertia on KKT-shaped
// matrices, singular pivots, MA27's workspace contract, and two threads.
#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <random>
#include <thread>
#include <vector>

#include "rumex/linsolve/ma27_contract.h"
#include "rumex/linsolve/sparse_ldlt.hpp"

using rumex::linsolve::FactorStatus;
using rumex::linsolve::SparseLdlt;

namespace {

// Lower-triangle triplets of a symmetric matrix, with its dense copy.
struct Triplets {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
  Eigen::MatrixXd dense;

  void add(int i, int j, double v) {
    rows.push_back(std::max(i, j));
    cols.push_back(std::min(i, j));
    values.push_back(v);
    dense(i, j) += v;
    if (i != j) dense(j, i) += v;
  }
};

// An interior-point KKT matrix as Ipopt builds it: [H + Sigma, J^T; J, -delta I]
// with an indefinite sparse H, a sparse full-rank-ish J and every diagonal present.
Triplets random_kkt(int primal, int dual, double delta, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::bernoulli_distribution coupled(0.15);
  Triplets t;
  t.n = primal + dual;
  t.dense = Eigen::MatrixXd::Zero(t.n, t.n);
  for (int i = 0; i < primal; ++i) {
    t.add(i, i, 2.0 * value(rng));  // indefinite diagonal
    for (int j = 0; j < i; ++j)
      if (coupled(rng)) t.add(i, j, value(rng));
  }
  for (int r = 0; r < dual; ++r) {
    const int row = primal + r;
    t.add(row, row, -delta);
    t.add(row, r % primal, 1.0 + value(rng) * 0.5);  // keeps J's rows independent
    for (int j = 0; j < primal; ++j)
      if (coupled(rng) && j != r % primal) t.add(row, j, value(rng));
  }
  return t;
}

int dense_negative_eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((eigenvalues.array() < 0.0).count());
}

std::vector<double> random_rhs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> b(n);
  for (double& x : b) x = value(rng);
  return b;
}

// Normwise backward error |Ax - b| / (|A| |x| + |b|): what a stable solver
// keeps near machine precision however ill-conditioned A is.
double backward_error(const Eigen::MatrixXd& a, const std::vector<double>& x, const std::vector<double>& b) {
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(x.size()));
  const Eigen::Map<const Eigen::VectorXd> bv(b.data(), static_cast<Eigen::Index>(b.size()));
  const double a_norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  return (a * xv - bv).lpNorm<Eigen::Infinity>() / (a_norm * xv.lpNorm<Eigen::Infinity>() + bv.lpNorm<Eigen::Infinity>());
}

}  // namespace

TEST_CASE("LDL^T solves KKT-shaped indefinite systems and counts negative eigenvalues exactly") {
  int checked = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    const int primal = 5 + static_cast<int>(seed % 40), dual = 2 + static_cast<int>(seed % 17);
    const Triplets t = random_kkt(primal, dual, seed % 3 == 0 ? 1e-8 : 1e-2, seed);
    SparseLdlt ldlt(t.n, t.rows, t.cols);
    REQUIRE(ldlt.factorize(t.values) == FactorStatus::kOk);
    CHECK(ldlt.negative_eigenvalues() == dense_negative_eigenvalues(t.dense));
    const std::vector<double> b = random_rhs(t.n, seed + 1000);
    std::vector<double> x = b;
    ldlt.solve(x);
    INFO("seed " << seed);
    CHECK(backward_error(t.dense, x, b) < 1e-14);
    ++checked;
  }
  CHECK(checked == 60);
}

TEST_CASE("entries from either triangle and duplicates are summed, as MA27 does") {
  // [[4, 1, 0], [1, -3, 2], [0, 2, 5]] written with the (1,0) entry split in
  // two halves, one in each triangle, and the diagonal (2,2) split in two.
  const std::vector<int> rows{0, 1, 0, 1, 2, 2, 2};
  const std::vector<int> cols{0, 0, 1, 1, 1, 2, 2};
  const std::vector<double> values{4.0, 0.5, 0.5, -3.0, 2.0, 2.0, 3.0};
  SparseLdlt ldlt(3, rows, cols);
  REQUIRE(ldlt.factorize(values) == FactorStatus::kOk);
  Eigen::Matrix3d a;
  a << 4, 1, 0, 1, -3, 2, 0, 2, 5;
  CHECK(ldlt.negative_eigenvalues() == dense_negative_eigenvalues(a));
  std::vector<double> x{1.0, 2.0, 3.0};
  const std::vector<double> b = x;
  ldlt.solve(x);
  CHECK(backward_error(a, x, b) < 1e-15);
}

TEST_CASE("zero and tiny pivots are reported as singular, not factored into garbage") {
  SECTION("a rank-deficient matrix") {
    SparseLdlt ldlt(2, std::vector<int>{0, 1, 1}, std::vector<int>{0, 0, 1});
    CHECK(ldlt.factorize(std::vector<double>{1.0, 1.0, 1.0}) == FactorStatus::kSingular);
    CHECK(ldlt.rank() == 1);
  }
  SECTION("an empty row") {
    SparseLdlt ldlt(3, std::vector<int>{0, 2}, std::vector<int>{0, 2});
    CHECK(ldlt.factorize(std::vector<double>{2.0, 3.0}) == FactorStatus::kSingular);
  }
  SECTION("a pivot lost to cancellation, far below its row's scale") {
    SparseLdlt ldlt(2, std::vector<int>{0, 1, 1}, std::vector<int>{0, 0, 1});
    CHECK(ldlt.factorize(std::vector<double>{1e6, 1e6, 1e6 * (1.0 + 1e-16)}) == FactorStatus::kSingular);
  }
  SECTION("a zero diagonal pivoted first: no pivoting here, so Ipopt must regularize") {
    // [[0, 1], [1, 0]] is regular, but its LDL^T without pivoting is not.
    SparseLdlt ldlt(2, std::vector<int>{0, 1, 1}, std::vector<int>{0, 0, 1});
    CHECK(ldlt.factorize(std::vector<double>{0.0, 1.0, 0.0}) == FactorStatus::kSingular);
    CHECK(ldlt.factorize(std::vector<double>{1e-8, 1.0, -1e-8}) == FactorStatus::kOk);
    CHECK(ldlt.negative_eigenvalues() == 1);
  }
  SECTION("NaN") {
    SparseLdlt ldlt(1, std::vector<int>{0}, std::vector<int>{0});
    CHECK(ldlt.factorize(std::vector<double>{std::nan("")}) == FactorStatus::kSingular);
  }
}

TEST_CASE("the MA27 contract: workspace lengths, refactorization, bad indices") {
  const Triplets t = random_kkt(12, 5, 1e-4, 7);
  std::vector<int> irn, icn;
  for (std::size_t k = 0; k < t.rows.size(); ++k) irn.push_back(t.rows[k] + 1), icn.push_back(t.cols[k] + 1);
  int n = t.n, nz = static_cast<int>(irn.size());
  int icntl[RUMEX_MA27_ICNTL_LENGTH], info[RUMEX_MA27_INFO_LENGTH];
  double cntl[RUMEX_MA27_CNTL_LENGTH], ops = 0.0;
  rumex_ma27id(icntl, cntl);
  std::vector<int> ikeep(3 * n), iw(1);
  int liw = 1, nsteps = 0, iflag = 0;
  rumex_ma27ad(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), nullptr, &nsteps, &iflag, icntl, cntl,
               info, &ops);
  REQUIRE(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_OK);
  const int reals = info[RUMEX_MA27_INFO_REALS_NEEDED], ints = info[RUMEX_MA27_INFO_INTS_NEEDED];

  auto factor = [&](int la, int liw_now, std::vector<double>& a, std::vector<int>& w) {
    a.assign(std::max(la, nz), 0.0);
    std::copy(t.values.begin(), t.values.end(), a.begin());
    w.assign(liw_now, 0);
    int maxfrt = 0;
    rumex_ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, w.data(), &liw_now, ikeep.data(), &nsteps, &maxfrt,
                 nullptr, icntl, cntl, info);
    return maxfrt;
  };
  std::vector<double> a;
  std::vector<int> w;

  SECTION("too little real space: -4 and the length needed") {
    factor(reals - 1, ints, a, w);
    CHECK(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_LA_TOO_SMALL);
    CHECK(info[RUMEX_MA27_INFO_ERROR] == reals);
  }
  SECTION("too little integer space: -3 and the length needed") {
    factor(reals, ints - 1, a, w);
    CHECK(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_LIW_TOO_SMALL);
    CHECK(info[RUMEX_MA27_INFO_ERROR] == ints);
  }
  SECTION("the values survive, so factorizing again gives the same factor") {
    int maxfrt = factor(reals, ints, a, w);
    REQUIRE(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_OK);
    CHECK(info[RUMEX_MA27_INFO_NEGATIVE_EIGENVALUES] == dense_negative_eigenvalues(t.dense));
    CHECK(maxfrt == 3 * n);
    const std::vector<double> first = a;
    int la = static_cast<int>(a.size()), liw_now = static_cast<int>(w.size());
    rumex_ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, w.data(), &liw_now, ikeep.data(), &nsteps, &maxfrt,
                 nullptr, icntl, cntl, info);
    CHECK(a == first);
    std::vector<double> rhs = random_rhs(n, 3), scratch(maxfrt);
    const std::vector<double> b = rhs;
    rumex_ma27cd(&n, a.data(), &la, w.data(), &liw_now, scratch.data(), &maxfrt, rhs.data(), nullptr, &nsteps, icntl,
                 info);
    CHECK(backward_error(t.dense, rhs, b) < 1e-14);
  }
  SECTION("an index outside the matrix is ignored with warning 1, as in MA27") {
    std::vector<int> bad_irn = irn;
    bad_irn[3] = n + 1;
    rumex_ma27ad(&n, &nz, bad_irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), nullptr, &nsteps, &iflag, icntl,
                 cntl, info, &ops);
    CHECK(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_INDEX_OUT_OF_RANGE);
    CHECK(info[RUMEX_MA27_INFO_ERROR] == 1);
  }
  SECTION("a bad order") {
    int zero = 0;
    rumex_ma27ad(&zero, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), nullptr, &nsteps, &iflag, icntl,
                 cntl, info, &ops);
    CHECK(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_BAD_N);
  }
}

// The same matrix with rows and columns renumbered by `permutation`: the same
// size and number of entries, another structure.
Triplets renumbered(const Triplets& t, const std::vector<int>& permutation) {
  Triplets out;
  out.n = t.n;
  out.dense = Eigen::MatrixXd::Zero(t.n, t.n);
  for (std::size_t k = 0; k < t.rows.size(); ++k) out.add(permutation[t.rows[k]], permutation[t.cols[k]], t.values[k]);
  return out;
}

TEST_CASE("one factor array reused across values and structures, as Ipopt reuses it") {
  // The factor array keeps the permuted pattern between factorizations; it
  // must notice a new structure of the same size behind an old pattern.
  // Quasi-definite (H made positive definite, multiplier block -1e-2 I), so
  // that every renumbering factors without pivoting.
  Triplets first = random_kkt(20, 8, 1e-2, 11);
  for (std::size_t k = 0; k < first.rows.size(); ++k) {
    if (first.rows[k] == first.cols[k] && first.rows[k] < 20) {
      first.values[k] += 6.0;
      first.dense(first.rows[k], first.rows[k]) += 6.0;
    }
  }
  std::vector<int> permutation(first.n);
  for (int i = 0; i < first.n; ++i) permutation[i] = (5 * i + 3) % first.n;  // 5 and 28 are coprime
  const Triplets second = renumbered(first, permutation);
  Triplets rescaled = first;
  for (double& v : rescaled.values) v *= 1.5;
  rescaled.dense *= 1.5;

  int n = first.n, nz = static_cast<int>(first.rows.size());
  int icntl[RUMEX_MA27_ICNTL_LENGTH], info[RUMEX_MA27_INFO_LENGTH];
  double cntl[RUMEX_MA27_CNTL_LENGTH], ops = 0.0;
  rumex_ma27id(icntl, cntl);
  std::vector<int> ikeep(3 * n), iw(1);
  std::vector<int> factor_ints(1 << 14, 0);
  std::vector<double> factor_reals(1 << 14, 0.0);
  int liw = 1, nsteps = 0, iflag = 0, maxfrt = 0;
  int la = static_cast<int>(factor_reals.size()), liw_factor = static_cast<int>(factor_ints.size());

  // Analyse (when the structure is new), factor and solve into the same arrays.
  auto factor_and_solve = [&](const Triplets& t, bool analyse) {
    std::vector<int> irn, icn;
    for (std::size_t k = 0; k < t.rows.size(); ++k) irn.push_back(t.rows[k] + 1), icn.push_back(t.cols[k] + 1);
    if (analyse) {
      rumex_ma27ad(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), nullptr, &nsteps, &iflag, icntl,
                   cntl, info, &ops);
      REQUIRE(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_OK);
    }
    std::copy(t.values.begin(), t.values.end(), factor_reals.begin());
    rumex_ma27bd(&n, &nz, irn.data(), icn.data(), factor_reals.data(), &la, factor_ints.data(), &liw_factor,
                 ikeep.data(), &nsteps, &maxfrt, nullptr, icntl, cntl, info);
    REQUIRE(info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_OK);
    CHECK(info[RUMEX_MA27_INFO_NEGATIVE_EIGENVALUES] == dense_negative_eigenvalues(t.dense));
    std::vector<double> x = random_rhs(n, 5), scratch(maxfrt);
    const std::vector<double> b = x;
    rumex_ma27cd(&n, factor_reals.data(), &la, factor_ints.data(), &liw_factor, scratch.data(), &maxfrt, x.data(),
                 nullptr, &nsteps, icntl, info);
    return backward_error(t.dense, x, b);
  };
  CHECK(factor_and_solve(first, true) < 1e-14);
  CHECK(factor_and_solve(rescaled, false) < 1e-14);  // same structure, new values
  CHECK(factor_and_solve(second, true) < 1e-14);     // new structure, same n and nz
  CHECK(factor_and_solve(first, true) < 1e-14);      // and back
}

TEST_CASE("two threads factorize and solve different matrices at once, results unchanged", "[threads]") {
  struct Case {
    Triplets t;
    std::vector<double> b, x_alone;
    int negative_alone = 0;
  };
  std::vector<Case> cases;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    Case c{random_kkt(150, 60, 1e-6, 100 + seed), random_rhs(210, seed), {}, 0};
    SparseLdlt ldlt(c.t.n, c.t.rows, c.t.cols);
    REQUIRE(ldlt.factorize(c.t.values) == FactorStatus::kOk);
    c.negative_alone = ldlt.negative_eigenvalues();
    c.x_alone = c.b;
    ldlt.solve(c.x_alone);
    cases.push_back(std::move(c));
  }
  std::vector<int> mismatches(2, 0);
  auto worker = [&](int which) {
    const Case& c = cases[which];
    SparseLdlt ldlt(c.t.n, c.t.rows, c.t.cols);
    for (int repeat = 0; repeat < 300; ++repeat) {
      std::vector<double> x = c.b;
      if (ldlt.factorize(c.t.values) != FactorStatus::kOk || ldlt.negative_eigenvalues() != c.negative_alone) {
        ++mismatches[which];
        continue;
      }
      ldlt.solve(x);
      if (x != c.x_alone) ++mismatches[which];  // bit for bit
    }
  };
  std::thread first(worker, 0), second(worker, 1);
  first.join();
  second.join();
  CHECK(mismatches == std::vector<int>{0, 0});
}

TEST_CASE("SparseLdlt refuses patterns and values it cannot use") {
  CHECK_THROWS_WITH(SparseLdlt(0, std::vector<int>{}, std::vector<int>{}), Catch::Contains("at least one row"));
  CHECK_THROWS_WITH(SparseLdlt(2, std::vector<int>{0, 2}, std::vector<int>{0, 0}), Catch::Contains("outside"));
  SparseLdlt ldlt(2, std::vector<int>{0, 1}, std::vector<int>{0, 1});
  CHECK_THROWS_WITH(ldlt.factorize(std::vector<double>{1.0}), Catch::Contains("1 values for 2 entries"));
  std::vector<double> b{1.0, 2.0};
  CHECK_THROWS_WITH(ldlt.solve(b), Catch::Contains("no successful factorization"));
}
