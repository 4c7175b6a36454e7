// Cummins' equation in six degrees of freedom (docs/references.md §3):
//   (M + A_inf) x'' + int_0^t K(t - tau) x'(tau) d tau + B_v x' + C x = F(t),
// integrated with Newmark's average-acceleration rule (second order, no numerical damping,
// unconditionally stable) at a fixed step; the memory integral by the trapezoidal rule over the
// stored velocities, its instantaneous part K(0) dt/2 folded into the implicit damping.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <vector>

namespace shipslosh::ship {

struct RadiationStateSpace;

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct CumminsModel {
  Matrix6 inertia = Matrix6::Identity(); // M + A_inf
  Matrix6 damping = Matrix6::Zero();     // linear (viscous) damping B_v
  Matrix6 stiffness = Matrix6::Zero();   // restoring C
  std::vector<Matrix6> kernel;           // K(m dt), m = 0 .. L-1 (empty: no memory)
  double dt = 0.01;                      // [s]
  // When set (fitted to `kernel` at this dt), the memory for m >= 1 comes from it instead of the
  // convolution; K(0) still enters the implicit damping.
  std::shared_ptr<const RadiationStateSpace> state_space;
};

// Samples K(t) (given at times `t`, uniformly or not) at the model's step by linear interpolation.
std::vector<Matrix6> resample_kernel(const std::vector<double>& t, const std::vector<Matrix6>& k,
                                     double dt);

class CumminsIntegrator {
public:
  CumminsIntegrator(const CumminsModel& model, const Vector6& x0, const Vector6& v0,
                    const Vector6& force0);
  // Advances one step to t + dt, with the external force at the new time.
  void step(const Vector6& force_next);
  // The acceleration at t + dt that step(force_next) would give, without taking the step.
  Vector6 trial_acceleration(const Vector6& force_next) const;

  // Everything needed to continue exactly where it stopped (checkpoints).
  struct State {
    Vector6 x, v, a, memory;
    std::vector<Vector6> history;
    std::vector<double> radiation_states; // state-space memory: every pair's s, then q
    std::size_t steps = 0;
    double t = 0;
  };
  State state() const;
  void restore(const State& s);

  const Vector6& position() const { return x_; }
  const Vector6& velocity() const { return v_; }
  const Vector6& acceleration() const { return a_; }
  double time() const { return t_; }
  // The memory force at the current time (for output).
  Vector6 radiation_force() const { return memory_; }

private:
  Vector6 memory_explicit(std::size_t n_next) const;

  CumminsModel model_;
  Eigen::PartialPivLU<Matrix6> lhs_;
  Matrix6 effective_damping_;
  Vector6 x_, v_, a_, memory_;
  std::vector<Vector6> history_; // velocities v_0 .. v_n (bounded by the kernel length)
  // State-space memory, per fitted pair: s_n = sum_{j<n} A^(n-1-j) B v_j(col) and the start
  // term q_n = A^n B v_0(col) (the trapezoid's half weight on v_0); A^T C, for the memory without
  // forming A s.
  std::vector<Eigen::VectorXd> pair_state_, pair_start_, pair_ca_;
  Eigen::VectorXd scratch_;
  std::size_t steps_ = 0;
  double t_ = 0;
};

} // namespace shipslosh::ship
