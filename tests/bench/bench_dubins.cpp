// slalom-bench dubins: our shortest-Dubins length against OMPL's DubinsStateSpace::distance(), on the
// same random pairs in the same run.
#include "bench.hpp"

#include "slalom/planning/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <random>

#ifdef SLALOM_HAVE_OMPL
#include <ompl/base/spaces/DubinsStateSpace.h>
#endif

namespace slalom::bench {
namespace {

using planning::Pose2D;

int run(std::span<const std::string_view>, bool json) {
  constexpr std::size_t kPairs = 200000;
  constexpr int kRounds = 9;  // best of, to shed the noise of a shared machine
  constexpr double kRadius = 20.0;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> pos(-200.0, 200.0), yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<Pose2D> a(kPairs), b(kPairs);
  for (std::size_t i = 0; i < kPairs; ++i) {
    a[i] = {pos(rng), pos(rng), yaw(rng)};
    b[i] = {pos(rng), pos(rng), yaw(rng)};
  }

  std::vector<double> ours(kPairs), theirs(kPairs, 0.0);
  const auto time_ours = [&] {
    return time_ms([&] {
      for (std::size_t i = 0; i < kPairs; ++i) ours[i] = planning::dubins_length(a[i], b[i], kRadius);
    });
  };
  double ours_ms = 1e300, ompl_ms = 1e300;
#ifdef SLALOM_HAVE_OMPL
  ompl::base::DubinsStateSpace space(kRadius);
  std::vector<ompl::base::State*> sa(kPairs), sb(kPairs);
  for (std::size_t i = 0; i < kPairs; ++i) {
    sa[i] = space.allocState();
    sb[i] = space.allocState();
    auto* s1 = sa[i]->as<ompl::base::SE2StateSpace::StateType>();
    auto* s2 = sb[i]->as<ompl::base::SE2StateSpace::StateType>();
    s1->setXY(a[i].x, a[i].y), s1->setYaw(a[i].yaw);
    s2->setXY(b[i].x, b[i].y), s2->setYaw(b[i].yaw);
  }
  // Alternating passes, so that both see the same load on a shared machine.
  for (int round = 0; round < kRounds; ++round) {
    ours_ms = std::min(ours_ms, time_ours());
    ompl_ms = std::min(ompl_ms, time_ms([&] {
      for (std::size_t i = 0; i < kPairs; ++i) theirs[i] = space.distance(sa[i], sb[i]);
    }));
  }
  for (std::size_t i = 0; i < kPairs; ++i) space.freeState(sa[i]), space.freeState(sb[i]);
#else
  for (int round = 0; round < kRounds; ++round) ours_ms = std::min(ours_ms, time_ours());
#endif
  double max_rel = 0.0;
  for (std::size_t i = 0; i < kPairs; ++i)
    if (theirs[i] > 0.0) max_rel = std::max(max_rel, std::abs(ours[i] - theirs[i]) / theirs[i]);

  const double ours_ns = ours_ms * 1e6 / kPairs;
  const double ompl_ns = ompl_ms * 1e6 / kPairs;
  char line[256];
  if (json) {
    std::snprintf(line, sizeof line,
                  "{\"pairs\": %zu, \"ours_ns\": %.1f, \"ompl_ns\": %.1f, \"speedup\": %.2f, \"max_rel_diff\": %.3g}\n",
                  kPairs, ours_ns, ompl_ns, ompl_ns / ours_ns, max_rel);
  } else {
    std::snprintf(line, sizeof line, "pairs %zu  ours %.1f ns  ompl %.1f ns  speed-up %.1fx  max rel diff %.3g\n", kPairs,
                  ours_ns, ompl_ns, ompl_ns / ours_ns, max_rel);
  }
  std::cout << line;
  return 0;
}

const bool registered = register_experiment(
    {"dubins", "shortest Dubins length: ours vs OMPL DubinsStateSpace::distance() on the same pairs", run});

}  // namespace
}  // namespace slalom::bench
