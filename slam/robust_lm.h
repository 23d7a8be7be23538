// Levenberg-Marquardt with Tukey bisquare weights (eq. (9) of the paper, "adapted to robust
// fitting"), for any number of parameters: the odometry and the rigid mapping solve 6, the sweep
// registration 12. An optional Gaussian prior on the parameters joins the normal equations.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace nodlab::slam {

struct LmConfig {
  int max_iterations = 15;
  double initial_lambda = 1e-4;
  // Bisquare weights with cut-off c: initial_bisquare_c_m at the first iteration, halving at each
  // one, but never below 4.685 x the residuals' robust sigma (1.4826 x their median absolute
  // value) nor below min_bisquare_c_m, so a good fit does not throw away half its points [m].
  double initial_bisquare_c_m = 1.0;
  double min_bisquare_c_m = 0.05;
  // Directions of the parameters constrained less than this (eigenvalue of J^T W J per
  // residual) are degenerate: the solution is not moved along them (Zhang 2016's solution
  // remapping), so they keep their starting value.
  double degenerate_eigenvalue = 2e-3;
  // Converged once a step is smaller than this (norm of the parameter step).
  double converged_step = 1e-6;
  // A run that reaches max_iterations still taking steps longer than this had not settled: it
  // did not converge. The cut-off closes on a schedule, so runs end at their limit; what tells a
  // settled one is how far its last step moved. 1 cm (or 10 mrad), a third of a feature's scatter:
  // 5% of the room turn's odometry runs and 2% of its mappings end above it.
  double unconverged_step = 0.01;
};

struct LmReport {
  int iterations = 0;
  // Stopped by the step test or at a minimum, or its last step was under unconverged_step.
  bool converged = false;
  double last_step = 0.0;  // norm of the last iteration's step, 0 when it was refused
  int degenerate_directions = 0;
  int inliers = 0;     // residuals with a non-zero weight at the end
  double rms_m = 0.0;  // weighted RMS residual at the end
};

namespace robust_lm {

// `scratch` holds the absolute residuals for the median, kept by the caller between iterations.
inline double CutOff(const std::vector<double>& residuals, int iteration, const LmConfig& config,
                     std::vector<double>* scratch) {
  std::vector<double>& a = *scratch;
  a.resize(residuals.size());
  for (size_t i = 0; i < a.size(); ++i) a[i] = std::abs(residuals[i]);
  double robust = 0.0;
  if (!a.empty()) {
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    robust = 4.685 * 1.4826 * a[a.size() / 2];
  }
  const double schedule = config.initial_bisquare_c_m * std::pow(0.5, iteration);
  return std::max({config.min_bisquare_c_m, schedule, robust});
}

inline double Weight(double r, double c) {
  if (std::abs(r) >= c) return 0.0;
  const double u = 1.0 - (r / c) * (r / c);
  return u * u;
}

// Tukey's rho: the robust cost LM decreases.
inline double Rho(double r, double c) {
  if (std::abs(r) >= c) return c * c / 6.0;
  const double u = 1.0 - (r / c) * (r / c);
  return c * c / 6.0 * (1.0 - u * u * u);
}

}  // namespace robust_lm

// residual(i, x, J) gives residual i at x and, when J (an Eigen::Matrix<double, 1, N>*) is not
// null, its derivative; a template parameter rather than a std::function, so that the call, made
// for every residual of every iteration, is inlined. The prior is
// 0.5 (x - prior_mean)^T prior_information (x - prior_mean), zero information for none.
template <int N, typename ResidualFn>
Eigen::Matrix<double, N, 1> SolveRobustLm(int count, const ResidualFn& residual,
                                          const Eigen::Matrix<double, N, 1>& x0,
                                          const Eigen::Matrix<double, N, N>& prior_information,
                                          const Eigen::Matrix<double, N, 1>& prior_mean,
                                          const LmConfig& config, LmReport* report) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  using Row = Eigen::Matrix<double, 1, N>;
  LmReport r;
  Vec x = x0;
  double lambda = config.initial_lambda;
  Mat keep = Mat::Identity();  // projection onto the constrained directions
  // Residuals and Jacobian rows at x, and at a trial step. A step that is taken brings its own
  // evaluation along, so each iteration evaluates the residuals once, not twice.
  std::vector<double> res(count), trial_res(count), scratch;
  Eigen::Matrix<double, Eigen::Dynamic, N> J(count, N), trial_J(count, N), Jw(count, N);
  Eigen::VectorXd rw(count);
  // Without rows, only the residuals: the last iteration's trial needs no Jacobian, since no
  // step follows it.
  const auto evaluate = [&](const Vec& at, std::vector<double>* e,
                            Eigen::Matrix<double, Eigen::Dynamic, N>* rows) {
    Row row;
    for (int i = 0; i < count; ++i) {
      if (rows == nullptr) {
        (*e)[i] = residual(i, at, nullptr);
        continue;
      }
      (*e)[i] = residual(i, at, &row);
      rows->row(i) = row;
    }
  };
  const auto prior_cost = [&](const Vec& at) {
    return 0.5 * (at - prior_mean).dot(prior_information * (at - prior_mean));
  };
  if (count > 0) evaluate(x, &res, &J);
  for (r.iterations = 0; r.iterations < config.max_iterations && count > 0; ++r.iterations) {
    const double c = robust_lm::CutOff(res, r.iterations, config, &scratch);
    // The normal equations from one blocked product of the rows scaled by sqrt(weight); rows
    // beyond the cut-off weigh nothing and are left out.
    double here = prior_cost(x);
    int weighted = 0;
    for (int i = 0; i < count; ++i) {
      here += robust_lm::Rho(res[i], c);
      const double w = robust_lm::Weight(res[i], c);
      if (w == 0.0) continue;
      const double sw = std::sqrt(w);
      Jw.row(weighted) = sw * J.row(i);
      rw[weighted++] = sw * res[i];
    }
    // J^T W J is symmetric: one triangle of it (a rank update) is half the products.
    Mat H = prior_information;
    H.template selfadjointView<Eigen::Lower>().rankUpdate(Jw.topRows(weighted).transpose());
    H = H.template selfadjointView<Eigen::Lower>();
    Vec g = prior_information * (x - prior_mean);
    g.noalias() += Jw.topRows(weighted).transpose() * rw.head(weighted);
    if (r.iterations == 0) {
      const Eigen::SelfAdjointEigenSolver<Mat> eig(H);
      Mat V = eig.eigenvectors();
      for (int k = 0; k < N; ++k) {
        if (eig.eigenvalues()[k] < config.degenerate_eigenvalue * count) {
          V.col(k).setZero();
          ++r.degenerate_directions;
        }
      }
      keep = V * V.transpose();
    }
    Mat A = H;
    A.diagonal() += lambda * H.diagonal().cwiseMax(1e-9);
    const Vec step = keep * A.ldlt().solve(-g);
    const bool last = r.iterations + 1 == config.max_iterations;
    evaluate(x + step, &trial_res, last ? nullptr : &trial_J);
    double there = prior_cost(x + step);
    for (int i = 0; i < count; ++i) there += robust_lm::Rho(trial_res[i], c);
    r.last_step = 0.0;
    if (there <= here) {
      x += step;
      r.last_step = step.norm();
      res.swap(trial_res);
      J.swap(trial_J);
      lambda = std::max(lambda / 10.0, 1e-9);
      if (step.norm() < config.converged_step) {
        r.converged = true;
        ++r.iterations;
        break;
      }
    } else if ((lambda *= 10.0) > 1e6) {
      r.converged = true;  // no step lowers the cost: a minimum
      ++r.iterations;
      break;
    }
  }
  if (!r.converged) r.converged = r.last_step < config.unconverged_step;
  const double c = robust_lm::CutOff(res, r.iterations, config, &scratch);
  double sum_w = 0.0, sum = 0.0;
  for (double e : res) {
    const double w = robust_lm::Weight(e, c);
    sum_w += w;
    sum += w * e * e;
    r.inliers += w > 0.0;
  }
  r.rms_m = sum_w > 0.0 ? std::sqrt(sum / sum_w) : 0.0;
  if (report) *report = r;
  return x;
}

}  // namespace nodlab::slam
