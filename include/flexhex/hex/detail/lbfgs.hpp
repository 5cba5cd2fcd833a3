#pragma once
/// Limited-memory BFGS (Nocedal & Wright, "Numerical Optimization", 2nd ed., Alg. 7.4 and 7.5)
/// with a retraction: the problem maps a step from the current point back onto its constraint
/// set (e.g. vertices projected back onto their feature curve or surface) and returns gradients
/// already projected onto the tangent space there. A backtracking (Armijo) line search accepts
/// a trial point only if its energy is finite and sufficiently lower, so a problem that returns
/// +∞ for an inadmissible point (e.g. an inverted hex) is never left in one.

#include <Eigen/Core>
#include <limits>

namespace flexhex::hex {

/// The function being minimised, as seen by minimizeLbfgs.
class LbfgsProblem {
 public:
  virtual ~LbfgsProblem() = default;
  /// Writes the point reached from the current point x by the step d (x + d mapped back onto
  /// the constraints) into `trial`; evaluate() is called on it next.
  virtual void retract(const Eigen::VectorXd& x, const Eigen::VectorXd& d,
                       Eigen::VectorXd& trial) = 0;
  /// Energy at the last trial point and its gradient projected onto the tangent space there;
  /// +∞ if the point is not admissible.
  virtual double evaluate(const Eigen::VectorXd& trial, Eigen::VectorXd& gradient) = 0;
  /// The last evaluated trial point becomes the current one.
  virtual void accept() {}
  /// Projects a direction onto the tangent space at the current point (in place).
  virtual void tangent(Eigen::VectorXd& /*d*/) const {}
  /// The largest step length t worth trying along d from x (a trust bound, e.g. so that no
  /// vertex moves by more than a fraction of its hex size).
  [[nodiscard]] virtual double maxStep(const Eigen::VectorXd& /*x*/,
                                       const Eigen::VectorXd& /*d*/) const {
    return std::numeric_limits<double>::infinity();
  }
};

struct LbfgsOptions {
  int maxIterations = 200;
  int memory = 8;  ///< stored curvature pairs
  /// Converged when the energy falls by less than this fraction for `stallIterations`
  /// iterations in a row, or the gradient is (numerically) zero.
  double relativeTolerance = 1e-7;
  int stallIterations = 3;
  double armijo = 1e-4;
  int maxBacktracks = 30;
};

enum class LbfgsStop {
  kConverged,         ///< relative energy decrease below the tolerance, or zero gradient
  kIterationCap,      ///< maxIterations reached while still decreasing
  kLineSearchFailed,  ///< no decrease along steepest descent either (numerical floor)
  kInadmissibleStart  ///< the start point's energy is not finite
};

struct LbfgsResult {
  int iterations = 0;
  int evaluations = 0;
  double initialEnergy = 0;  ///< at the start point
  double energy = 0;         ///< at the returned point
  LbfgsStop stop = LbfgsStop::kConverged;
};

/// Minimises from x (which must satisfy the constraints); x receives the last accepted point.
LbfgsResult minimizeLbfgs(LbfgsProblem& problem, Eigen::VectorXd& x,
                          const LbfgsOptions& options = {});

}  // namespace flexhex::hex
