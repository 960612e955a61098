#pragma once

#include "slalom/scene/change_notifier.hpp"
#include "slalom/scene/course.hpp"
#include "slalom/scene/item_ref.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace slalom::scene {

// The value of one editable item: what ItemRef names.
using ItemValue = std::variant<StartPose, Gate, Obstacle>;

bool item_exists(const Course& course, ItemRef item);
ItemValue item_value(const Course& course, ItemRef item);  // item must exist
// The point a tool drags and the property panel shows first: gate or sphere centre, box min corner ...
Eigen::Vector3d item_anchor(const ItemValue& value);
ItemValue translated(ItemValue value, const Eigen::Vector3d& delta);  // a moving obstacle's waypoints too
std::string item_label(const Course& course, ItemRef item);  // "gate G1", "box 2" (1-based), "start"

// Everything of a course that is not an item: what the course settings dialog edits.
struct CourseSettings {
  std::string name;
  WorldBounds world;
  AircraftSpec aircraft;
  double align_tolerance_deg = 20.0;
  std::optional<GeoHome> home;
  std::optional<OctomapRef> octomap;
  friend bool operator==(const CourseSettings&, const CourseSettings&) = default;
};
CourseSettings settings_of(const Course& course);

// One undoable edit. apply() and revert() return what they changed; revert() restores the exact state
// apply() found. Commands capture the old values when first applied, so a caller states only the new.
class Command {
 public:
  explicit Command(std::string name) : name_(std::move(name)) {}
  virtual ~Command() = default;
  const std::string& name() const { return name_; }
  virtual std::vector<Change> apply(Course& course) = 0;
  virtual std::vector<Change> revert(Course& course) = 0;
  // Absorbs `next`, already applied after this one (the next step of a drag), so both undo as one.
  virtual bool merge(const Command& next) {
    (void)next;
    return false;
  }

 private:
  std::string name_;
};

// Inserts a gate or an obstacle at item.index (0 <= index <= count).
class InsertItem : public Command {
 public:
  InsertItem(std::string name, ItemRef at, ItemValue value);
  std::vector<Change> apply(Course& course) override;
  std::vector<Change> revert(Course& course) override;

 private:
  ItemRef at_;
  ItemValue value_;
};

class RemoveItem : public Command {
 public:
  explicit RemoveItem(ItemRef item);
  std::vector<Change> apply(Course& course) override;
  std::vector<Change> revert(Course& course) override;

 private:
  ItemRef item_;
  std::optional<ItemValue> removed_;
};

// Gives an item a new value: move, rename, set properties. A `mergeable` replace absorbs the next
// mergeable replace of the same item with the same name (wheel ticks, drag steps).
class ReplaceItem : public Command {
 public:
  ReplaceItem(std::string name, ItemRef item, ItemValue value, bool mergeable = false);
  std::vector<Change> apply(Course& course) override;
  std::vector<Change> revert(Course& course) override;
  bool merge(const Command& next) override;

 private:
  ItemRef item_;
  ItemValue after_;
  std::optional<ItemValue> before_;
  bool mergeable_;
};

// Moves gate `from` to position `to` in the flying order; the gates between shift by one.
class ReorderGate : public Command {
 public:
  ReorderGate(int from, int to);
  std::vector<Change> apply(Course& course) override;
  std::vector<Change> revert(Course& course) override;

 private:
  int from_;
  int to_;
};

class ReplaceSettings : public Command {
 public:
  ReplaceSettings(std::string name, CourseSettings settings);
  std::vector<Change> apply(Course& course) override;
  std::vector<Change> revert(Course& course) override;

 private:
  CourseSettings after_;
  std::optional<CourseSettings> before_;
};

// Several commands as one step (a transaction): applied in order, reverted in reverse.
class CommandGroup : public Command {
 public:
  explicit CommandGroup(std::string name);
  void add_applied(std::unique_ptr<Command> command);  // already applied by the caller
  bool empty() const { return commands_.empty(); }
  std::vector<Change> apply(Course& course) override;
  std::vector<Change> revert(Course& course) override;

 private:
  std::vector<std::unique_ptr<Command>> commands_;
};

// Ready-made edits.
std::string unique_gate_id(const Course& course);  // "G<n>", n one more than the largest in use
std::unique_ptr<Command> add_gate(const Course& course, Gate gate);  // appended; empty id: a fresh one
std::unique_ptr<Command> add_obstacle(const Course& course, Obstacle obstacle);
// A copy right after the original, offset sideways so both stay visible; a duplicated gate gets a new id.
std::unique_ptr<Command> duplicate_item(const Course& course, ItemRef item, const Eigen::Vector3d& offset);
std::unique_ptr<Command> move_item(const Course& course, ItemRef item, const Eigen::Vector3d& delta);

}  // namespace slalom::scene
