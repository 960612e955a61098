#include "slalom/scene/commands.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>

namespace slalom::scene {
namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;  // clang 14 (the fuzz build) does not deduce aggregates yet

int count_of(const Course& course, ItemRef::Kind kind) {
  switch (kind) {
    case ItemRef::Kind::start: return 1;
    case ItemRef::Kind::gate: return static_cast<int>(course.gates.size());
    case ItemRef::Kind::obstacle: return static_cast<int>(course.obstacles.size());
  }
  return 0;
}

void set_item_value(Course& course, ItemRef item, const ItemValue& value) {
  assert(item_exists(course, item));
  switch (item.kind) {
    case ItemRef::Kind::start: course.start = std::get<StartPose>(value); break;
    case ItemRef::Kind::gate: course.gates[static_cast<std::size_t>(item.index)] = std::get<Gate>(value); break;
    case ItemRef::Kind::obstacle:
      course.obstacles[static_cast<std::size_t>(item.index)] = std::get<Obstacle>(value);
      break;
  }
}

void insert_item(Course& course, ItemRef at, const ItemValue& value) {
  assert(at.index >= 0 && at.index <= count_of(course, at.kind));
  if (at.kind == ItemRef::Kind::gate) {
    course.gates.insert(course.gates.begin() + at.index, std::get<Gate>(value));
  } else {
    assert(at.kind == ItemRef::Kind::obstacle);
    course.obstacles.insert(course.obstacles.begin() + at.index, std::get<Obstacle>(value));
  }
}

void erase_item(Course& course, ItemRef item) {
  assert(item_exists(course, item));
  if (item.kind == ItemRef::Kind::gate) {
    course.gates.erase(course.gates.begin() + item.index);
  } else {
    assert(item.kind == ItemRef::Kind::obstacle);
    course.obstacles.erase(course.obstacles.begin() + item.index);
  }
}

void move_element(std::vector<Gate>& gates, int from, int to) {
  const auto f = gates.begin() + from;
  const auto t = gates.begin() + to;
  if (from < to) {
    std::rotate(f, f + 1, t + 1);
  } else {
    std::rotate(t, f, f + 1);
  }
}

void apply_settings(Course& course, const CourseSettings& s) {
  course.name = s.name;
  course.world = s.world;
  course.aircraft = s.aircraft;
  course.align_tolerance_deg = s.align_tolerance_deg;
  course.home = s.home;
  course.octomap = s.octomap;
}

}  // namespace

bool item_exists(const Course& course, ItemRef item) {
  return item.index >= 0 && item.index < count_of(course, item.kind);
}

ItemValue item_value(const Course& course, ItemRef item) {
  assert(item_exists(course, item));
  switch (item.kind) {
    case ItemRef::Kind::start: return course.start;
    case ItemRef::Kind::gate: return course.gates[static_cast<std::size_t>(item.index)];
    case ItemRef::Kind::obstacle: return course.obstacles[static_cast<std::size_t>(item.index)];
  }
  return course.start;
}

Eigen::Vector3d item_anchor(const ItemValue& value) {
  return std::visit(
      Overloaded{
          [](const StartPose& s) -> Eigen::Vector3d { return s.position; },
          [](const Gate& g) -> Eigen::Vector3d { return g.position; },
          [](const Obstacle& o) -> Eigen::Vector3d {
            return std::visit(Overloaded{
                                  [](const BoxShape& b) -> Eigen::Vector3d { return b.min; },
                                  [](const SphereShape& s) -> Eigen::Vector3d { return s.center; },
                                  [](const MeshShape& m) -> Eigen::Vector3d { return m.translate; },
                              },
                              o.shape);
          },
      },
      value);
}

ItemValue translated(ItemValue value, const Eigen::Vector3d& delta) {
  std::visit(Overloaded{
                 [&](StartPose& s) { s.position += delta; },
                 [&](Gate& g) { g.position += delta; },
                 [&](Obstacle& o) {
                   // A moving obstacle takes its path along: the waypoints are where its centre goes.
                   if (o.motion)
                     for (Eigen::Vector3d& w : o.motion->waypoints) w += delta;
                   std::visit(Overloaded{
                                  [&](BoxShape& b) {
                                    b.min += delta;
                                    b.max += delta;
                                  },
                                  [&](SphereShape& s) { s.center += delta; },
                                  [&](MeshShape& m) { m.translate += delta; },
                              },
                              o.shape);
                 },
             },
             value);
  return value;
}

std::string item_label(const Course& course, ItemRef item) {
  assert(item_exists(course, item));
  switch (item.kind) {
    case ItemRef::Kind::start: return "start";
    case ItemRef::Kind::gate: return "gate " + course.gates[static_cast<std::size_t>(item.index)].id;
    case ItemRef::Kind::obstacle: {
      const auto& shape = course.obstacles[static_cast<std::size_t>(item.index)].shape;
      const char* kind = std::holds_alternative<BoxShape>(shape)      ? "box"
                         : std::holds_alternative<SphereShape>(shape) ? "sphere"
                                                                      : "mesh";
      return std::string(kind) + " " + std::to_string(item.index + 1);
    }
  }
  return {};
}

CourseSettings settings_of(const Course& course) {
  return {course.name, course.world, course.aircraft, course.align_tolerance_deg, course.home, course.octomap};
}

InsertItem::InsertItem(std::string name, ItemRef at, ItemValue value)
    : Command(std::move(name)), at_(at), value_(std::move(value)) {
  assert(at.kind != ItemRef::Kind::start);
}

std::vector<Change> InsertItem::apply(Course& course) {
  insert_item(course, at_, value_);
  return {{Change::Kind::item_added, at_}};
}

std::vector<Change> InsertItem::revert(Course& course) {
  erase_item(course, at_);
  return {{Change::Kind::item_removed, at_}};
}

RemoveItem::RemoveItem(ItemRef item) : Command("Delete"), item_(item) {
  assert(item.kind != ItemRef::Kind::start);
}

std::vector<Change> RemoveItem::apply(Course& course) {
  removed_ = item_value(course, item_);
  erase_item(course, item_);
  return {{Change::Kind::item_removed, item_}};
}

std::vector<Change> RemoveItem::revert(Course& course) {
  insert_item(course, item_, *removed_);
  return {{Change::Kind::item_added, item_}};
}

ReplaceItem::ReplaceItem(std::string name, ItemRef item, ItemValue value, bool mergeable)
    : Command(std::move(name)), item_(item), after_(std::move(value)), mergeable_(mergeable) {}

std::vector<Change> ReplaceItem::apply(Course& course) {
  if (!before_) before_ = item_value(course, item_);
  set_item_value(course, item_, after_);
  return {{Change::Kind::item_changed, item_}};
}

std::vector<Change> ReplaceItem::revert(Course& course) {
  set_item_value(course, item_, *before_);
  return {{Change::Kind::item_changed, item_}};
}

bool ReplaceItem::merge(const Command& next) {
  const auto* other = dynamic_cast<const ReplaceItem*>(&next);
  if (other == nullptr || !mergeable_ || !other->mergeable_ || other->item_ != item_ || other->name() != name()) {
    return false;
  }
  after_ = other->after_;
  return true;
}

ReorderGate::ReorderGate(int from, int to) : Command("Reorder gates"), from_(from), to_(to) {}

std::vector<Change> ReorderGate::apply(Course& course) {
  assert(from_ >= 0 && to_ >= 0 && from_ < static_cast<int>(course.gates.size()) &&
         to_ < static_cast<int>(course.gates.size()));
  move_element(course.gates, from_, to_);
  return {{Change::Kind::gates_reordered, ItemRef{ItemRef::Kind::gate, to_}}};
}

std::vector<Change> ReorderGate::revert(Course& course) {
  move_element(course.gates, to_, from_);
  return {{Change::Kind::gates_reordered, ItemRef{ItemRef::Kind::gate, from_}}};
}

ReplaceSettings::ReplaceSettings(std::string name, CourseSettings settings)
    : Command(std::move(name)), after_(std::move(settings)) {}

std::vector<Change> ReplaceSettings::apply(Course& course) {
  if (!before_) before_ = settings_of(course);
  apply_settings(course, after_);
  return {{Change::Kind::settings_changed, std::nullopt}};
}

std::vector<Change> ReplaceSettings::revert(Course& course) {
  apply_settings(course, *before_);
  return {{Change::Kind::settings_changed, std::nullopt}};
}

CommandGroup::CommandGroup(std::string name) : Command(std::move(name)) {}

void CommandGroup::add_applied(std::unique_ptr<Command> command) {
  if (!commands_.empty() && commands_.back()->merge(*command)) return;
  commands_.push_back(std::move(command));
}

std::vector<Change> CommandGroup::apply(Course& course) {
  std::vector<Change> changes;
  for (auto& command : commands_) {
    const auto c = command->apply(course);
    changes.insert(changes.end(), c.begin(), c.end());
  }
  return changes;
}

std::vector<Change> CommandGroup::revert(Course& course) {
  std::vector<Change> changes;
  for (auto it = commands_.rbegin(); it != commands_.rend(); ++it) {
    const auto c = (*it)->revert(course);
    changes.insert(changes.end(), c.begin(), c.end());
  }
  return changes;
}

std::string unique_gate_id(const Course& course) {
  int largest = 0;
  for (const auto& gate : course.gates) {
    if (gate.id.size() < 2 || gate.id[0] != 'G') continue;
    int n = 0;
    const auto* end = gate.id.data() + gate.id.size();
    const auto [ptr, ec] = std::from_chars(gate.id.data() + 1, end, n);
    if (ec == std::errc{} && ptr == end) largest = std::max(largest, n);
  }
  return "G" + std::to_string(largest + 1);
}

std::unique_ptr<Command> add_gate(const Course& course, Gate gate) {
  if (gate.id.empty()) gate.id = unique_gate_id(course);
  const ItemRef at{ItemRef::Kind::gate, static_cast<int>(course.gates.size())};
  return std::make_unique<InsertItem>("Add gate", at, std::move(gate));
}

std::unique_ptr<Command> add_obstacle(const Course& course, Obstacle obstacle) {
  const char* name = std::holds_alternative<BoxShape>(obstacle.shape)      ? "Add box"
                     : std::holds_alternative<SphereShape>(obstacle.shape) ? "Add sphere"
                                                                           : "Import mesh";
  const ItemRef at{ItemRef::Kind::obstacle, static_cast<int>(course.obstacles.size())};
  return std::make_unique<InsertItem>(name, at, std::move(obstacle));
}

std::unique_ptr<Command> duplicate_item(const Course& course, ItemRef item, const Eigen::Vector3d& offset) {
  assert(item.kind != ItemRef::Kind::start);
  ItemValue copy = translated(item_value(course, item), offset);
  if (auto* gate = std::get_if<Gate>(&copy)) gate->id = unique_gate_id(course);
  return std::make_unique<InsertItem>("Duplicate", ItemRef{item.kind, item.index + 1}, std::move(copy));
}

std::unique_ptr<Command> move_item(const Course& course, ItemRef item, const Eigen::Vector3d& delta) {
  return std::make_unique<ReplaceItem>("Move", item, translated(item_value(course, item), delta), true);
}

}  // namespace slalom::scene
