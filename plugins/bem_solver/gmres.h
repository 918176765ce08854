// Restarted GMRES with right preconditioning for several right-hand sides
// at once: the columns iterate in lockstep, so each step is one
// matrix-matrix product of the operator.
#pragma once

#include <adit/progress.h>

#include <Eigen/Core>

#include <functional>
#include <string>

namespace adit::bem {

struct GmresProblem {
  std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)> multiply;                    // A Z
  std::function<void(const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd>)> precondition;  // M^-1 v
};

struct GmresSettings {
  double tolerance = 1e-8;  // relative residual of every column
  int max_iterations = 1000;
  int restart = 150;
  std::string stage = "solving (GMRES)";
};

struct GmresOutcome {
  int iterations = 0;     // steps of the slowest column
  double residual = 0;    // max over columns of |B - A X| / |B|
  bool converged = false;
};

Eigen::MatrixXd gmres(const GmresProblem& problem, const Eigen::MatrixXd& B, const GmresSettings& settings,
                      Progress& progress, GmresOutcome& outcome);

}  // namespace adit::bem
