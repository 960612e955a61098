#include "slalom/planning/cost_to_go_table.hpp"

#include "slalom/planning/lattice_helix.hpp"
#include "slalom/planning/lattice_successors.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace slalom::planning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::array<Direction26, 5> kFirstOctant = {Direction26(1, 0, 0), Direction26(1, 1, 0), Direction26(1, 0, 1),
                                                     Direction26(1, 1, 1), Direction26(0, 0, 1)};

int slot_of(Direction26 d) {
  for (std::size_t s = 0; s < kFirstOctant.size(); ++s)
    if (kFirstOctant[s] == d) return static_cast<int>(s);
  assert(false && "not a first-octant direction");
  return 0;
}

}  // namespace

LatticeSymmetry LatticeSymmetry::canonicalising(Direction26 d) {
  LatticeSymmetry s;
  s.sign = {d.dx() < 0 ? -1 : 1, d.dy() < 0 ? -1 : 1, d.dz() < 0 ? -1 : 1};
  s.swap_xy = std::abs(d.dx()) < std::abs(d.dy());
  return s;
}

CostToGoTable::CostToGoTable(int region, VerticalPolicy policy, const Eigen::Vector3d& cell_size)
    : region_(region), radius_((region - 1) / 2), policy_(policy), cell_size_(cell_size) {
  assert(region >= 1 && region % 2 == 1);
  assert(cell_size.x() == cell_size.y());
  for (const Direction26 d : Direction26::all()) {
    const LatticeSymmetry s = LatticeSymmetry::canonicalising(d);
    canonical_[static_cast<std::size_t>(d.index())] = {s, slot_of(s.apply(d))};
  }
  // A path that leaves the box of half-widths H and comes back into the region costs at least
  // min over axes of (2(H_a + 1) - r) S_a; grow H until every region cost is below that. The vertical
  // half-width keeps pace in metres: with thin layers (a shallow mu_max) a cube would be mostly height.
  shell_reach_ = Eigen::Vector3i(radius_, radius_, radius_ + lattice_helix(policy, cell_size).max_layers());
  int h = 2 * radius_ + 2;
  const double layers_per_cell = cell_size.x() / cell_size.z();
  while (!compute({h, h, std::max(h, static_cast<int>(std::ceil(h * layers_per_cell)))})) h += radius_ + 2;
}

std::size_t CostToGoTable::entry(int slot, const Eigen::Vector3i& o, Direction26 arrival) const {
  const int w = region_;
  const auto cell = static_cast<std::size_t>(((o.z() + radius_) * w + (o.y() + radius_)) * w + (o.x() + radius_));
  const auto per_slot = static_cast<std::size_t>(w * w * w) * Direction26::kCount;
  return static_cast<std::size_t>(slot) * per_slot + cell * Direction26::kCount +
         static_cast<std::size_t>(arrival.index());
}

bool CostToGoTable::compute(const Eigen::Vector3i& half_width) {
  half_width_ = half_width;
  const SuccessorTable successors(policy_);
  const LatticeHelix helix = lattice_helix(policy_, cell_size_);
  std::array<bool, Direction26::kCount> arrivable{};
  for (const Direction26 p : Direction26::all())
    for (const Direction26 d : successors.of(p)) arrivable[static_cast<std::size_t>(d.index())] = true;
  const int targets_per_cell = static_cast<int>(std::count(arrivable.begin(), arrivable.end(), true));
  const int targets = region_ * region_ * region_ * targets_per_cell;

  // Box states are cell * 26 + direction, cells with x fastest.
  const Eigen::Vector3i w(2 * half_width.x() + 1, 2 * half_width.y() + 1, 2 * half_width.z() + 1);
  const auto cell_of = [&](const Eigen::Vector3i& o) {
    return ((o.z() + half_width.z()) * w.y() + (o.y() + half_width.y())) * w.x() + (o.x() + half_width.x());
  };
  const auto offset_of = [&](int cell) {
    return Eigen::Vector3i(cell % w.x() - half_width.x(), (cell / w.x()) % w.y() - half_width.y(),
                           cell / (w.x() * w.y()) - half_width.z());
  };
  const auto inside = [&](const Eigen::Vector3i& o) { return (o.cwiseAbs().array() <= half_width.array()).all(); };
  // Per parent direction, its moves as (state delta, cost): the inner loop does no geometry.
  struct Move {
    std::int64_t delta;
    double cost;
  };
  std::array<std::vector<Move>, Direction26::kCount> moves;
  double min_move = std::numeric_limits<double>::infinity();
  for (const Direction26 p : Direction26::all())
    for (const Direction26 d : successors.of(p)) {
      const std::int64_t cell_delta = (std::int64_t{d.dz()} * w.y() + d.dy()) * w.x() + d.dx();
      moves[static_cast<std::size_t>(p.index())].push_back(
          {cell_delta * Direction26::kCount + d.index() - p.index(), metres(d.offset())});
      min_move = std::min(min_move, metres(d.offset()));
    }

  // Dial's buckets of width just under the shortest move are exact: a relaxation always lands in a
  // later bucket, so every entry of the current bucket already holds its final cost.
  const double width = min_move * (1.0 - 1e-9);
  struct Entry {
    double cost;
    std::uint32_t state;
  };
  std::vector<std::vector<Entry>> buckets;
  std::vector<double> dist(static_cast<std::size_t>(w.prod()) * Direction26::kCount);
  const auto per_slot = static_cast<std::size_t>(region_ * region_ * region_) * Direction26::kCount;
  costs_.assign(per_slot * kFirstOctant.size(), kInf);
  double worst = 0.0;

  for (std::size_t slot = 0; slot < kFirstOctant.size(); ++slot) {
    std::fill(dist.begin(), dist.end(), kInf);
    for (auto& b : buckets) b.clear();
    const auto push = [&](double cost, std::uint32_t state) {
      const auto k = static_cast<std::size_t>(cost / width);
      if (k >= buckets.size()) buckets.resize(k + 1);
      buckets[k].push_back({cost, state});
    };
    const auto root = static_cast<std::uint32_t>(cell_of(Eigen::Vector3i::Zero()) * Direction26::kCount +
                                                 kFirstOctant[slot].index());
    dist[root] = 0.0;
    push(0.0, root);
    int settled = 0;
    bool touched_boundary = false;
    for (std::size_t k = 0; k < buckets.size() && settled < targets; ++k) {
      for (std::size_t n = 0; n < buckets[k].size() && settled < targets; ++n) {
        const Entry e = buckets[k][n];  // by value: pushes may reallocate later buckets, never this one
        if (e.cost > dist[e.state]) continue;
        const int dir = static_cast<int>(e.state % Direction26::kCount);
        const Eigen::Vector3i o = offset_of(static_cast<int>(e.state / Direction26::kCount));
        const int reach = o.cwiseAbs().maxCoeff();
        if (reach <= radius_) {
          costs_[entry(static_cast<int>(slot), o, Direction26::from_index(dir))] = e.cost;
          if (arrivable[static_cast<std::size_t>(dir)]) {
            ++settled;
            worst = std::max(worst, e.cost);
          }
        }
        if (helix.enabled()) {
          const Direction26 parent = Direction26::from_index(dir);
          for (const int sign : {1, -1}) {
            if (!helix_allowed(parent, sign, policy_)) continue;
            for (int n = helix.min_layers; n <= helix.max_layers(); ++n) {
              const Eigen::Vector3i next = o + Eigen::Vector3i(0, 0, sign * n);
              if (!inside(next)) {
                touched_boundary = true;
                break;
              }
              const double c = e.cost + helix.length(n);
              const auto s = static_cast<std::uint32_t>(cell_of(next) * Direction26::kCount +
                                                        helix_arrival(parent, sign).index());
              if (c < dist[s]) {
                dist[s] = c;
                push(c, s);
              }
            }
          }
        }
        if ((o.cwiseAbs().array() == half_width.array()).any()) {  // on the box's face: some moves would leave it
          touched_boundary = true;
          for (const Direction26 d : successors.of(Direction26::from_index(dir))) {
            const Eigen::Vector3i next = o + d.offset();
            if (!inside(next)) continue;
            const double c = e.cost + metres(d.offset());
            const auto s = static_cast<std::uint32_t>(cell_of(next) * Direction26::kCount + d.index());
            if (c < dist[s]) {
              dist[s] = c;
              push(c, s);
            }
          }
          continue;
        }
        for (const Move& m : moves[static_cast<std::size_t>(dir)]) {
          const double c = e.cost + m.cost;
          const auto s = static_cast<std::uint32_t>(e.state + m.delta);
          if (c < dist[s]) {
            dist[s] = c;
            push(c, s);
          }
        }
      }
    }
    // Targets left unsettled are unreachable only if the box never got in the way.
    if (settled < targets && touched_boundary) return false;
  }
  const double bound =
      ((2.0 * (half_width.cast<double>().array() + 1.0) - radius_) * cell_size_.array()).minCoeff();
  if (worst > bound) return false;

  const auto by_cost = [](const ShellCell& x, const ShellCell& y) { return x.cost < y.cost; };
  for (std::size_t slot = 0; slot < kFirstOctant.size(); ++slot) {
    auto& leave = leave_shell_[slot];
    auto& enter = enter_shell_[slot];
    leave.clear();
    enter.clear();
    for (int z = -radius_; z <= radius_; ++z)
      for (int y = -radius_; y <= radius_; ++y)
        for (int x = -radius_; x <= radius_; ++x) {
          const Eigen::Vector3i o(x, y, z);
          if (o.cwiseAbs().maxCoeff() != radius_) continue;
          double from = kInf, to = kInf;
          for (const Direction26 d : Direction26::all()) {
            from = std::min(from, costs_[entry(static_cast<int>(slot), o, d)]);
            to = std::min(to, cost(d, o, kFirstOctant[slot]));  // from (s', d) to offset o arriving canonically
          }
          if (from < kInf) leave.push_back({o, from});
          if (to < kInf) enter.push_back({o, to});
        }
    // A helix jumps over the shell: a path may leave the region by a helix from any cell a inside it (to
    // a + n layers), or enter the goal's region by one (to a cell a' inside it from n layers away). Those
    // are shell crossings too, at the helix's cost (the enter entries' offsets are goal - s').
    if (helix.enabled()) {
      for (int z = -radius_; z <= radius_; ++z)
        for (int y = -radius_; y <= radius_; ++y)
          for (int x = -radius_; x <= radius_; ++x) {
            const Eigen::Vector3i o(x, y, z);
            for (const int sign : {1, -1})
              for (int n = helix.min_layers; n <= helix.max_layers(); ++n) {
                const Eigen::Vector3i jump(0, 0, sign * n);
                if (in_region(o + jump)) continue;
                double from = kInf, to = kInf;
                for (const Direction26 d : Direction26::all()) {
                  if (helix_allowed(d, sign, policy_))
                    from = std::min(from, costs_[entry(static_cast<int>(slot), o, d)] + helix.length(n));
                  // Arriving at a' (goal - a' = o) by a helix climbing `sign`, whose arrival is (., ., sign).
                  if (!d.is_vertical() && d.dz() == sign) to = std::min(to, cost(d, o, kFirstOctant[slot]) + helix.length(n));
                }
                if (from < kInf) leave.push_back({o + jump, from});
                if (to < kInf) enter.push_back({o + jump, to});
              }
          }
    }
    std::sort(leave.begin(), leave.end(), by_cost);
    std::sort(enter.begin(), enter.end(), by_cost);
  }
  return true;
}

double CostToGoTable::cost(Direction26 parent, const Eigen::Vector3i& offset, Direction26 arrival) const {
  assert(in_region(offset));
  const Canonical& c = canonical_[static_cast<std::size_t>(parent.index())];
  return costs_[entry(c.slot, c.symmetry.apply(offset), c.symmetry.apply(arrival))];
}

double CostToGoTable::paper_estimate(Direction26 parent, const Eigen::Vector3i& offset, Direction26 arrival) const {
  const Canonical& c = canonical_[static_cast<std::size_t>(parent.index())];
  const Eigen::Vector3i o = c.symmetry.apply(offset);
  const Eigen::Vector3i nearest = o.cwiseMax(-radius_).cwiseMin(radius_);
  return costs_[entry(c.slot, nearest, c.symmetry.apply(arrival))] + metres(o - nearest);
}

double CostToGoTable::shell_bound(const std::vector<ShellCell>& shell, const Eigen::Vector3i& o) const {
  // L(o - s) >= |o - s| >= the distance from o to the region box, for every shell cell s: once the cost
  // at s alone reaches best minus that, no later (costlier) shell cell can do better.
  const double to_box = metres(o - o.cwiseMax(-shell_reach_).cwiseMin(shell_reach_));
  double best = kInf;
  for (const ShellCell& s : shell) {
    if (s.cost + to_box >= best) break;
    best = std::min(best, s.cost + lattice_metres(o - s.offset));
  }
  return best;
}

double CostToGoTable::admissible_estimate(Direction26 parent, const Eigen::Vector3i& offset,
                                          Direction26 arrival) const {
  if (in_region(offset)) return cost(parent, offset, arrival);
  const Canonical& from = canonical_[static_cast<std::size_t>(parent.index())];
  const Canonical& to = canonical_[static_cast<std::size_t>(arrival.index())];
  return std::max(shell_bound(leave_shell_[static_cast<std::size_t>(from.slot)], from.symmetry.apply(offset)),
                  shell_bound(enter_shell_[static_cast<std::size_t>(to.slot)], to.symmetry.apply(offset)));
}

}  // namespace slalom::planning
