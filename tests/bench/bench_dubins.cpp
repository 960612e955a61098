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
  constexpr std::size_t kChunk = 5000;
  constexpr int kRounds = 9;
  constexpr double kRadius = 20.0;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> pos(-200.0, 200.0), yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<Pose2D> a(kPairs), b(kPairs);
  for (std::size_t i = 0; i < kPairs; ++i) {
    a[i] = {pos(rng), pos(rng), yaw(rng)};
    b[i] = {pos(rng), pos(rng), yaw(rng)};
  }

  std::vector<double> ours(kPairs), theirs(kPairs, 0.0);
  // Each pass is timed in chunks of kChunk pairs, and a chunk's time is its best over the passes: on a
  // shared machine a whole pass is rarely left alone, a chunk of half a millisecond often is.
  constexpr std::size_t kChunks = kPairs / kChunk;
  std::vector<double> ours_chunk_ms(kChunks, 1e300), ompl_chunk_ms(kChunks, 1e300);
  const auto pass = [&](std::vector<double>& best_ms, auto&& one) {
    for (std::size_t c = 0; c < kChunks; ++c) {
      best_ms[c] = std::min(best_ms[c], time_ms([&] {
        for (std::size_t i = c * kChunk; i < (c + 1) * kChunk; ++i) one(i);
      }));
    }
  };
  const auto ours_one = [&](std::size_t i) { ours[i] = planning::dubins_length(a[i], b[i], kRadius); };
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
  const auto ompl_one = [&](std::size_t i) { theirs[i] = space.distance(sa[i], sb[i]); };
  // Alternating passes, so that both see the same load.
  for (int round = 0; round < kRounds; ++round) {
    pass(ours_chunk_ms, ours_one);
    pass(ompl_chunk_ms, ompl_one);
  }
  for (std::size_t i = 0; i < kPairs; ++i) space.freeState(sa[i]), space.freeState(sb[i]);
#else
  for (int round = 0; round < kRounds; ++round) pass(ours_chunk_ms, ours_one);
#endif
  double ours_ms = 0.0, ompl_ms = 0.0;
  for (std::size_t c = 0; c < kChunks; ++c) ours_ms += ours_chunk_ms[c], ompl_ms += ompl_chunk_ms[c];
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
