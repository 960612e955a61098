#include "slalom/planning/global_planner.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace slalom::planning {

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("global plan request: " + message);
}

void validate(const GlobalPlanRequest& r) {
  require(r.space != nullptr, "space: no SpaceQuery given");
  require((r.world_max.array() > r.world_min.array()).all(), "world: max must exceed min on every axis");
  require(r.limits.min_turn_radius > 0, "aircraft.min_turn_radius must be positive");
  require(r.limits.min_vertical_turn_radius > 0, "aircraft.min_vertical_turn_radius must be positive");
  require(r.limits.max_climb > 0 && r.limits.max_climb < std::numbers::pi / 2,
          "aircraft.max_climb must be in (0, 90) degrees");
  require(!r.gates.empty(), "gates: at least one gate is needed");
  require(r.settings.region >= 1 && r.settings.region % 2 == 1, "settings.region must be odd and >= 1");
  require(r.settings.clearance_margin >= 0, "settings.clearance_margin must not be negative");
  for (std::size_t i = 0; i < r.gates.size(); ++i)
    require(r.gates[i].normal.norm() > 0, "gates[" + std::to_string(i) + "].normal must not be zero");
}

template <class Allowed>
Direction26 nearest_direction(const Eigen::Vector3d& v, const Eigen::Vector3d& cell_size, Allowed allowed) {
  Direction26 best;
  double best_cos = -std::numeric_limits<double>::infinity();
  const Eigen::Vector3d u = v.normalized();
  for (const Direction26 d : Direction26::all()) {
    if (!allowed(d)) continue;
    const double c = u.dot(d.unit(cell_size));
    if (c > best_cos) {
      best_cos = c;
      best = d;
    }
  }
  return best;
}

// Weighted A* (f = g + 1.1 h) on a leg steeper than mu_max, optimal A* on the others. A steep leg is
// flown by helix moves, and its admissible estimate (the climb bound) is flat across every cell from
// which the same number of layers remains: the search expands the whole plateau of equal-cost spirals
// (issue 12's stress seed 144, a 158 m descent over 327 m for the F-16: 614 k expansions, 8 s). With
// the weight it takes 20 k, and the path is at most 10 % (measured: 0-3 %) longer.
constexpr double kSteepLegWeight = 1.1;

SearchWeights leg_weights(const AircraftLimits& limits, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  const bool steep = std::abs(d.z()) > std::tan(limits.max_climb) * d.head<2>().norm();
  return {1.0, steep ? kSteepLegWeight : 1.0};
}

}  // namespace

GlobalQuery global_query(const GlobalPlanRequest& request, const LatticeGeometry& geometry) {
  const VerticalPolicy policy = request.settings.policy;
  GlobalQuery q;
  q.start = {geometry.cell_containing(request.start.position),
             nearest_direction(request.start.direction(), geometry.cell_size,
                               [&](Direction26 d) { return can_start_with(d, policy); })};
  for (const GlobalGate& gate : request.gates)
    q.gates.push_back({geometry.cell_containing(gate.position),
                       nearest_direction(gate.normal, geometry.cell_size,
                                         [&](Direction26 d) { return can_pass_gate_with(d, policy); })});
  return q;
}

GlobalPlanContext::GlobalPlanContext(const GlobalPlanRequest& request, std::shared_ptr<const CostToGoTable> table) {
  validate(request);
  const Eigen::Vector3d cell_size = lattice_cell_size(request.limits, request.settings.policy);
  const LatticeGeometry geometry = LatticeGeometry::fit(request.world_min, request.world_max, cell_size);
  require((geometry.counts.array() < 0xffff).all(), "world: more than 65534 cells along an axis");
  require(static_cast<double>(geometry.counts.prod()) < 0.5 * std::numeric_limits<std::uint32_t>::max(),
          "world: too many lattice cells");
  if (request.settings.heuristic != GlobalHeuristicKind::euclidean)
    require(table && table->region() == request.settings.region && table->policy() == request.settings.policy &&
                table->cell_size() == cell_size,
            "settings: the cost-to-go table does not match the policy, region or cell size");
  occupancy_ = std::make_unique<LatticeOccupancy>(geometry, *request.space, request.settings.clearance_margin);
  successors_ = std::make_unique<SuccessorTable>(request.settings.policy);
  heuristic_ = std::make_unique<GlobalHeuristic>(request.settings.heuristic, cell_size, std::move(table));
  problem_ = std::make_unique<GlobalProblem>(*occupancy_, *successors_, *heuristic_, global_query(request, geometry),
                                           request.settings.helix_moves);
}

GlobalPlanResult global_plan_result(const GlobalSearch& search, const GlobalProblem& problem) {
  GlobalPlanResult r;
  r.status = search.status();
  r.stats = search.stats();
  r.geometry = problem.geometry();
  r.gate_count = problem.gate_count();
  if (search.nodes().empty()) return r;  // invalid start
  // Expanded nodes only: an open node past a gate is not yet a path the search has settled.
  for (const auto& n : search.nodes())
    if (n.status == NodeStatus::closed) r.gates_reached = std::max<std::size_t>(r.gates_reached, n.state.next_gate);
  const std::vector<GlobalState> states = search.path_states();
  const LatticeHelix& helix = problem.helix();
  std::size_t previous_waypoint = 0;  // of states[k - 1]
  for (std::size_t k = 0; k < states.size(); ++k) {
    r.path.push_back(states[k].node());
    if (k > 0 && helix.enabled() && states[k].i == states[k - 1].i && states[k].j == states[k - 1].j) {
      // Only the helix keeps the column (no vertical moves under the policies that have one).
      const int sign = states[k].k > states[k - 1].k ? 1 : -1;
      const int layers = std::abs(int{states[k].k} - int{states[k - 1].k});
      const Direction26 parent = states[k - 1].dir();
      const auto side = problem.occupancy().helix_side(states[k - 1].cell(), parent, sign, layers, helix);
      assert(side);
      const auto turn = helix_points(helix, layers, r.geometry.centre(states[k - 1].cell()), parent, sign, *side,
                                     r.geometry.cell_size.z());
      r.waypoints.insert(r.waypoints.end(), turn.begin(), turn.end() - 1);
      r.cost += helix.length(layers);
      ++r.helices;
    } else if (k > 0) {
      r.cost += r.geometry.move_length(states[k].dir());
    }
    r.waypoints.push_back(r.geometry.centre(states[k].cell()));
    if (k > 0 && r.status == SearchStatus::found && states[k].next_gate > states[k - 1].next_gate) {
      r.gate_path_index.push_back(k - 1);
      r.gate_waypoint_index.push_back(previous_waypoint);
    }
    previous_waypoint = r.waypoints.size() - 1;
  }
  return r;
}

std::string global_path_csv(const GlobalPlanResult& result) {
  std::ostringstream out;
  out.precision(10);
  out << "i,j,k,dir,x,y,z\n";
  for (const LatticeNode& node : result.path) {
    const Eigen::Vector3d p = result.geometry.centre(node.cell);
    out << node.cell.x() << ',' << node.cell.y() << ',' << node.cell.z() << ',' << node.direction.index() << ','
        << p.x() << ',' << p.y() << ',' << p.z() << '\n';
  }
  return out.str();
}

std::shared_ptr<const CostToGoTable> GlobalPlanner::table_for(const GlobalPlanRequest& request) {
  if (request.settings.heuristic == GlobalHeuristicKind::euclidean) return nullptr;
  validate(request);
  const Eigen::Vector3d cell_size = lattice_cell_size(request.limits, request.settings.policy);
  if (!table_ || table_->region() != request.settings.region || table_->policy() != request.settings.policy ||
      table_->cell_size() != cell_size)
    table_ = std::make_shared<const CostToGoTable>(request.settings.region, request.settings.policy, cell_size);
  return table_;
}

namespace {

// One leg's result appended to the course's: its first node is the previous leg's last (the exit of the
// gate before), so it is not repeated.
void append_leg(GlobalPlanResult& course, const GlobalPlanResult& leg, std::size_t gates_before) {
  const std::size_t skip = course.path.empty() ? 0 : 1;
  const std::size_t path_offset = course.path.size() - skip;
  const std::size_t waypoint_offset = course.waypoints.size() - skip;
  course.path.insert(course.path.end(), leg.path.begin() + static_cast<std::ptrdiff_t>(std::min(skip, leg.path.size())),
                     leg.path.end());
  course.waypoints.insert(course.waypoints.end(),
                          leg.waypoints.begin() + static_cast<std::ptrdiff_t>(std::min(skip, leg.waypoints.size())),
                          leg.waypoints.end());
  for (const std::size_t i : leg.gate_path_index) course.gate_path_index.push_back(path_offset + i);
  for (const std::size_t i : leg.gate_waypoint_index) course.gate_waypoint_index.push_back(waypoint_offset + i);
  course.cost += leg.cost;
  course.helices += leg.helices;
  course.gates_reached = gates_before + leg.gates_reached;
  course.stats.expanded += leg.stats.expanded;
  course.stats.revisited += leg.stats.revisited;
  course.stats.generated += leg.stats.generated;
  course.stats.reopened += leg.stats.reopened;
}

}  // namespace

GlobalPlanResult GlobalPlanner::plan(const GlobalPlanRequest& request, const StopCondition& stop, SearchTrace* trace) {
  auto table = table_for(request);
  const auto t0 = std::chrono::steady_clock::now();
  const GlobalPlanContext context(request, table);
  const GlobalProblem& course = context.problem();
  GlobalPlanResult r;
  if (trace != nullptr || course.gate_count() < 2 || !course.gates_passable() || !course.start_valid()) {
    // One search over the whole course: what a recorded trace shows (the debugger steps the same).
    search_.set_trace(trace);
    const bool one_leg = course.gate_count() == 1;
    search_.reset(course, one_leg ? leg_weights(request.limits, request.start.position, request.gates[0].position)
                                  : SearchWeights{});
    search_.run(stop);
    r = global_plan_result(search_, course);
    if (search_.status() == SearchStatus::running) r.status = SearchStatus::stopped;
    search_.set_trace(nullptr);
  } else {
    // Leg by leg. Every course path passes each gate's node and leaves it by the same move, so the best
    // course path is the best legs joined, and a leg's search is not slowed by the others: in one search
    // the slack of every later leg's estimate lets every earlier leg's near-optimal states in (issue 12's
    // F-16 course: 487 k expansions in one search, a few thousand leg by leg).
    const GlobalHeuristic heuristic(request.settings.heuristic, context.geometry().cell_size, table);
    const GlobalQuery& q = course.query();
    r.geometry = context.geometry();
    r.gate_count = course.gate_count();
    r.status = SearchStatus::found;
    LatticeNode from = q.start;
    for (std::size_t k = 0; k < q.gates.size(); ++k) {
      const GlobalProblem leg(course.occupancy(), course.successors(), heuristic, GlobalQuery{from, {q.gates[k]}},
                              request.settings.helix_moves);
      StopCondition budget = stop;
      budget.max_expansions = stop.max_expansions - std::min(stop.max_expansions, r.stats.expanded);
      const Eigen::Vector3d leg_start = k == 0 ? request.start.position : request.gates[k - 1].position;
      search_.reset(leg, leg_weights(request.limits, leg_start, request.gates[k].position));
      search_.run(budget);
      GlobalPlanResult part = global_plan_result(search_, leg);
      if (search_.status() == SearchStatus::running) part.status = SearchStatus::stopped;
      append_leg(r, part, k);
      if (part.status != SearchStatus::found) {
        r.status = part.status;
        r.gate_path_index.clear();  // found only, as for one search
        r.gate_waypoint_index.clear();
        break;
      }
      const Direction26 d = q.gates[k].direction;
      from = {q.gates[k].cell + d.offset(), d};
    }
  }
  r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace slalom::planning
