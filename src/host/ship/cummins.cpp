#include "host/ship/cummins.hpp"

#include "host/ship/radiation_state_space.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace shipslosh::ship {

std::vector<Matrix6> resample_kernel(const std::vector<double>& t, const std::vector<Matrix6>& k,
                                     double dt) {
  if (t.size() != k.size() || t.size() < 2)
    throw std::invalid_argument("resample_kernel: need >= 2 samples");
  std::vector<Matrix6> out;
  for (double s = t.front(); s <= t.back() + 1e-12 * dt; s += dt) {
    const auto it = std::upper_bound(t.begin(), t.end(), s);
    const std::size_t i = std::clamp<std::size_t>(std::size_t(it - t.begin()), 1, t.size() - 1);
    const double w = (s - t[i - 1]) / (t[i] - t[i - 1]);
    out.push_back((1 - w) * k[i - 1] + w * k[i]);
  }
  return out;
}

CumminsIntegrator::CumminsIntegrator(const CumminsModel& model, const Vector6& x0,
                                     const Vector6& v0, const Vector6& force0)
    : model_(model), x_(x0), v_(v0) {
  const double dt = model_.dt;
  const Matrix6 k0 = model_.kernel.empty() ? Matrix6::Zero() : model_.kernel.front();
  effective_damping_ = model_.damping + 0.5 * dt * k0;
  lhs_ = (model_.inertia + 0.5 * dt * effective_damping_ + 0.25 * dt * dt * model_.stiffness)
             .partialPivLu();
  history_.push_back(v_);
  if (model_.state_space)
    for (const auto& p : model_.state_space->pairs) {
      pair_state_.push_back(Eigen::VectorXd::Zero(p.b.size()));
      pair_start_.push_back(p.b * v_[p.col]);
      pair_ca_.push_back(p.a.transpose() * p.c);
    }
  memory_.setZero(); // the memory integral starts empty
  a_ = model_.inertia.partialPivLu().solve(force0 - model_.damping * v_ - model_.stiffness * x_);
}

// dt sum_{m=1}^{n} K_m v_{n+1-m} + dt/2 K_{n+1} v_0, truncated at the kernel's length.
Vector6 CumminsIntegrator::memory_explicit(std::size_t n_next) const {
  Vector6 r = Vector6::Zero();
  if (model_.state_space) {
    // C s_{n+1} = C (A s_n + B v_n), less half the v_0 term.
    const auto& pairs = model_.state_space->pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto& p = pairs[k];
      r[p.row] += pair_ca_[k].dot(pair_state_[k]) + p.c.dot(p.b) * v_[p.col] -
                  0.5 * p.c.dot(pair_start_[k]);
    }
    return r;
  }
  const std::size_t L = model_.kernel.size();
  if (L == 0)
    return r;
  const double dt = model_.dt;
  const std::size_t newest = history_.size() - 1; // index of v_n in history_ (v_{n_next - 1})
  for (std::size_t m = 1; m < std::min(n_next, L); ++m)
    r += dt * model_.kernel[m] * history_[newest + 1 - m];
  // The trapezoid's far end, v_0, while the kernel still reaches back to t = 0 (then the
  // history has not been trimmed yet and starts with v_0).
  if (n_next < L)
    r += 0.5 * dt * model_.kernel[n_next] * history_.front();
  return r;
}

Vector6 CumminsIntegrator::trial_acceleration(const Vector6& force_next) const {
  const double dt = model_.dt;
  const Vector6 v_pred = v_ + 0.5 * dt * a_;
  const Vector6 x_pred = x_ + dt * v_ + 0.25 * dt * dt * a_;
  return lhs_.solve(force_next - effective_damping_ * v_pred - model_.stiffness * x_pred -
                    memory_explicit(steps_ + 1));
}

void CumminsIntegrator::step(const Vector6& force_next) {
  const double dt = model_.dt;
  const std::size_t n_next = steps_ + 1;
  const Vector6 v_pred = v_ + 0.5 * dt * a_;
  const Vector6 x_pred = x_ + dt * v_ + 0.25 * dt * dt * a_;
  const Vector6 r_explicit = memory_explicit(n_next);
  const Vector6 a_next =
      lhs_.solve(force_next - effective_damping_ * v_pred - model_.stiffness * x_pred - r_explicit);
  if (model_.state_space) {
    const auto& pairs = model_.state_space->pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto& p = pairs[k];
      scratch_.noalias() = p.a * pair_state_[k];
      pair_state_[k] = scratch_ + p.b * v_[p.col];
      scratch_.noalias() = p.a * pair_start_[k];
      pair_start_[k] = scratch_;
    }
  }
  x_ = x_pred + 0.25 * dt * dt * a_next;
  v_ = v_pred + 0.5 * dt * a_next;
  a_ = a_next;
  const Matrix6 k0 = model_.kernel.empty() ? Matrix6::Zero() : model_.kernel.front();
  memory_ = r_explicit + 0.5 * dt * k0 * v_;
  if (!model_.state_space)
    history_.push_back(v_);
  // Velocities older than the kernel are never needed again (the kernel is truncated there),
  // except v_0 while the kernel still reaches it.
  if (!model_.kernel.empty() && history_.size() > model_.kernel.size() + 1)
    history_.erase(history_.begin());
  ++steps_;
  t_ += dt;
}

CumminsIntegrator::State CumminsIntegrator::state() const {
  State s{x_, v_, a_, memory_, history_, {}, steps_, t_};
  for (std::size_t k = 0; k < pair_state_.size(); ++k) {
    s.radiation_states.insert(s.radiation_states.end(), pair_state_[k].data(),
                              pair_state_[k].data() + pair_state_[k].size());
    s.radiation_states.insert(s.radiation_states.end(), pair_start_[k].data(),
                              pair_start_[k].data() + pair_start_[k].size());
  }
  return s;
}

void CumminsIntegrator::restore(const State& s) {
  x_ = s.x, v_ = s.v, a_ = s.a, memory_ = s.memory, history_ = s.history, steps_ = s.steps,
  t_ = s.t;
  std::size_t at = 0, need = 0;
  for (const auto& v : pair_state_)
    need += 2 * std::size_t(v.size());
  if (s.radiation_states.size() != need)
    throw std::runtime_error("CumminsIntegrator::restore: the state-space memory has " +
                             std::to_string(s.radiation_states.size()) +
                             " values, the model needs " + std::to_string(need));
  for (std::size_t k = 0; k < pair_state_.size(); ++k) {
    for (auto* v : {&pair_state_[k], &pair_start_[k]})
      for (Eigen::Index i = 0; i < v->size(); ++i)
        (*v)[i] = s.radiation_states[at++];
  }
}

} // namespace shipslosh::ship
