// Micro-benchmarks of the per-station hot path of a blade transient: the
// section aerodynamics (quasi-steady loads; Leishman–Beddoes derivatives +
// loads) and the airwake velocity (bundled frigate grid, linear airwake).
// Each benchmark iteration is ONE call (one station), cycling over 64
// precomputed inputs, so the reported time is the time per call.
//
// Inputs: 64 sections of an H-46-like blade (R = 7.77 m, c = 0.46 m, NACA 0012
// with its spoiler table) at low rotor speed (Ω = 2..8 rad/s, 7–29 %NR) in a
// 40 kt (20.6 m/s) wind with a ±0.3 V vertical airwake, plus pitch and flap
// motion: α covers ±180° (reverse flow on the retreating side at low Ω),
// speeds 2–80 m/s, the spoiler deployed on a quarter of the sections.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include "aero/airfoil.hpp"
#include "aero/leishman_beddoes.hpp"
#include "aero/quasi_steady.hpp"
#include "environment/frames.hpp"
#include "environment/frigate_airwake.hpp"
#include "environment/ship_environment.hpp"

namespace {

namespace aero = bladesail::aero;
namespace env = bladesail::environment;

constexpr double kPi = std::numbers::pi;
constexpr int kCount = 64;
constexpr double kRadius = 7.77, kWind = 20.58;  // m, m/s (40 kt)

std::shared_ptr<const aero::Airfoil> naca0012() {
  static const auto airfoil = std::make_shared<const aero::Airfoil>(aero::load_airfoil(
      std::filesystem::path(BLADESAIL_SOURCE_DIR) / "data/airfoils/naca0012.json"));
  return airfoil;
}

struct Station {
  aero::SectionKinematics k;
  aero::SectionGeometry g;
};

/// Deterministic sections: 16 azimuths × 4 radii, Ω cycling over 2, 4, 6, 8 rad/s.
std::array<Station, kCount> stations() {
  std::array<Station, kCount> out{};
  for (int i = 0; i < kCount; ++i) {
    const double psi = 2.0 * kPi * (i % 16) / 16.0 + 0.1 * i;
    const double r = kRadius * (0.2 + 0.8 * ((i / 16) + 0.5) / 4.0);
    const double omega = 2.0 + 2.0 * (i % 4);
    const double xi = std::cos(psi + 0.5);  // position along the wind on the disk
    Station& s = out[static_cast<std::size_t>(i)];
    s.g = {0.46, 0.25 + 0.01 * (i % 3)};
    s.k.u_t_mps = omega * r + kWind * std::sin(psi);
    s.k.u_p_mps = 0.3 * kWind * xi + 0.5 * r * omega * std::sin(2.0 * psi);  // airwake + flapping
    s.k.u_r_mps = kWind * std::cos(psi);
    s.k.u_t_dot_mps2 = kWind * omega * std::cos(psi);
    s.k.u_p_dot_mps2 = -0.3 * kWind * omega * std::sin(psi + 0.5);
    s.k.theta_rad = (2.0 + 6.0 * std::sin(3.0 * psi)) * kPi / 180.0;
    s.k.theta_dot_rad_per_s = 0.5 * omega * std::cos(3.0 * psi);
    s.k.theta_ddot_rad_per_s2 = -1.5 * omega * omega * std::sin(3.0 * psi);
    s.k.spoiler_fraction = i % 4 == 0 ? 1.0 : 0.0;
  }
  return out;
}

void quasi_steady_loads(benchmark::State& state) {
  const aero::QuasiSteadyModel model(naca0012());
  const auto in = stations();
  std::size_t i = 0;
  for (auto _ : state) {
    const Station& s = in[i++ & (kCount - 1)];
    benchmark::DoNotOptimize(model.loads({}, s.k, s.g));
  }
}
BENCHMARK(quasi_steady_loads);

void leishman_beddoes_derivatives_and_loads(benchmark::State& state) {
  const aero::LeishmanBeddoesModel model(naca0012());
  const auto in = stations();
  // States off equilibrium (lags, some beyond C_N1, vortex lift and clock running).
  std::array<aero::LeishmanBeddoesModel::State, kCount> x;
  for (int j = 0; j < kCount; ++j) {
    const Station& s = in[static_cast<std::size_t>(j)];
    x[static_cast<std::size_t>(j)] = model.initial_state(s.k, s.g);
    auto& xj = x[static_cast<std::size_t>(j)];
    xj[2] += 0.4 * std::sin(1.7 * j);
    xj[3] = std::clamp(xj[3] - 0.2 * (j % 3), 0.0, 1.0);
    xj[4] = 0.1 * (j % 5);
    xj[5] = 2.0 * (j % 6);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t n = i++ & (kCount - 1);
    const Station& s = in[n];
    benchmark::DoNotOptimize(model.derivatives(x[n], s.k, s.g));
    benchmark::DoNotOptimize(model.loads(x[n], s.k, s.g));
  }
}
BENCHMARK(leishman_beddoes_derivatives_and_loads);

/// Static table look-up alone (clean and spoiler-blended), α over ±180°.
void airfoil_table_lookup(benchmark::State& state) {
  const auto airfoil = naca0012();
  std::array<double, kCount> alpha{};
  for (int j = 0; j < kCount; ++j) alpha[static_cast<std::size_t>(j)] = -kPi + 0.0981 * j;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t n = i++ & (kCount - 1);
    benchmark::DoNotOptimize(airfoil->at(alpha[n], n % 4 == 0 ? 1.0 : 0.0));
  }
}
BENCHMARK(airfoil_table_lookup);

env::ShipEnvironment::Definition h46_over_deck() {
  env::ShipEnvironment::Definition d;
  d.wind = {kWind, 300.0 * kPi / 180.0};
  d.rotor_radius_m = kRadius;
  d.ship = {-8.0, 0.0, 5.0, 0.0};
  return d;
}

void air_velocities(benchmark::State& state, const env::ShipEnvironment& e) {
  const env::EnvironmentSnapshot snap = e.snapshot(1.0);
  std::array<Eigen::Vector3d, kCount> p;
  for (int j = 0; j < kCount; ++j) {
    const double r = kRadius * (0.2 + 0.8 * ((j / 16) + 0.5) / 4.0);
    p[static_cast<std::size_t>(j)] = env::disk_point(r, 2.0 * kPi * (j % 16) / 16.0 + 0.1 * j);
    p[static_cast<std::size_t>(j)].z() = 0.05 * r * std::sin(0.3 * j);  // blade flapping
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.air_velocity(snap, p[i++ & (kCount - 1)]));
  }
}

void air_velocity_frigate_grid(benchmark::State& state) {
  env::ShipEnvironment::Definition d = h46_over_deck();
  env::GriddedAirwake g;
  g.grid = std::make_shared<const env::AirwakeGrid>(
      env::illustrative_frigate_airwake().for_direction(1, 300.0));
  g.label = "frigate_illustrative";
  d.airwake = g;
  air_velocities(state, env::ShipEnvironment(d));
}
BENCHMARK(air_velocity_frigate_grid);

void air_velocity_linear(benchmark::State& state) {
  env::ShipEnvironment::Definition d = h46_over_deck();
  d.airwake = env::DeterministicAirwake{env::DeterministicAirwake::Kind::kLinear, 0.3};
  air_velocities(state, env::ShipEnvironment(d));
}
BENCHMARK(air_velocity_linear);

}  // namespace
