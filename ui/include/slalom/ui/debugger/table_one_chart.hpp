#pragma once

#include <QChartView>
#include <QString>

#include <cstdint>
#include <vector>

namespace slalom::ui {

// One heuristic's row of the paper's Table I.
struct TableOneRow {
  QString heuristic;
  std::uint64_t expanded = 0;
  std::uint64_t revisited = 0;
  double time_ms = 0.0;
};

// The global debugger's Compare view as a chart (Qt Charts): expanded and revisited nodes per heuristic
// as grouped bars, the search time as a line on a second axis.
class TableOneChart : public QChartView {
 public:
  explicit TableOneChart(QWidget* parent = nullptr);
  void set_rows(const std::vector<TableOneRow>& rows);
  const std::vector<TableOneRow>& rows() const { return rows_; }

 private:
  std::vector<TableOneRow> rows_;
};

}  // namespace slalom::ui
