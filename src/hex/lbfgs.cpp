// Limited-memory BFGS with retraction and a backtracking line search (see lbfgs.hpp).
#include "flexhex/hex/detail/lbfgs.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace flexhex::hex {
namespace {

struct Pair {
  Eigen::VectorXd s, y;
  double rho;
};

/// The two-loop recursion: −H·g for the inverse Hessian approximation of the stored pairs,
/// scaled by sᵀy / yᵀy of the newest pair (Nocedal & Wright, eq. 7.20).
Eigen::VectorXd direction(const std::deque<Pair>& pairs, const Eigen::VectorXd& g) {
  Eigen::VectorXd q = -g;
  std::vector<double> alpha(pairs.size());
  for (std::size_t i = pairs.size(); i-- > 0;) {
    alpha[i] = pairs[i].rho * pairs[i].s.dot(q);
    q -= alpha[i] * pairs[i].y;
  }
  if (!pairs.empty()) {
    const Pair& last = pairs.back();
    q *= last.s.dot(last.y) / last.y.squaredNorm();
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const double beta = pairs[i].rho * pairs[i].y.dot(q);
    q += (alpha[i] - beta) * pairs[i].s;
  }
  return q;
}

}  // namespace

LbfgsResult minimizeLbfgs(LbfgsProblem& problem, Eigen::VectorXd& x, const LbfgsOptions& o) {
  LbfgsResult r;
  Eigen::VectorXd g(x.size()), trial(x.size()), gTrial(x.size());
  problem.retract(x, Eigen::VectorXd::Zero(x.size()), trial);
  r.energy = r.initialEnergy = problem.evaluate(trial, g);
  ++r.evaluations;
  if (!std::isfinite(r.energy)) {
    r.stop = LbfgsStop::kInadmissibleStart;
    return r;
  }
  problem.accept();
  x = trial;
  std::deque<Pair> pairs;
  int stalled = 0;
  for (;;) {
    if (r.iterations >= o.maxIterations) {
      r.stop = LbfgsStop::kIterationCap;
      return r;
    }
    if (!(g.squaredNorm() > 0)) {
      r.stop = LbfgsStop::kConverged;
      return r;
    }
    Eigen::VectorXd d = direction(pairs, g);
    problem.tangent(d);
    double slope = g.dot(d);
    if (!(slope < 0)) {  // not a descent direction (stale curvature pairs): restart
      pairs.clear();
      d = -g;
      slope = -g.squaredNorm();
    }
    // Without curvature information the step length is unknown: start from the trust bound.
    double t = pairs.empty() ? problem.maxStep(x, d) : std::min(1.0, problem.maxStep(x, d));
    if (!std::isfinite(t)) t = 1.0;
    bool accepted = false;
    double eTrial = 0;
    for (int k = 0; k < o.maxBacktracks; ++k, t *= 0.5) {
      problem.retract(x, t * d, trial);
      eTrial = problem.evaluate(trial, gTrial);
      ++r.evaluations;
      if (std::isfinite(eTrial) && eTrial <= r.energy + o.armijo * t * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      if (!pairs.empty()) {  // retry once along steepest descent before giving up
        pairs.clear();
        continue;
      }
      r.stop = LbfgsStop::kLineSearchFailed;
      return r;
    }
    problem.accept();
    ++r.iterations;
    Pair p{trial - x, gTrial - g, 0};
    const double sy = p.s.dot(p.y);
    if (sy > 1e-12 * p.s.norm() * p.y.norm()) {
      p.rho = 1 / sy;
      pairs.push_back(std::move(p));
      if (static_cast<int>(pairs.size()) > o.memory) pairs.pop_front();
    }
    const double decrease = r.energy - eTrial;
    x = trial;
    g = gTrial;
    r.energy = eTrial;
    stalled =
        decrease <= o.relativeTolerance * std::max(std::abs(eTrial), 1e-300) ? stalled + 1 : 0;
    if (stalled >= o.stallIterations) {
      r.stop = LbfgsStop::kConverged;
      return r;
    }
  }
}

}  // namespace flexhex::hex
