// The editor's docks, dialog and undo adapter on their own, without a window or a 3D view.
#include "editor_test_support.hpp"

#include <QAbstractItemModel>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLineEdit>

#include "slalom/ui/editor/course_settings_dialog.hpp"
#include "slalom/ui/editor/gate_list.hpp"
#include "slalom/ui/editor/problems_panel.hpp"
#include "slalom/ui/editor/property_panel.hpp"
#include "slalom/ui/editor/undo_adapter.hpp"

namespace slalom::ui {
namespace {

using scene::ItemRef;

scene::Course three_gates() {
  scene::Course c;
  c.world = {{0, 0, 0}, {660, 660, 300}};
  c.start = {{40, 40, 60}, 0, 0};
  c.gates = {{"G1", {300.123456789, 40, 60}, 0, 0, 8}, {"G2", {600, 300, 80}, 90, 0, 8}, {"G3", {300, 600, 80}, 180, 0, 8}};
  c.obstacles = {{scene::BoxShape{{100, 100, 0}, {150, 150, 50}}, true}, {scene::SphereShape{{500, 500, 50}, 10}, false}};
  return c;
}

const ItemRef kG1{ItemRef::Kind::gate, 0};

template <class W>
W& field(QWidget& panel, const char* name) {
  auto* w = panel.findChild<W*>(name);
  EXPECT_NE(w, nullptr) << name;
  return *w;
}

void edit(QDoubleSpinBox& box, double value) {
  box.setValue(value);
  emit box.editingFinished();
}

TEST(EditorUndoAdapter, MirrorsTheDocumentBothWays) {
  test::app();
  scene::CourseDocument doc(three_gates());
  UndoAdapter adapter(doc);
  QUndoStack& stack = adapter.stack();
  doc.execute(scene::move_item(doc.course(), kG1, {1, 0, 0}));
  doc.execute(scene::move_item(doc.course(), kG1, {1, 0, 0}));  // merged: still one step
  doc.execute(std::make_unique<scene::RemoveItem>(ItemRef{ItemRef::Kind::obstacle, 1}));
  EXPECT_EQ(stack.count(), 2);
  EXPECT_EQ(stack.undoText(), "Delete");

  stack.undo();  // through the stack
  EXPECT_EQ(doc.course().obstacles.size(), 2u);
  EXPECT_EQ(stack.index(), 1);
  doc.undo();  // through the document
  EXPECT_EQ(stack.index(), 0);
  EXPECT_EQ(doc.course(), three_gates());
  stack.redo();
  EXPECT_DOUBLE_EQ(doc.course().gates[0].position.x(), 302.123456789);
  doc.redo();
  EXPECT_EQ(stack.index(), 2);
  EXPECT_EQ(doc.course().obstacles.size(), 1u);

  doc.reset(three_gates());
  EXPECT_EQ(stack.count(), 0);
}

TEST(EditorPropertyPanel, EditingOneFieldChangesOnlyThatFieldAsOneStep) {
  test::app();
  scene::CourseDocument doc(three_gates());
  PropertyPanel panel(doc);
  doc.set_selection(kG1);
  auto& radius = field<QDoubleSpinBox>(panel, "gate.radius");
  EXPECT_EQ(radius.value(), 8);
  edit(radius, 12.5);
  EXPECT_EQ(doc.course().gates[0].radius, 12.5);
  EXPECT_EQ(doc.course().gates[0].position.x(), 300.123456789) << "untouched fields keep full precision";
  EXPECT_EQ(doc.step_count(), 1u);

  emit field<QDoubleSpinBox>(panel, "gate.position.x").editingFinished();  // left without a change
  EXPECT_EQ(doc.step_count(), 1u);

  auto& id = field<QLineEdit>(panel, "gate.id");
  id.setText("Entry");
  emit id.editingFinished();
  EXPECT_EQ(doc.course().gates[0].id, "Entry");

  doc.undo();
  doc.undo();
  EXPECT_EQ(doc.course(), three_gates());
  EXPECT_EQ(radius.value(), 8) << "the panel follows undo";

  doc.set_selection(ItemRef{ItemRef::Kind::obstacle, 1});
  auto& known = field<QCheckBox>(panel, "sphere.known");
  EXPECT_FALSE(known.isChecked());
  known.setChecked(true);
  EXPECT_TRUE(doc.course().obstacles[1].known);
  edit(field<QDoubleSpinBox>(panel, "sphere.center.z"), 75);
  EXPECT_EQ(std::get<scene::SphereShape>(doc.course().obstacles[1].shape).center, Eigen::Vector3d(500, 500, 75));

  doc.set_selection(ItemRef{ItemRef::Kind::obstacle, 0});
  edit(field<QDoubleSpinBox>(panel, "box.max.z"), 80);
  EXPECT_EQ(std::get<scene::BoxShape>(doc.course().obstacles[0].shape).max, Eigen::Vector3d(150, 150, 80));

  doc.set_selection(ItemRef{ItemRef::Kind::start, 0});
  edit(field<QDoubleSpinBox>(panel, "start.yaw_deg"), 45);
  EXPECT_EQ(doc.course().start.yaw_deg, 45);
}

TEST(EditorGateList, ReorderByMovingARowAndRenameByEditingIt) {
  test::app();
  scene::CourseDocument doc(three_gates());
  GateList list(doc);
  ASSERT_EQ(list.count(), 3);
  doc.set_selection(kG1);
  // What a drag of the first row below the last does to the list's model.
  ASSERT_TRUE(list.model()->moveRow(QModelIndex(), 0, QModelIndex(), 3));
  ASSERT_EQ(doc.course().gates.size(), 3u);
  EXPECT_EQ(doc.course().gates[0].id, "G2");
  EXPECT_EQ(doc.course().gates[2].id, "G1");
  EXPECT_EQ(list.item(2)->text(), "G1");
  EXPECT_EQ(doc.selection(), (ItemRef{ItemRef::Kind::gate, 2}));
  EXPECT_EQ(doc.step_count(), 1u);

  list.item(0)->setText("Start line");
  EXPECT_EQ(doc.course().gates[0].id, "Start line");
  list.item(1)->setText("  ");
  EXPECT_EQ(doc.course().gates[1].id, "G3") << "an empty id is refused";
  EXPECT_EQ(list.item(1)->text(), "G3");

  doc.undo();
  doc.undo();
  EXPECT_EQ(doc.course(), three_gates());
  EXPECT_EQ(list.item(0)->text(), "G1");

  list.setCurrentRow(1);
  EXPECT_EQ(doc.selection(), (ItemRef{ItemRef::Kind::gate, 1}));
}

TEST(EditorProblemsPanel, ListsLiveProblemsAndHighlightsTheirItems) {
  test::app();
  scene::CourseDocument doc(three_gates());
  ProblemsPanel panel(doc);
  std::vector<std::vector<ItemRef>> highlighted;
  QObject::connect(&panel, &ProblemsPanel::highlighted,
                   [&](const std::vector<ItemRef>& items) { highlighted.push_back(items); });
  EXPECT_EQ(panel.count(), 0);
  scene::Gate inside = doc.course().gates[1];
  inside.position = {120, 120, 20};  // inside the box
  doc.execute(std::make_unique<scene::ReplaceItem>("Move", ItemRef{ItemRef::Kind::gate, 1}, inside));
  ASSERT_GE(panel.count(), 1);
  EXPECT_TRUE(panel.item(0)->text().contains("inside known obstacle obstacles[0]"));
  ASSERT_EQ(highlighted.size(), 1u);
  const auto& items = highlighted.front();
  EXPECT_NE(std::find(items.begin(), items.end(), ItemRef{ItemRef::Kind::gate, 1}), items.end());
  emit panel.itemClicked(panel.item(0));
  EXPECT_EQ(doc.selection(), (ItemRef{ItemRef::Kind::gate, 1}));
  doc.undo();
  EXPECT_EQ(panel.count(), 0);
}

TEST(EditorCourseSettingsDialog, ReturnsTheEditedSettingsAndKeepsUntouchedValuesExact) {
  test::app();
  scene::CourseSettings s = scene::settings_of(three_gates());
  s.aircraft.speed = 2.123456789;
  CourseSettingsDialog dialog(s);
  EXPECT_EQ(dialog.settings(), s);
  field<QDoubleSpinBox>(dialog, "world.max.z").setValue(450);
  field<QDoubleSpinBox>(dialog, "aircraft.min_turn_radius").setValue(30);
  field<QDoubleSpinBox>(dialog, "align_tolerance_deg").setValue(15);
  field<QCheckBox>(dialog, "home").setChecked(true);
  field<QDoubleSpinBox>(dialog, "home.lat").setValue(40.4433);
  field<QLineEdit>(dialog, "octomap.file").setText("maps/site.bt");
  const auto edited = dialog.settings();
  EXPECT_EQ(edited.world.max.z(), 450);
  EXPECT_EQ(edited.aircraft.min_turn_radius, 30);
  EXPECT_EQ(edited.aircraft.speed, 2.123456789);
  EXPECT_EQ(edited.align_tolerance_deg, 15);
  ASSERT_TRUE(edited.home.has_value());
  EXPECT_EQ(edited.home->lat, 40.4433);
  ASSERT_TRUE(edited.octomap.has_value());
  EXPECT_EQ(edited.octomap->file, "maps/site.bt");
}

}  // namespace
}  // namespace slalom::ui
