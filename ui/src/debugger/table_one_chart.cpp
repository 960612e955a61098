#include "slalom/ui/debugger/table_one_chart.hpp"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace slalom::ui {

TableOneChart::TableOneChart(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(160);
  set_rows({});
}

void TableOneChart::set_rows(const std::vector<TableOneRow>& rows) {
  rows_ = rows;
  auto* chart = new QChart;
  chart->setTitle(tr("Table I: nodes and time per heuristic"));
  // Three colours apart from each other (and from the view's green): the small revisited bars are read
  // against the expanded ones on a log scale.
  auto* expanded = new QBarSet(tr("expanded"));
  expanded->setColor(QColor(78, 121, 167));
  auto* revisited = new QBarSet(tr("revisited"));
  revisited->setColor(QColor(242, 142, 43));
  auto* time = new QLineSeries;
  time->setName(tr("time ms"));
  time->setPen(QPen(QColor(225, 87, 89), 2.5));
  QStringList names;
  double max_count = 1.0, max_time = 1.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableOneRow& r = rows[i];
    names << r.heuristic;
    // A log axis has no 0: a count of 0 sits on the axis' floor of 1.
    *expanded << std::max(1.0, static_cast<double>(r.expanded));
    *revisited << std::max(1.0, static_cast<double>(r.revisited));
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
  auto* counts = new QLogValueAxis;
  counts->setBase(10.0);
  counts->setRange(1.0, std::pow(10.0, std::ceil(std::log10(max_count * 1.1))));
  counts->setLabelFormat("%.0f");
  counts->setMinorTickCount(-1);
  counts->setTitleText(tr("nodes (log)"));
  auto* times = new QValueAxis;
  times->setRange(0, max_time * 1.1);
  times->applyNiceNumbers();
  times->setLabelFormat("%.0f");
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
