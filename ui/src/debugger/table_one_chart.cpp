#include "slalom/ui/debugger/table_one_chart.hpp"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>

namespace slalom::ui {

TableOneChart::TableOneChart(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(220);
  set_rows({});
}

void TableOneChart::set_rows(const std::vector<TableOneRow>& rows) {
  rows_ = rows;
  auto* chart = new QChart;
  chart->setTitle(tr("Table I: nodes and time per heuristic"));
  auto* expanded = new QBarSet(tr("expanded"));
  auto* revisited = new QBarSet(tr("revisited"));
  auto* time = new QLineSeries;
  time->setName(tr("time ms"));
  QStringList names;
  double max_count = 1.0, max_time = 1.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableOneRow& r = rows[i];
    names << r.heuristic;
    *expanded << static_cast<double>(r.expanded);
    *revisited << static_cast<double>(r.revisited);
    time->append(static_cast<double>(i), r.time_ms);
    max_count = std::max({max_count, static_cast<double>(r.expanded), static_cast<double>(r.revisited)});
    max_time = std::max(max_time, r.time_ms);
  }
  auto* bars = new QBarSeries;
  bars->append(expanded);
  bars->append(revisited);
  chart->addSeries(bars);
  chart->addSeries(time);
  auto* categories = new QBarCategoryAxis;
  categories->append(names);
  auto* counts = new QValueAxis;
  counts->setRange(0, max_count * 1.1);
  counts->setTitleText(tr("nodes"));
  auto* times = new QValueAxis;
  times->setRange(0, max_time * 1.1);
  times->setTitleText(tr("ms"));
  chart->addAxis(categories, Qt::AlignBottom);
  chart->addAxis(counts, Qt::AlignLeft);
  chart->addAxis(times, Qt::AlignRight);
  bars->attachAxis(categories);
  bars->attachAxis(counts);
  time->attachAxis(categories);
  time->attachAxis(times);
  QChart* old = this->chart();
  setChart(chart);  // the view takes ownership of the new chart, not of the old one
  delete old;
}

}  // namespace slalom::ui
