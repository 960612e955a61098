#include "slalom/ui/debugger/trace_player.hpp"

#include <algorithm>
#include <cassert>

namespace slalom::ui {

using planning::SearchEvent;
using planning::SearchEventKind;

namespace {

void count_status(TraceCounts& c, TraceNodeStatus s, int sign) {
  if (s == TraceNodeStatus::open) c.open = static_cast<std::size_t>(static_cast<long long>(c.open) + sign);
  if (s == TraceNodeStatus::closed) c.closed = static_cast<std::size_t>(static_cast<long long>(c.closed) + sign);
}

// The counters an event adds (sign +1) or takes back (sign -1), given its node's state before it.
void count_event(TraceCounts& c, const SearchEvent& e, const TraceNodeState& before, const TraceNodeState& after, int sign) {
  count_status(c, before.status, -sign);
  count_status(c, after.status, sign);
  const auto add = [sign](std::uint64_t& v) { v = static_cast<std::uint64_t>(static_cast<long long>(v) + sign); };
  switch (e.kind) {
    case SearchEventKind::opened:
      if (before.status == TraceNodeStatus::unseen) add(c.generated);
      break;
    case SearchEventKind::reopened: add(c.reopened); break;
    case SearchEventKind::closed:
      add(c.expanded);
      if (before.expansions > 0) add(c.revisited);
      break;
    case SearchEventKind::path: break;
  }
}

TraceNodeState after_event(const SearchEvent& e, TraceNodeState s) {
  switch (e.kind) {
    case SearchEventKind::opened:
    case SearchEventKind::reopened:
      s.status = TraceNodeStatus::open;
      s.g = e.g;
      s.h = e.h;
      s.parent = e.parent;
      s.reopened = s.reopened || e.kind == SearchEventKind::reopened;
      break;
    case SearchEventKind::closed:
      s.status = TraceNodeStatus::closed;
      ++s.expansions;
      break;
    case SearchEventKind::path: s.on_path = true; break;
  }
  return s;
}

}  // namespace

TracePlayer::TracePlayer(planning::SearchTrace trace, std::size_t checkpoint_every)
    : trace_(std::move(trace)), checkpoint_every_(std::max<std::size_t>(1, checkpoint_every)) {
  std::uint32_t node_count = 0;
  for (const SearchEvent& e : trace_) {
    node_count = std::max(node_count, e.node + 1);
    max_g_ = std::max(max_g_, e.g);
    max_h_ = std::max(max_h_, e.h);
    max_f_ = std::max(max_f_, e.g + e.h);
  }
  nodes_.assign(node_count, {});
  before_.resize(trace_.size());
  last_closed_.assign(trace_.size() + 1, kNoNode);
  // One pass records what each event overwrites, the latest expansion per cursor and the checkpoints.
  for (std::size_t i = 0; i < trace_.size(); ++i) {
    if (i % checkpoint_every_ == 0) checkpoints_.push_back({nodes_, counts_, path_});
    before_[i] = nodes_[trace_[i].node];
    apply(i);
    last_closed_[i + 1] = trace_[i].kind == SearchEventKind::closed ? static_cast<std::uint32_t>(i) : last_closed_[i];
  }
  cursor_ = trace_.size();
  seek(0);
}

void TracePlayer::apply(std::size_t event) {
  const SearchEvent& e = trace_[event];
  TraceNodeState& n = nodes_[e.node];
  const TraceNodeState before = n;
  n = after_event(e, n);
  count_event(counts_, e, before, n, +1);
  if (e.kind == SearchEventKind::path) path_.push_back(e.node);
}

void TracePlayer::undo(std::size_t event) {
  const SearchEvent& e = trace_[event];
  TraceNodeState& n = nodes_[e.node];
  count_event(counts_, e, before_[event], n, -1);
  n = before_[event];
  if (e.kind == SearchEventKind::path) path_.pop_back();
}

bool TracePlayer::step_forward() {
  if (at_end()) return false;
  apply(cursor_++);
  return true;
}

bool TracePlayer::step_back() {
  if (cursor_ == 0) return false;
  undo(--cursor_);
  return true;
}

void TracePlayer::seek(std::size_t target) {
  target = std::min(target, trace_.size());
  const std::size_t distance = target > cursor_ ? target - cursor_ : cursor_ - target;
  if (distance > checkpoint_every_) {
    const std::size_t k = std::min(target / checkpoint_every_, checkpoints_.size() - 1);
    const Checkpoint& c = checkpoints_[k];
    nodes_ = c.nodes;
    counts_ = c.counts;
    path_ = c.path;
    cursor_ = k * checkpoint_every_;
  }
  while (cursor_ < target) step_forward();
  while (cursor_ > target) step_back();
}

std::uint32_t TracePlayer::current_node() const {
  const std::uint32_t e = last_closed_[cursor_];
  return e == kNoNode ? kNoNode : trace_[e].node;
}

std::vector<std::uint32_t> TracePlayer::nodes_with(TraceNodeStatus s) const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].status == s) out.push_back(i);
  return out;
}

int step_expansions(TracePlayer& player, int expansions) {
  using planning::SearchEventKind;
  int done = 0;
  while (done < expansions && player.step_forward()) {
    if (player.trace()[player.cursor() - 1].kind != SearchEventKind::closed) continue;
    ++done;
    // The events an expansion opens belong to it: stop before the next expansion.
    while (!player.at_end() && player.trace()[player.cursor()].kind != SearchEventKind::closed) player.step_forward();
  }
  return done;
}

int step_back_expansions(TracePlayer& player, int expansions) {
  int done = 0;
  while (done < expansions && player.step_back())
    if (player.trace()[player.cursor()].kind == planning::SearchEventKind::closed) ++done;
  return done;
}

}  // namespace slalom::ui
