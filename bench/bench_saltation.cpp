// Cost of saltation on the default scene: one hop per integrator, one
// impact of the impulse law, and an ensemble on all threads. Each benchmark
// reports hops (or impacts) per second and force evaluations per hop.

#include <benchmark/benchmark.h>

#include <atomic>
#include <string>

#include "saltbed/ensemble/ensemble.hpp"
#include "saltbed/impulse/impulse_law.hpp"
#include "saltbed/scene/scene_file.hpp"
#include "saltbed/support/parallel.hpp"
#include "saltbed/trajectory/saltation.hpp"

namespace {

saltbed::Scene default_scene() {
  return saltbed::load_scene(SALTBED_ASSETS_DIR "/scenes/default.toml");
}

// Simulates one trajectory of `scene` per iteration (trajectory 0, 1, ...)
// and reports hops per second and force evaluations per hop.
void run_trajectories(benchmark::State& state, const saltbed::Scene& scene) {
  const saltbed::SaltationSetup setup(scene);
  const saltbed::FlightModel model(setup.flight());
  saltbed::SaltationObserver observer;
  std::uint64_t hops = 0;
  std::uint64_t evaluations = 0;
  std::uint64_t trajectory = 0;
  for (auto _ : state) {
    const saltbed::TrajectoryResult result =
        saltbed::simulate_trajectory(setup, model, trajectory++, observer);
    hops += result.hops;
    evaluations += result.evaluations;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(hops));
  state.counters["evals_per_hop"] =
      static_cast<double>(evaluations) / static_cast<double>(hops);
}

// Argument: 0 Dormand-Prince (the scene's tolerance, 1e-5), 1 RK4, 2 explicit Euler,
// 3 exponential Euler (fixed steps of 1e-4 s).
void BM_Hop(benchmark::State& state) {
  saltbed::Scene scene = default_scene();
  constexpr saltbed::IntegratorKind kKinds[] = {
      saltbed::IntegratorKind::DormandPrince, saltbed::IntegratorKind::RungeKutta4,
      saltbed::IntegratorKind::ExplicitEuler, saltbed::IntegratorKind::ExponentialEuler};
  scene.numerics.integrator = kKinds[state.range(0)];
  scene.numerics.step = 1e-4;
  scene.run.hops = 100;
  run_trajectories(state, scene);
}
BENCHMARK(BM_Hop)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

// One 100-hop trajectory of the default scene with the Basset history on
// (effects.basset = true: issue target 3e4 hops/s), Dormand-Prince at the
// scene's tolerance. A fixed number of iterations, so that two builds
// simulate the same trajectories.
void BM_BassetHop(benchmark::State& state) {
  saltbed::Scene scene = default_scene();
  scene.effects.basset = true;
  scene.run.hops = 100;
  run_trajectories(state, scene);
}
BENCHMARK(BM_BassetHop)->Iterations(100)->Unit(benchmark::kMillisecond);

// One 100-hop trajectory of the default scene under each bed model
// (bed_model.hpp), in all_bed_models() order: 0 the paper's, 1 Sekine &
// Kikkawa, 2 Nino & Garcia, 3 Loukertchenko et al., 4 Lee & Hsu.
void BM_ModelHop(benchmark::State& state) {
  saltbed::Scene scene = default_scene();
  scene.bed_model.model = saltbed::all_bed_models()[state.range(0)];
  scene.run.hops = 100;
  const saltbed::SaltationSetup setup(scene);
  const saltbed::FlightModel model(setup.flight());
  saltbed::SaltationObserver observer;
  std::uint64_t hops = 0;
  std::uint64_t trajectory = 0;
  for (auto _ : state) {
    hops += saltbed::simulate_trajectory(setup, model, trajectory++, observer).hops;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(hops));
  state.SetLabel(std::string(saltbed::bed_model_name(scene.bed_model.model)));
}
BENCHMARK(BM_ModelHop)->DenseRange(0, saltbed::kBedModelCount - 1)->Unit(benchmark::kMillisecond);

// One impact of the impulse law (eqs. 7 to 11).
void BM_Impact(benchmark::State& state) {
  saltbed::GrainState grain;
  grain.position = Eigen::Vector2d(0.0, 1.0e-3);
  grain.velocity = Eigen::Vector2d(0.3, -0.1);
  grain.omega = -50.0;
  const saltbed::GrainProperties properties{0.25e-3, 2650.0};
  const saltbed::Sphere bed{0.0, 0.5e-3, 0.25e-3};
  const saltbed::ImpactParameters parameters;
  for (auto _ : state) {
    benchmark::DoNotOptimize(saltbed::resolve_impact(grain, properties, bed, parameters));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Impact);

// 16 trajectories of 100 hops on all cores, one model per trajectory.
void BM_Ensemble(benchmark::State& state) {
  saltbed::Scene scene = default_scene();
  scene.run.hops = 100;
  const saltbed::SaltationSetup setup(scene);
  std::uint64_t batch = 0;
  std::atomic<std::uint64_t> hops{0};
  for (auto _ : state) {
    saltbed::EnsembleOptions options;
    options.first = 16 * batch++;
    options.count = 16;
    hops += saltbed::run_ensemble(setup, options, [](std::uint64_t) {
              return std::make_unique<saltbed::SaltationObserver>();
            }).summary.hops;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(hops.load()));
}
BENCHMARK(BM_Ensemble)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
