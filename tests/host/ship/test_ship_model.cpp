// The time-domain ship model's building blocks: Cummins' integrator with a memory
// kernel against its frequency-domain solution, free roll decay with 2.5 % critical damping,
// JONSWAP seas, and the frozen inertia of a chamfered tank's liquid.
#include "host/ship/cummins.hpp"
#include "host/ship/radiation_state_space.hpp"
#include "host/ship/ship_model.hpp"
#include "host/ship/waves.hpp"
#include "host/tank/section.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

using namespace shipslosh::ship;
namespace tank = shipslosh::tank;

TEST_CASE("Cummins' integrator reproduces the frequency-domain response with memory",
          "[ship][cummins]") {
  // Heave with K(t) = k0 exp(-lambda t): its transform int K e^{i w t} dt = k0 / (lambda - i w),
  // so the steady amplitude is |F0 / (C - w^2 M - i w (B + k0 / (lambda - i w)))|.
  const double m = 2.0, c = 50.0, bv = 0.4, k0 = 3.0, lambda = 1.5;
  const double wn = std::sqrt(c / m), omega = 0.7 * wn, period = 2 * M_PI / omega, F0 = 10;
  CumminsModel model;
  model.dt = period / 200;
  model.inertia(2, 2) = m;
  model.stiffness = Matrix6::Identity();
  model.stiffness(2, 2) = c;
  model.damping(2, 2) = bv;
  for (double t = 0; t < 30 / lambda; t += model.dt) {
    Matrix6 k = Matrix6::Zero();
    k(2, 2) = k0 * std::exp(-lambda * t);
    model.kernel.push_back(k);
  }
  CumminsIntegrator ship(model, Vector6::Zero(), Vector6::Zero(), Vector6::Zero());
  auto force = [&](double t) {
    const double ramp = t < 5 * period ? 0.5 * (1 - std::cos(M_PI * t / (5 * period))) : 1.0;
    Vector6 f = Vector6::Zero();
    f(2) = ramp * F0 * std::cos(omega * t);
    return f;
  };
  double peak = 0;
  while (ship.time() < 60 * period) {
    ship.step(force(ship.time() + model.dt));
    if (ship.time() > 50 * period)
      peak = std::max(peak, std::abs(ship.position()(2)));
  }
  const std::complex<double> I(0, 1);
  const std::complex<double> memory = k0 / (lambda - I * omega);
  const double expected = F0 / std::abs(c - omega * omega * m - I * omega * (bv + memory));
  std::printf("Cummins with memory: steady heave %.6f, frequency domain %.6f (%+.3f %%)\n", peak,
              expected, 100 * (peak / expected - 1));
  CHECK(std::abs(peak / expected - 1) < 0.01);
}

TEST_CASE("free roll decay with 2.5 % of critical damping has the right decrement",
          "[ship][decay]") {
  // Free roll decay: logarithmic decrement 2 pi zeta / sqrt(1 - zeta^2) within 1 %.
  const double inertia = 4.0e6, c44 = 6.0e7, zeta = 0.025;
  CumminsModel model;
  const double wn = std::sqrt(c44 / inertia), period = 2 * M_PI / wn;
  model.dt = period / 100;
  model.inertia(3, 3) = inertia;
  model.stiffness = Matrix6::Identity();
  model.stiffness(3, 3) = c44;
  model.damping(3, 3) = 2 * zeta * std::sqrt(c44 * inertia);
  Vector6 x0 = Vector6::Zero();
  x0(3) = 0.1;
  CumminsIntegrator ship(model, x0, Vector6::Zero(), Vector6::Zero());
  std::vector<double> peaks;
  double prev2 = 0.1, prev1 = 0.1;
  while (ship.time() < 12 * period) {
    ship.step(Vector6::Zero());
    const double now = ship.position()(3);
    // A local maximum of roll, refined by the parabola through three samples.
    if (prev1 > prev2 && prev1 >= now && prev1 > 0) {
      const double denom = prev2 - 2 * prev1 + now;
      peaks.push_back(prev1 - 0.125 * (prev2 - now) * (prev2 - now) / denom);
    }
    prev2 = prev1;
    prev1 = now;
  }
  REQUIRE(peaks.size() >= 8);
  const double decrement = std::log(peaks[1] / peaks.back()) / double(peaks.size() - 2);
  const double expected = 2 * M_PI * zeta / std::sqrt(1 - zeta * zeta);
  std::printf("roll decay: decrement %.5f, expected %.5f (%+.3f %%)\n", decrement, expected,
              100 * (decrement / expected - 1));
  CHECK(std::abs(decrement / expected - 1) < 0.01);
}

TEST_CASE("a JONSWAP sea has its Hs and Tp, and a seed fixes the series", "[ship][waves]") {
  // Issue 5, check 3, with the docs/references.md sea state: Hs = 7.5 m, Tp = 15 s, gamma = 3.3.
  JonswapSpec spec;
  spec.hs = 7.5;
  spec.tp = 15;
  spec.components = 400;
  spec.seed = 42;
  const WaveField sea = WaveField::jonswap(spec);
  // Hm0 of the discretised spectrum, and of a 12-hour record sampled at 1 s.
  double m0 = 0;
  for (const auto& c : sea.components())
    m0 += 0.5 * c.amplitude * c.amplitude;
  const int n = 43200;
  double sum2 = 0;
  std::vector<double> record(n);
  for (int k = 0; k < n; ++k) {
    record[k] = sea.elevation(k * 1.0);
    sum2 += record[k] * record[k];
  }
  const double hm0_spectrum = 4 * std::sqrt(m0), hm0_record = 4 * std::sqrt(sum2 / n);
  // Tp from the record: Welch periodogram (segments of 2048 s, Hann window).
  const int seg = 2048;
  std::vector<double> power(seg / 2, 0.0);
  for (int start = 0; start + seg <= n; start += seg / 2)
    for (int f = 1; f < seg / 2; ++f) {
      std::complex<double> acc = 0;
      for (int k = 0; k < seg; ++k) {
        const double hann = 0.5 * (1 - std::cos(2 * M_PI * k / (seg - 1)));
        acc +=
            hann * record[start + k] * std::exp(std::complex<double>(0, -2 * M_PI * f * k / seg));
      }
      power[f] += std::norm(acc);
    }
  // The peak frequency by Young's (1995) fourth-power weighting, f_p = int f S^4 / int S^4: the
  // raw periodogram peak of one record wanders by a bin or two, this estimate does not.
  double num = 0, den = 0;
  for (int f = 1; f < seg / 2; ++f) {
    const double p4 = std::pow(power[f], 4);
    num += f * p4;
    den += p4;
  }
  const double tp_record = seg / (num / den);
  std::printf("JONSWAP: Hm0 %.3f m (spectrum %.3f m; docs/references.md §3: 7.508), Tp %.2f s from "
              "the record\n",
              hm0_record, hm0_spectrum, tp_record);
  CHECK(std::abs(hm0_spectrum / 7.508 - 1) < 0.01);
  CHECK(std::abs(hm0_record / 7.5 - 1) < 0.02);
  CHECK(std::abs(tp_record / 15 - 1) < 0.02);
  // The same seed gives the same series; another seed another one.
  const WaveField same = WaveField::jonswap(spec);
  spec.seed = 43;
  const WaveField other = WaveField::jonswap(spec);
  CHECK(same.elevation(123.4) == sea.elevation(123.4));
  CHECK(other.elevation(123.4) != sea.elevation(123.4));
}

TEST_CASE("Pierson-Moskowitz and ITTC spectra are JONSWAP with gamma = 1", "[ship][waves]") {
  // The ITTC two-parameter spectrum S = (173 Hs^2 / T1^4) w^-5 exp(-691 / (T1^4 w^4)); the run
  // case maps it to gamma = 1 and Tp = 1.2957 T1 (docs/case-format.md). The published constants
  // are rounded (173 for (5/16) 552.8 = 172.75): agreement to 0.2 % everywhere.
  const double hs = 5.0, t1 = 10.0, tp = 2 * M_PI / std::pow(691.0 / 1.25, 0.25) * t1;
  CHECK(std::abs(tp / t1 - 1.2957) < 1e-4);
  for (double w = 0.3; w < 2.0; w += 0.1) {
    const double ittc = 173 * hs * hs / std::pow(t1, 4) / std::pow(w, 5) *
                        std::exp(-691 / std::pow(t1, 4) / std::pow(w, 4));
    INFO("omega " << w);
    CHECK(std::abs(shipslosh::ship::jonswap_density(w, hs, tp, 1.0) / ittc - 1) < 2e-3);
  }
}

namespace {

// A heave oscillator with the memory kernel `kernel(t)` sampled at dt over `duration`.
CumminsModel heave_model(double dt, double duration, double (*kernel)(double)) {
  CumminsModel model;
  model.dt = dt;
  model.inertia(2, 2) = 2.0;
  model.stiffness = Matrix6::Identity();
  model.stiffness(2, 2) = 50.0;
  model.damping(2, 2) = 0.4;
  for (std::size_t n = 0; n * dt <= duration; ++n) {
    Matrix6 k = Matrix6::Zero();
    k(2, 2) = kernel(n * dt);
    // A small coupling into pitch, so off-diagonal pairs are exercised too.
    k(4, 2) = 0.1 * kernel(n * dt);
    model.kernel.push_back(k);
  }
  return model;
}

double exponential_kernel(double t) { return 3.0 * std::exp(-1.5 * t); }
// The shape of a radiation kernel: an oscillation decaying at a few of its periods.
double radiation_like_kernel(double t) {
  return 4.0 * std::exp(-0.4 * t) * std::cos(2.1 * t) +
         1.5 * std::exp(-1.2 * t) * std::cos(0.6 * t + 0.4);
}

} // namespace

TEST_CASE("the state-space fit realises exponential kernels at their exact order and poles",
          "[ship][state-space]") {
  const double dt = 0.05;
  const CumminsModel exp_model = heave_model(dt, 30, exponential_kernel);
  const RadiationStateSpace one = fit_radiation_state_space(exp_model.kernel, dt, {1e-9, 20});
  REQUIRE(one.pairs.size() == 2); // (heave, heave) and (pitch, heave); the zero pairs are left out
  for (const auto& p : one.pairs) {
    CHECK(p.b.size() == 1);
    CHECK(std::abs(p.a(0, 0) - std::exp(-1.5 * dt)) < 1e-10);
    CHECK(p.relative_error < 1e-9);
  }
  // Two damped oscillations are a system of order 4.
  const CumminsModel osc_model = heave_model(dt, 60, radiation_like_kernel);
  const RadiationStateSpace four = fit_radiation_state_space(osc_model.kernel, dt, {1e-8, 20});
  REQUIRE(four.pairs.size() == 2);
  for (const auto& p : four.pairs) {
    CHECK(p.b.size() == 4);
    CHECK(p.relative_error < 1e-8);
  }
  const auto k = realised_kernel(four, osc_model.kernel[0], osc_model.kernel.size());
  double worst = 0;
  for (std::size_t m = 1; m < k.size(); ++m)
    worst = std::max(worst, std::abs(k[m](2, 2) - osc_model.kernel[m](2, 2)));
  std::printf("state-space fit: order %d in all, worst |K_fit - K| %.2e (K(0) = %.2f)\n",
              four.total_order(), worst, osc_model.kernel[0](2, 2));
  CHECK(worst < 1e-7 * osc_model.kernel[0](2, 2));
  // A tolerance no stable realisation of the allowed order meets is an error, not a poor fit.
  CHECK_THROWS_AS(fit_radiation_state_space(osc_model.kernel, dt, {1e-8, 3}), std::runtime_error);
}

TEST_CASE("the state-space memory integrates as the convolution does, and resumes exactly",
          "[ship][state-space]") {
  const double dt = 0.05;
  CumminsModel conv = heave_model(dt, 60, radiation_like_kernel);
  CumminsModel ss = conv;
  ss.state_space = std::make_shared<RadiationStateSpace>(
      fit_radiation_state_space(conv.kernel, dt, {1e-10, 20}));
  // A start with velocity exercises the trapezoid's half weight on v_0.
  Vector6 v0 = Vector6::Zero();
  v0(2) = 0.3;
  auto force = [&](double t) {
    Vector6 f = Vector6::Zero();
    f(2) = 10 * std::sin(3.1 * t) + 4 * std::cos(1.3 * t);
    return f;
  };
  CumminsIntegrator a(conv, Vector6::Zero(), v0, force(0)), b(ss, Vector6::Zero(), v0, force(0));
  double worst = 0, scale = 0;
  CumminsIntegrator::State saved;
  for (int n = 1; n <= 1000; ++n) { // 50 s: within the kernel's 60 s, where both are exact
    a.step(force(n * dt));
    b.step(force(n * dt));
    worst = std::max(worst, std::abs(a.position()(2) - b.position()(2)));
    worst = std::max(worst, std::abs(a.radiation_force()(4) - b.radiation_force()(4)) / 0.1);
    scale = std::max(scale, std::abs(a.position()(2)));
    if (n == 400)
      saved = b.state();
  }
  std::printf("state-space vs convolution memory: worst heave difference %.2e of %.3f\n", worst,
              scale);
  CHECK(worst < 1e-8 * scale);
  // Resuming from a saved state continues bit for bit.
  CumminsIntegrator c(ss, Vector6::Zero(), v0, force(0));
  c.restore(saved);
  for (int n = 401; n <= 1000; ++n)
    c.step(force(n * dt));
  CHECK(c.position() == b.position());
  CHECK(c.radiation_force() == b.radiation_force());
}

TEST_CASE("a short-crested sea spreads its energy as cos^n and decorrelates along the crest",
          "[ship][waves]") {
  // The bins' shares against the moments of D = c(n) cos^n: int D cos^2 = (n + 1) / (n + 2).
  for (const double n : {2.0, 10.0}) {
    const DirectionBins bins = cosine_power_spreading(n, 15);
    double total = 0, mean_sin = 0, mean_cos2 = 0;
    for (std::size_t k = 0; k < bins.weight.size(); ++k) {
      total += bins.weight[k];
      mean_sin += bins.weight[k] * std::sin(bins.offset[k]);
      mean_cos2 += bins.weight[k] * std::cos(bins.offset[k]) * std::cos(bins.offset[k]);
    }
    std::printf("cos^%g spreading, 15 bins: mean cos^2 %.5f, exact %.5f\n", n, mean_cos2,
                (n + 1) / (n + 2));
    CHECK(std::abs(total - 1) < 1e-14);
    CHECK(std::abs(mean_sin) < 1e-14);
    CHECK(std::abs(mean_cos2 / ((n + 1) / (n + 2)) - 1) < 0.005);
  }
  // Waves travelling along +x; two points 112 m apart along the crest (k_p d = 2). Long-crested,
  // their records are the same. With cos^2 spreading the along-crest coherence of a component is
  // int (2/pi) cos^2(t) cos(k d sin t) dt = 2 J1(k d) / (k d): the discretised directions must
  // give it to 0.005 (measured 0.0016; the 15 bins alias only the short, weak components), and a
  // 12-hour record's correlation must show it within 0.05 (three standard deviations of a 12-hour
  // record's sampling error, measured over seeds 1-8: 0.016).
  JonswapSpec spec;
  spec.hs = 7.5;
  spec.tp = 15;
  spec.heading = 0;
  spec.components = 200;
  spec.seed = 5;
  const double d = 112;
  const WaveField long_crested = WaveField::jonswap(spec);
  CHECK(long_crested.elevation(321.0, 0, 0) == long_crested.elevation(321.0, 0, d));
  spec.spreading_exponent = 2;
  spec.directions = 15;
  const WaveField sea = WaveField::jonswap(spec);
  REQUIRE(sea.components().size() == 200 * 15);
  double continuous = 0, discrete = 0, energy = 0;
  for (const auto& c : sea.components()) {
    const double kd = c.omega * c.omega / 9.81 * d;
    continuous += c.amplitude * c.amplitude * 2 * std::cyl_bessel_j(1.0, kd) / kd;
    discrete += c.amplitude * c.amplitude * std::cos(kd * std::sin(c.heading));
    energy += c.amplitude * c.amplitude;
  }
  continuous /= energy, discrete /= energy;
  const int samples = 21600; // 12 h at 2 s
  double s11 = 0, s22 = 0, s12 = 0;
  for (int k = 0; k < samples; ++k) {
    const double a = sea.elevation(k * 2.0, 0, 0), b = sea.elevation(k * 2.0, 0, d);
    s11 += a * a, s22 += b * b, s12 += a * b;
  }
  const double hm0 = 4 * std::sqrt(s11 / samples), correlation = s12 / std::sqrt(s11 * s22);
  std::printf(
      "short-crested JONSWAP: Hm0 %.3f m; along-crest coherence at k_p d = 2: cos^2 theory %.4f, "
      "15 directions %.4f, 12-hour record %.4f\n",
      hm0, continuous, discrete, correlation);
  CHECK(std::abs(hm0 / 7.5 - 1) < 0.02);
  CHECK(std::abs(discrete - continuous) < 0.005);
  CHECK(std::abs(correlation - continuous) < 0.05);
  // Spreading needs bins, and bins need spreading.
  CHECK_THROWS_AS(cosine_power_spreading(0, 5), std::invalid_argument);
}

TEST_CASE("waves in finite depth are longer: the dispersion relation of the depth",
          "[ship][waves][depth]") {
  // A 10 s wave in 20 m of water: k tanh(k h) = omega^2 / g gives L = (g T^2 / 2 pi) tanh(kh),
  // shorter than deep water's 156.1 m.
  const double g = 9.81, omega = 2 * M_PI / 10, h = 20;
  WaveField deep = WaveField::regular(1.0, omega, 0.0, g), shallow = deep;
  shallow.set_depth(h);
  double k = omega * omega / g;
  for (int it = 0; it < 200; ++it)
    k = omega * omega / (g * std::tanh(k * h));
  const double length = 2 * M_PI / k, deep_length = 2 * M_PI * g / (omega * omega);
  CHECK(std::abs(length / (deep_length * std::tanh(k * h)) - 1) < 1e-12);
  for (double t : {0.0, 1.3, 4.1}) {
    // One finite-depth wavelength downstream the shallow wave repeats; the deep one does not.
    CHECK(std::abs(shallow.elevation(t, length) - shallow.elevation(t, 0)) < 1e-9);
    CHECK(std::abs(deep.elevation(t, deep_length) - deep.elevation(t, 0)) < 1e-9);
    CHECK(std::abs(deep.elevation(t, length) - deep.elevation(t, 0)) > 0.1);
  }
  shallow.set_depth(std::numeric_limits<double>::infinity());
  CHECK(shallow.elevation(2.0, 37.0) == deep.elevation(2.0, 37.0));
}

namespace {
// The mass matrix about the origin of a prism along x (length a, density rho, centred on x0)
// of a right triangle in (y, z): the right angle at (y0, z0), legs `leg_y` (signed, along y) and
// `leg_z` (signed, along z). Closed forms: area |leg_y leg_z| / 2, centroid a third of the way
// along each leg, and about it int dy^2 = A leg_y^2 / 18, int dz^2 = A leg_z^2 / 18,
// int dy dz = -A leg_y leg_z / 36.
Matrix6 triangle_prism(double a, double rho, double x0, double y0, double z0, double leg_y,
                       double leg_z) {
  const double area = std::abs(leg_y * leg_z) / 2, m = rho * a * area;
  const Eigen::Vector3d r(x0, y0 + leg_y / 3, z0 + leg_z / 3);
  const double yy = area * leg_y * leg_y / 18, zz = area * leg_z * leg_z / 18;
  const double yz = -area * leg_y * leg_z / 36;
  Eigen::Matrix3d ic = Eigen::Matrix3d::Zero();
  ic(0, 0) = rho * a * (yy + zz);
  ic(1, 1) = m * a * a / 12 + rho * a * zz;
  ic(2, 2) = m * a * a / 12 + rho * a * yy;
  ic(1, 2) = ic(2, 1) = -rho * a * yz;
  return rigid_mass_matrix(m, r, ic);
}
} // namespace

TEST_CASE("a chamfered tank's frozen liquid: the rectangle's mass matrix less its corners'",
          "[ship][liquid]") {
  // 20 x 12 x 4 m tank, its bottom centre at (10, 2, -5); lower chamfers 3 m x 1.5 m, upper
  // 2 m x 1 m. The liquid is built here from pieces whose inertia is closed-form (the rectangle
  // breadth x depth, right triangles), independently of the polygon moments the model uses.
  const double a = 20, breadth = 12, height = 4, rho = 1025;
  const double wl = 3, hl = 1.5, wu = 2, hu = 1;
  const Eigen::Vector3d bottom(10, 2, -5);
  const tank::TankSection section{breadth, height, {wl, hl}, {wu, hu}};
  // Each piece at its place in the ship frame (tank frame + bottom), its mass matrix about the
  // ship's origin: the liquid's is their signed sum.
  auto piece = [&](double y0, double z0, double leg_y, double leg_z) {
    return triangle_prism(a, rho, bottom.x(), bottom.y() + y0, bottom.z() + z0, leg_y, leg_z);
  };
  auto rectangle = [&](double depth) {
    const double m = rho * a * breadth * depth;
    const Eigen::Matrix3d ic = m / 12 *
                               Eigen::Vector3d(breadth * breadth + depth * depth,
                                               a * a + depth * depth, a * a + breadth * breadth)
                                   .asDiagonal();
    return rigid_mass_matrix(m, bottom + Eigen::Vector3d(0, 0, depth / 2), ic);
  };
  const double half = breadth / 2;
  struct Filling {
    const char* where;
    double depth;
    Matrix6 expected;
  };
  // Below the lower chamfers' top the corner cut is the whole triangle less the part above the
  // surface (a similar triangle); in the upper chamfers the upper corners' part below it.
  const double d1 = 0.9, s1 = wl * (1 - d1 / hl);
  const double d3 = 3.6, s3 = wu * (d3 - (height - hu)) / hu;
  const std::vector<Filling> fillings = {
      {"in the lower chamfers", d1,
       rectangle(d1) - piece(-half, 0, wl, hl) - piece(half, 0, -wl, hl) +
           piece(-half, d1, s1, hl - d1) + piece(half, d1, -s1, hl - d1)},
      {"on the vertical walls", 2.0,
       rectangle(2.0) - piece(-half, 0, wl, hl) - piece(half, 0, -wl, hl)},
      {"in the upper chamfers", d3,
       rectangle(d3) - piece(-half, 0, wl, hl) - piece(half, 0, -wl, hl) -
           piece(-half, d3, s3, -(d3 - (height - hu))) -
           piece(half, d3, -s3, -(d3 - (height - hu)))},
  };
  for (const Filling& f : fillings) {
    const tank::Polygon liquid = tank::clip(tank::outline(section), {0, 1}, f.depth);
    const tank::Point2 c = tank::centroid(liquid);
    const tank::AreaMoments moments = tank::second_moments(liquid);
    LiquidPrism prism;
    prism.length = a;
    prism.density = rho;
    prism.area = tank::area(liquid);
    prism.centroid = Eigen::Vector2d(c.y, c.z);
    prism.moment_yy = moments.yy;
    prism.moment_zz = moments.zz;
    prism.moment_yz = moments.yz;
    prism.bottom_centre = bottom;
    const FrozenLiquid frozen = frozen_liquid(prism);
    const double error = (frozen.mass_matrix - f.expected).cwiseAbs().maxCoeff();
    const double scale = f.expected.cwiseAbs().maxCoeff();
    std::printf("chamfered liquid %s (depth %.1f m): mass %.6g kg, largest error %.2e of %.3e\n",
                f.where, f.depth, frozen.mass, error, scale);
    CHECK(error < 1e-12 * scale);
    CHECK(std::abs(frozen.mass - f.expected(0, 0)) < 1e-12 * frozen.mass);
  }
  // A polygon's product moment, which the symmetric sections cancel: one right triangle alone.
  const tank::Polygon triangle = {{0, 0}, {3, 0}, {0, 2}};
  const tank::AreaMoments t = tank::second_moments(triangle);
  CHECK(std::abs(t.yy - 3.0 * 9 / 18) < 1e-14);
  CHECK(std::abs(t.zz - 3.0 * 4 / 18) < 1e-14);
  CHECK(std::abs(t.yz - (-3.0 * 6 / 36)) < 1e-14);
  // The rectangle the model builds for plain tanks is the same prism.
  const FrozenLiquid plain = frozen_liquid([&] {
    LiquidPrism p = LiquidPrism::rectangle(a, breadth, 2.0, rho);
    p.bottom_centre = bottom;
    return p;
  }());
  CHECK((plain.mass_matrix - rectangle(2.0)).cwiseAbs().maxCoeff() <
        1e-12 * rectangle(2.0).cwiseAbs().maxCoeff());
}
