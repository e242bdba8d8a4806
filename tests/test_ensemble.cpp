// run_ensemble (ensemble.hpp): trajectories in parallel, each with its own
// observer, whose results do not depend on the thread count.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "saltbed/ensemble/ensemble.hpp"
#include "saltbed/error.hpp"
#include "saltbed/forces/flight_model.hpp"
#include "saltbed/scene/scene_file.hpp"
#include "saltbed/scene/scene_flight.hpp"

namespace saltbed {
namespace {

Scene small_scene() {
  Scene scene = load_scene(SALTBED_ASSETS_DIR "/scenes/default.toml");
  scene.run.hops = 10;
  return scene;
}

// Every hop's bits, in the order reported, and the end call.
struct HopLog final : SaltationObserver {
  std::vector<double> values;
  std::uint64_t ends = 0;
  std::uint64_t ended_hops = 0;
  void on_hop(const HopRecord& h) override {
    values.insert(values.end(), {static_cast<double>(h.trajectory), static_cast<double>(h.hop),
                                 h.x_start, h.x_end, h.apex_y, h.duration});
  }
  void on_trajectory_end(std::uint64_t, const TrajectoryResult& result) override {
    ++ends;
    ended_hops += result.hops;
  }
};

EnsembleResult run_logged(const SaltationSetup& setup, std::uint64_t first, std::uint64_t count,
                          unsigned threads, std::vector<HopLog>& logs) {
  logs.assign(count, HopLog{});
  std::vector<SaltationObserver*> slots;
  for (HopLog& log : logs) slots.push_back(&log);
  EnsembleOptions options;
  options.first = first;
  options.count = count;
  options.threads = threads;
  return run_ensemble(setup, options, observe_into(std::move(slots), first));
}

TEST(Ensemble, ResultsDoNotDependOnTheThreadCount) {
  const SaltationSetup setup(small_scene());
  std::vector<HopLog> one, two;
  const EnsembleResult a = run_logged(setup, 3, 8, 1, one);
  const EnsembleResult b = run_logged(setup, 3, 8, 2, two);
  EXPECT_EQ(a.summary, b.summary);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].values, two[k].values) << "trajectory " << 3 + k;
    EXPECT_EQ(one[k].ends, 1u);
    EXPECT_EQ(one[k].ended_hops, a.trajectories[k].hops);
    // Trajectory 3 + k reported to slot k.
    ASSERT_FALSE(one[k].values.empty());
    EXPECT_EQ(one[k].values[0], static_cast<double>(3 + k));
  }
  EXPECT_EQ(a.summary.trajectories, 8u);
  EXPECT_EQ(a.summary.skipped, 0u);
}

TEST(Ensemble, MatchesSimulateTrajectory) {
  const Scene scene = small_scene();
  const SaltationSetup setup(scene);
  std::vector<HopLog> logs;
  const EnsembleResult result = run_logged(setup, 0, 4, 2, logs);
  const FlightModel model(setup.flight());
  for (std::uint64_t k = 0; k < 4; ++k) {
    HopLog alone;
    const TrajectoryResult r = simulate_trajectory(setup, model, k, alone);
    EXPECT_EQ(alone.values, logs[k].values);
    EXPECT_EQ(r.hops, result.trajectories[k].hops);
    EXPECT_EQ(r.evaluations, result.trajectories[k].evaluations);
  }
}

TEST(Ensemble, SummariesOfConsecutiveBlocksMergeIntoTheWhole) {
  const SaltationSetup setup(small_scene());
  std::vector<HopLog> logs;
  const EnsembleSummary whole = run_logged(setup, 0, 6, 2, logs).summary;
  EnsembleSummary merged = run_logged(setup, 0, 2, 2, logs).summary;
  merged.merge(run_logged(setup, 2, 4, 2, logs).summary);
  EXPECT_EQ(merged, whole);
  std::uint64_t endings = 0;
  for (std::uint64_t n : whole.endings) endings += n;
  EXPECT_EQ(endings, whole.trajectories);
  EXPECT_GT(whole.hops, whole.trajectories);
  EXPECT_GT(whole.evaluations, whole.steps);
}

TEST(Ensemble, AStopSetBeforehandSkipsEveryTrajectory) {
  const SaltationSetup setup(small_scene());
  const std::atomic<bool> stop{true};
  EnsembleOptions options;
  options.count = 5;
  options.stop = &stop;
  std::atomic<int> made{0};
  const EnsembleResult result = run_ensemble(setup, options, [&](std::uint64_t) {
    ++made;
    return std::make_unique<SaltationObserver>();
  });
  EXPECT_EQ(made.load(), 0);
  EXPECT_EQ(result.summary.skipped, 5u);
  EXPECT_EQ(result.summary.trajectories, 0u);
}

TEST(Ensemble, AnObserversFailureReachesTheCaller) {
  const SaltationSetup setup(small_scene());
  struct Failing final : SaltationObserver {
    void on_trajectory_end(std::uint64_t, const TrajectoryResult&) override {
      throw std::runtime_error("disk full");
    }
  };
  EnsembleOptions options;
  options.count = 3;
  options.threads = 2;
  EXPECT_THROW(
      run_ensemble(setup, options, [](std::uint64_t) { return std::make_unique<Failing>(); }),
      std::runtime_error);
}

TEST(Ensemble, ObserveIntoRefusesATrajectoryWithoutASlot) {
  HopLog log;
  const ObserverFactory factory = observe_into({&log}, 5);
  EXPECT_NO_THROW(factory(5));
  EXPECT_THROW(factory(4), InputError);
  EXPECT_THROW(factory(6), InputError);
}

}  // namespace
}  // namespace saltbed
