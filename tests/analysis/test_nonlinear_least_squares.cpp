// The RAII wrapper around gsl_multifit_nlinear: solution, covariance conventions, failures.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "Noise.h"
#include "analysis/NonlinearLeastSquares.h"

namespace fj::analysis {
namespace {

// y = p0 exp(-p1 x) on x = 0, 0.1, ..., 3.9.
struct Decay {
  std::vector<double> x, y;
  LeastSquaresProblem problem(bool analytic) const {
    LeastSquaresProblem p;
    p.n_residuals = x.size();
    p.n_params = 2;
    p.residuals = [this](std::span<const double> q, std::span<double> r) {
      for (std::size_t i = 0; i < x.size(); ++i) r[i] = y[i] - q[0] * std::exp(-q[1] * x[i]);
    };
    if (analytic) {
      p.jacobian = [this](std::span<const double> q, std::span<double> J) {
        for (std::size_t i = 0; i < x.size(); ++i) {
          const double e = std::exp(-q[1] * x[i]);
          J[2 * i] = -e;
          J[2 * i + 1] = q[0] * x[i] * e;
        }
      };
    }
    return p;
  }
};

Decay make_decay(double noise_sd, std::uint64_t seed) {
  Decay d;
  testing::Noise noise(seed);
  for (int i = 0; i < 40; ++i) {
    d.x.push_back(0.1 * i);
    d.y.push_back(2.5 * std::exp(-1.3 * d.x.back()) + noise_sd * noise.normal());
  }
  return d;
}

TEST(NonlinearLeastSquares, SolvesExactDataWithAndWithoutJacobian) {
  const Decay d = make_decay(0.0, 1);
  for (bool analytic : {true, false}) {
    NonlinearLeastSquares nls(d.problem(analytic));
    const double start[2] = {1.0, 0.5};
    const LeastSquaresResult r = nls.solve(start);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(r.params[0], 2.5, 1e-7);
    EXPECT_NEAR(r.params[1], 1.3, 1e-7);
    EXPECT_LT(r.chi2, 1e-14);
    EXPECT_EQ(r.dof, 38u);
  }
}

// With noise of known sd s: the scaled covariance equals the unscaled one of residuals divided
// by s, times chi^2_w/dof; and chi^2/dof estimates s^2.
TEST(NonlinearLeastSquares, CovarianceConventions) {
  const double sd = 0.02;
  const Decay d = make_decay(sd, 99);
  NonlinearLeastSquares scaled(d.problem(true));
  const double start[2] = {2.0, 1.0};
  const LeastSquaresResult a = scaled.solve(start);
  ASSERT_TRUE(a.converged) << a.message;

  LeastSquaresProblem weighted = d.problem(true);
  auto f = weighted.residuals;
  auto j = weighted.jacobian;
  weighted.residuals = [f, sd](std::span<const double> q, std::span<double> r) {
    f(q, r);
    for (double& v : r) v /= sd;
  };
  weighted.jacobian = [j, sd](std::span<const double> q, std::span<double> J) {
    j(q, J);
    for (double& v : J) v /= sd;
  };
  LeastSquaresOptions unscaled;
  unscaled.scale_covariance = false;
  NonlinearLeastSquares w(weighted, unscaled);
  const LeastSquaresResult b = w.solve(start);
  ASSERT_TRUE(b.converged) << b.message;
  EXPECT_NEAR(a.params[0], b.params[0], 1e-9);
  EXPECT_NEAR(a.params[1], b.params[1], 1e-9);
  const double reduced = b.chi2 / static_cast<double>(b.dof);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.covariance[k], b.covariance[k] * reduced, 1e-9 * std::abs(b.covariance[k]));
  }
  EXPECT_NEAR(std::sqrt(a.chi2 / a.dof), sd, 0.3 * sd);
  EXPECT_GT(a.std_errors[0], 0.0);
}

TEST(NonlinearLeastSquares, ReportsNonConvergenceAndBadResiduals) {
  const Decay d = make_decay(0.0, 1);
  LeastSquaresOptions few;
  few.max_iterations = 1;
  NonlinearLeastSquares nls(d.problem(true), few);
  const double far[2] = {100.0, 10.0};
  const LeastSquaresResult r = nls.solve(far);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("did not converge"), std::string::npos) << r.message;
  EXPECT_THROW(require_converged(r, "decay"), std::runtime_error);

  LeastSquaresProblem nan_problem = d.problem(false);
  nan_problem.residuals = [](std::span<const double> q, std::span<double> r) {
    for (double& v : r) v = std::log(q[0] - 5.0);  // NaN for q0 < 5
  };
  NonlinearLeastSquares bad(nan_problem);
  const double start[2] = {1.0, 1.0};
  const LeastSquaresResult rb = bad.solve(start);
  EXPECT_FALSE(rb.converged);
  EXPECT_NE(rb.message.find("not finite"), std::string::npos) << rb.message;
}

TEST(NonlinearLeastSquares, ReportsAnUndeterminedParameter) {
  // r depends on q0 + q1 only: J has rank 1.
  LeastSquaresProblem p;
  p.n_residuals = 5;
  p.n_params = 2;
  p.residuals = [](std::span<const double> q, std::span<double> r) {
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = q[0] + q[1] - static_cast<double>(i);
  };
  p.jacobian = [](std::span<const double>, std::span<double> J) {
    for (double& v : J) v = 1.0;
  };
  NonlinearLeastSquares nls(p);
  const double start[2] = {0.0, 0.0};
  const LeastSquaresResult r = nls.solve(start);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("not determined"), std::string::npos) << r.message;
}

TEST(NonlinearLeastSquares, RefusesTooFewResiduals) {
  LeastSquaresProblem p;
  p.n_residuals = 2;
  p.n_params = 2;
  p.residuals = [](std::span<const double>, std::span<double> r) { r[0] = r[1] = 0.0; };
  EXPECT_THROW(NonlinearLeastSquares{p}, std::invalid_argument);
}

}  // namespace
}  // namespace fj::analysis
