#include "slalom/scene/sparse_map.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>

namespace slalom::scene {

namespace {

// Squared distances in the transform's scratch are 16 bits (the cap is at most 255 cells, 255^2 < kFar):
// half the memory traffic of 32, and a sensed balloon's window fits in the L2 cache.
constexpr std::uint16_t kFar = std::numeric_limits<std::uint16_t>::max();
constexpr int kMaxBlocksPerAxis = 1 << 21;  // the key packs 21 bits an axis
// A window of the transform holds at most this many cells (16 MB of scratch); larger batches are split.
constexpr double kMaxWindowCells = 1 << 22;
constexpr std::size_t kKeptScratchCells = std::size_t{1} << 20;
constexpr std::uint64_t kAll = ~std::uint64_t{0};
constexpr std::uint64_t kColumn0 = 0x0101010101010101ull;  // x == 0 in every row of a slice
constexpr std::uint64_t kColumn7 = kColumn0 << 7;
constexpr std::uint64_t kRow0 = 0xFFull;                  // y == 0
constexpr std::uint64_t kRow7 = kRow0 << 56;

Eigen::Vector3i block_of(const Eigen::Vector3i& cell) { return {cell.x() >> 3, cell.y() >> 3, cell.z() >> 3}; }

// Bits of a slice whose x lies in [x0, x1] and y in [y0, y1].
std::uint64_t slice_mask(int x0, int x1, int y0, int y1) {
  const std::uint64_t row = ((std::uint64_t{1} << (x1 + 1)) - 1) & ~((std::uint64_t{1} << x0) - 1);
  std::uint64_t m = 0;
  for (int y = y0; y <= y1; ++y) m |= row << (8 * y);
  return m;
}

// The lower envelope's breakpoints are fractions compared by cross-multiplication: no division in the
// inner loop. A window's lines are at most kMaxLine long, so the products fit 64 bits.
constexpr int kMaxLine = 1 << 20;
struct Breakpoint {
  std::int64_t num = 0, den = 1;  // den > 0
};

// The index range [lo, hi] of a line's entries under far_from; lo > hi when there is none.
struct Span {
  int lo = 0, hi = -1;
  bool empty() const { return lo > hi; }
};
Span span_under(const std::uint16_t* d, Span within, std::uint32_t far_from) {
  while (within.lo <= within.hi && d[within.lo] >= far_from) ++within.lo;
  while (within.hi >= within.lo && d[within.hi] >= far_from) --within.hi;
  return within;
}

// One Felzenszwalb-Huttenlocher pass over a line: d[q] = min_p f[p] + (q - p)^2, kFar where that is >=
// far_from (f's values >= far_from are absent). A result under far_from = cap^2 lies within cap - 1 of an
// entry under it, so only that span is computed and written; elsewhere d is left alone (the caller's
// line is kFar there already). Returns the span written.
Span transform_line(const std::uint16_t* f, int n, std::uint32_t far_from, int cap, std::uint16_t* d, std::vector<int>& v,
                    std::vector<Breakpoint>& z) {
  assert(n <= kMaxLine);
  const Span present = span_under(f, {0, n - 1}, far_from);
  if (present.empty()) return present;
  const auto lift = [&](int q) { return static_cast<std::int64_t>(f[q]) + static_cast<std::int64_t>(q) * q; };
  int k = -1;
  for (int q = present.lo; q <= present.hi; ++q) {
    if (f[q] >= far_from) continue;
    const std::int64_t fq = lift(q);
    Breakpoint s;
    while (k >= 0) {
      const int p = v[static_cast<std::size_t>(k)];
      s = {fq - lift(p), 2 * static_cast<std::int64_t>(q - p)};  // where p's and q's parabolas cross
      if (k == 0) break;
      const Breakpoint& zk = z[static_cast<std::size_t>(k)];
      if (s.num * zk.den > zk.num * s.den) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
  }
  const Span written{std::max(0, present.lo - (cap - 1)), std::min(n - 1, present.hi + (cap - 1))};
  int j = 0;
  for (int q = written.lo; q <= written.hi; ++q) {
    while (j < k && z[static_cast<std::size_t>(j) + 1].num < q * z[static_cast<std::size_t>(j) + 1].den) ++j;
    const std::int64_t dq = q - v[static_cast<std::size_t>(j)];
    const std::int64_t value = dq * dq + f[v[static_cast<std::size_t>(j)]];
    d[q] = value >= far_from ? kFar : static_cast<std::uint16_t>(value);
  }
  return written;
}

CellBox grown(const CellBox& b, int by) {
  return {b.min - Eigen::Vector3i::Constant(by), b.max + Eigen::Vector3i::Constant(by)};
}

double volume(const CellBox& b) {
  return b.empty() ? 0.0 : (b.max - b.min + Eigen::Vector3i::Ones()).cast<double>().prod();
}

}  // namespace

SparseMap::SparseMap(const CellBox& box, int cap_cells)
    : box_(box),
      block_min_(block_of(box.min)),
      blocks_per_axis_(block_of(box.max) - block_min_ + Eigen::Vector3i::Ones()),
      cap_(cap_cells),
      cap2_(static_cast<std::uint16_t>(cap_cells * cap_cells)) {
  assert(cap_cells >= 1 && cap_cells <= 255 && !box.empty());
  if ((blocks_per_axis_.array() > kMaxBlocksPerAxis).any())
    throw std::invalid_argument("map: the world is more than 2^24 voxels wide on an axis at this resolution");
  if (index_bytes(box) > 0) index_.assign(index_bytes(box) / sizeof(std::int32_t), -1);
}

std::size_t SparseMap::index_bytes(const CellBox& box) {
  const Eigen::Vector3d blocks = (block_of(box.max) - block_of(box.min) + Eigen::Vector3i::Ones()).cast<double>();
  return blocks.prod() <= static_cast<double>(kMaxDenseIndex) ? static_cast<std::size_t>(blocks.prod()) * sizeof(std::int32_t) : 0;
}

std::size_t SparseMap::bytes() const {
  return index_.capacity() * sizeof(std::int32_t) + slots_.capacity() * sizeof(Slot) + blocks_.capacity() * sizeof(Block) +
         field_blocks_ * sizeof(Field) + dirty_.capacity() * sizeof(std::int32_t);
}

SparseMap::Block& SparseMap::block_at(const Eigen::Vector3i& block) {
  if (!index_.empty()) {
    std::int32_t& id = index_[dense_slot(block)];
    if (id < 0) {
      id = static_cast<std::int32_t>(blocks_.size());
      blocks_.emplace_back().origin = block * kBlock;
    }
    return blocks_[static_cast<std::size_t>(id)];
  }
  if (2 * (blocks_.size() + 1) > slots_.size()) {
    // Grow at half load; linear probing stays short.
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(std::max<std::size_t>(1024, 2 * old.size()), Slot{});
    shift_ = 64 - std::countr_zero(slots_.size());
    for (const Slot& s : old) {
      if (s.key == kEmpty) continue;
      std::size_t i = slot_of(s.key);
      while (slots_[i].key != kEmpty) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = s;
    }
  }
  const std::uint64_t key = key_of_block(block);
  std::size_t i = slot_of(key);
  for (; slots_[i].key != kEmpty; i = (i + 1) & (slots_.size() - 1))
    if (slots_[i].key == key) return blocks_[static_cast<std::size_t>(slots_[i].block)];
  slots_[i] = {key, static_cast<std::int32_t>(blocks_.size())};
  Block& b = blocks_.emplace_back();
  b.origin = block * kBlock;
  return b;
}

void SparseMap::mark_dirty(Block& b) {
  if (b.dirty) return;
  b.dirty = true;
  dirty_.push_back(static_cast<std::int32_t>(&b - blocks_.data()));
}

bool SparseMap::add(const Eigen::Vector3i& cell) {
  if (!box_.contains(cell)) return false;
  Block& b = block_at(block_of(cell));
  const int i = offset(cell);
  std::uint64_t& word = b.bits[static_cast<std::size_t>(i >> 6)];
  const std::uint64_t bit = std::uint64_t{1} << (i & 63);
  if (word & bit) return false;
  word |= bit;
  ++occupied_;
  mark_dirty(b);
  return true;
}

std::size_t SparseMap::add(std::span<const Eigen::Vector3i> cells, std::vector<Eigen::Vector3i>* added) {
  std::size_t n = 0;
  for (const Eigen::Vector3i& c : cells)
    if (add(c)) {
      ++n;
      if (added != nullptr) added->push_back(c);
    }
  return n;
}

std::size_t SparseMap::add(const CellBox& cells) { return mark_box(cells, true); }

std::size_t SparseMap::add_solid(const CellBox& cells) {
  const std::size_t n = mark_box(cells, false);
  if (const CellBox clipped = cells.intersected(box_); !clipped.empty()) solids_.push_back(clipped);
  return n;
}

std::size_t SparseMap::mark_box(const CellBox& cells, bool dirty) {
  const CellBox clipped = cells.intersected(box_);
  if (clipped.empty()) return 0;
  const std::size_t before = occupied_;
  const Eigen::Vector3i lo = block_of(clipped.min), hi = block_of(clipped.max);
  for (int bz = lo.z(); bz <= hi.z(); ++bz)
    for (int by = lo.y(); by <= hi.y(); ++by)
      for (int bx = lo.x(); bx <= hi.x(); ++bx) {
        const Eigen::Vector3i origin = Eigen::Vector3i(bx, by, bz) * kBlock;
        const Eigen::Vector3i a = (clipped.min - origin).cwiseMax(0), c = (clipped.max - origin).cwiseMin(kBlock - 1);
        const std::uint64_t mask = slice_mask(a.x(), c.x(), a.y(), c.y());
        Block& b = block_at({bx, by, bz});
        for (int z = a.z(); z <= c.z(); ++z) {
          std::uint64_t& w = b.bits[static_cast<std::size_t>(z)];
          occupied_ += static_cast<std::size_t>(std::popcount(mask & ~w));
          w |= mask;
        }
        if (dirty) mark_dirty(b);
      }
  return occupied_ - before;
}

std::uint16_t* SparseMap::field_of(Block& b) {
  if (!b.field) {
    b.field = std::make_unique<Field>();
    b.field->fill(cap2_);
    ++field_blocks_;
  }
  return b.field->data();
}

// The squared distance from a cell centre to the nearest cell of a box is the sum over the axes of the
// squared distance to its interval, so each block of the shell is three 8-entry tables and one sum a cell.
void SparseMap::fold_solid(const CellBox& solid) {
  const CellBox window = grown(solid, cap_ - 1).intersected(box_);
  const Eigen::Vector3i lo = block_of(window.min), hi = block_of(window.max);
  const auto axis_table = [&](int axis, int origin, std::array<std::uint32_t, kBlock>& t) {
    std::uint32_t least = std::numeric_limits<std::uint32_t>::max();
    for (int i = 0; i < kBlock; ++i) {
      const int c = origin + i;
      const int d = std::max({0, solid.min[axis] - c, c - solid.max[axis]});  // < cap + 8 in the window
      t[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(d * d);
      least = std::min(least, t[static_cast<std::size_t>(i)]);
    }
    return least;
  };
  std::array<std::uint32_t, kBlock> dx{}, dy{}, dz{};
  for (int bz = lo.z(); bz <= hi.z(); ++bz) {
    const std::uint32_t mz = axis_table(2, bz * kBlock, dz);
    for (int by = lo.y(); by <= hi.y(); ++by) {
      const std::uint32_t my = axis_table(1, by * kBlock, dy);
      for (int bx = lo.x(); bx <= hi.x(); ++bx) {
        const std::uint32_t mx = axis_table(0, bx * kBlock, dx);
        if (mx + my + mz >= cap2_) continue;                // the whole block is at or beyond the cap
        if (dx[0] + dx[7] + dy[0] + dy[7] + dz[0] + dz[7] == 0) continue;  // inside the solid: no free cell
        Block& b = block_at({bx, by, bz});
        if (std::all_of(b.bits.begin(), b.bits.end(), [](std::uint64_t w) { return w == kAll; })) continue;
        std::uint16_t* cells = field_of(b);
        for (int z = 0; z < kBlock; ++z)
          for (int y = 0; y < kBlock; ++y) {
            const std::uint32_t base = dz[static_cast<std::size_t>(z)] + dy[static_cast<std::size_t>(y)];
            std::uint16_t* row = cells + ((z << 6) | (y << 3));
            for (int x = 0; x < kBlock; ++x) {
              const std::uint32_t d2 = std::min<std::uint32_t>(base + dx[static_cast<std::size_t>(x)], cap2_);
              row[x] = std::min(row[x], static_cast<std::uint16_t>(d2));
            }
          }
      }
    }
  }
}

// The occupied cells of b with a free (or unknown: outside the box, in no block) 6-neighbour: the nearest
// occupied cell to any free cell is one of these, so they are the only sites the transform needs.
std::array<std::uint64_t, SparseMap::kBlock> SparseMap::boundary(const Block& b) const {
  const Eigen::Vector3i block = block_of(b.origin);
  const auto neighbour = [&](int dx, int dy, int dz) -> const std::array<std::uint64_t, kBlock>* {
    const Eigen::Vector3i n = block + Eigen::Vector3i(dx, dy, dz);
    const Eigen::Vector3i probe = (n * kBlock).cwiseMax(box_.min).cwiseMin(box_.max);
    if (block_of(probe) != n) return nullptr;  // the neighbour lies outside the box
    const Block* nb = find(probe);
    return nb != nullptr ? &nb->bits : nullptr;
  };
  static constexpr std::array<std::uint64_t, kBlock> kNone{};
  const auto* xm = neighbour(-1, 0, 0);
  const auto* xp = neighbour(1, 0, 0);
  const auto* ym = neighbour(0, -1, 0);
  const auto* yp = neighbour(0, 1, 0);
  const auto* zm = neighbour(0, 0, -1);
  const auto* zp = neighbour(0, 0, 1);
  const auto& XM = xm ? *xm : kNone;
  const auto& XP = xp ? *xp : kNone;
  const auto& YM = ym ? *ym : kNone;
  const auto& YP = yp ? *yp : kNone;
  std::array<std::uint64_t, kBlock> out{};
  for (int z = 0; z < kBlock; ++z) {
    const std::uint64_t w = b.bits[static_cast<std::size_t>(z)];
    if (w == 0) continue;
    const std::size_t zi = static_cast<std::size_t>(z);
    const std::uint64_t right = ((w >> 1) & ~kColumn7) | ((XP[zi] & kColumn0) << 7);  // (x+1) occupied
    const std::uint64_t left = ((w << 1) & ~kColumn0) | ((XM[zi] & kColumn7) >> 7);
    const std::uint64_t up = (w >> 8) | ((YP[zi] & kRow0) << 56);
    const std::uint64_t down = (w << 8) | ((YM[zi] & kRow7) >> 56);
    const std::uint64_t above = z < kBlock - 1 ? b.bits[zi + 1] : (zp ? (*zp)[0] : 0);
    const std::uint64_t below = z > 0 ? b.bits[zi - 1] : (zm ? (*zm)[kBlock - 1] : 0);
    out[zi] = w & ~(right & left & up & down & above & below);
  }
  return out;
}

void SparseMap::update_clearance() {
  std::vector<Sites> sites;
  sites.reserve(dirty_.size());
  for (const std::int32_t id : dirty_) {
    Block& b = blocks_[static_cast<std::size_t>(id)];
    b.dirty = false;
    Sites s{block_of(b.origin), boundary(b)};
    if (std::any_of(s.bits.begin(), s.bits.end(), [](std::uint64_t w) { return w != 0; })) sites.push_back(s);
  }
  dirty_.clear();
  for (const CellBox& solid : solids_) fold_solid(solid);
  solids_.clear();
  solids_.shrink_to_fit();
  if (!sites.empty()) transform(sites);
  // A small scratch is kept for the next update (sensing in flight); a big one (a map's build) is not.
  if (scratch_.capacity() > kKeptScratchCells) {
    scratch_.clear();
    scratch_.shrink_to_fit();
  }
}

// Splits the blocks of sites until each window (their cell bounds grown by the cap) is small, or splitting
// no longer saves volume: distant obstacles get windows of their own instead of one over all space.
void SparseMap::transform(std::span<Sites> sites) {
  // The window is the sites' own cell bounds grown by the cap, not their blocks': a 15 m balloon's
  // window shrinks by a third.
  const auto window_of = [&](std::span<const Sites> s) {
    CellBox b{Eigen::Vector3i::Constant(std::numeric_limits<int>::max()), Eigen::Vector3i::Constant(std::numeric_limits<int>::min())};
    CellBox cells = b;
    for (const Sites& x : s) {
      b.min = b.min.cwiseMin(x.block);
      b.max = b.max.cwiseMax(x.block);
      std::uint64_t any = 0;
      int z0 = kBlock, z1 = -1;
      for (int z = 0; z < kBlock; ++z)
        if (const std::uint64_t w = x.bits[static_cast<std::size_t>(z)]; w != 0) {
          any |= w;
          z0 = std::min(z0, z);
          z1 = z;
        }
      std::uint64_t columns = 0;
      for (std::uint64_t rows = any; rows != 0; rows >>= 8) columns |= rows & 0xFF;
      const Eigen::Vector3i lo(std::countr_zero(columns), std::countr_zero(any) / 8, z0);
      const Eigen::Vector3i hi(63 - std::countl_zero(columns), (63 - std::countl_zero(any)) / 8, z1);
      cells.min = cells.min.cwiseMin(x.block * kBlock + lo);
      cells.max = cells.max.cwiseMax(x.block * kBlock + hi);
    }
    return std::pair{b, grown(cells, cap_).intersected(box_)};
  };
  const auto [blocks, window] = window_of(sites);
  const double v = volume(window);
  if (sites.size() > 1) {
    int axis = 0;
    (blocks.max - blocks.min).maxCoeff(&axis);
    const std::size_t half = sites.size() / 2;
    std::nth_element(sites.begin(), sites.begin() + static_cast<std::ptrdiff_t>(half), sites.end(),
                     [axis](const Sites& a, const Sites& b) { return a.block[axis] < b.block[axis]; });
    const std::span<Sites> left = sites.first(half), right = sites.subspan(half);
    const bool too_long = (window.max - window.min).maxCoeff() >= kMaxLine;  // a thin world's long window
    if (v > kMaxWindowCells || too_long || volume(window_of(left).second) + volume(window_of(right).second) < 0.8 * v) {
      transform(left);
      transform(right);
      return;
    }
  }
  transform_window(window, sites);
}

void SparseMap::transform_window(const CellBox& window, std::span<const Sites> sites) {
  const Eigen::Vector3i n = window.max - window.min + Eigen::Vector3i::Ones();
  const auto nx = static_cast<std::size_t>(n.x()), ny = static_cast<std::size_t>(n.y()), nz = static_cast<std::size_t>(n.z());
  const std::size_t slice = nx * ny;
  const auto at = [&](std::size_t x, std::size_t y, std::size_t z) { return (z * ny + y) * nx + x; };
  scratch_.assign(static_cast<std::size_t>(n.prod()), kFar);
  std::vector<std::uint8_t> z_lines(ny * nx, 0);  // (j, i): the z line holds a site
  for (const Sites& s : sites)
    for (int z = 0; z < kBlock; ++z)
      for (std::uint64_t w = s.bits[static_cast<std::size_t>(z)]; w != 0; w &= w - 1) {
        const int i = std::countr_zero(w);
        const Eigen::Vector3i l = s.block * kBlock + Eigen::Vector3i(i & 7, i >> 3, z) - window.min;
        const auto x = static_cast<std::size_t>(l.x()), y = static_cast<std::size_t>(l.y());
        scratch_[at(x, y, static_cast<std::size_t>(l.z()))] = 0;
        z_lines[y * nx + x] = 1;
      }

  // Three separable passes, z, y, then x. Each works only on the lines that can hold a value under the
  // cap, as the previous pass found them, and on the span of each line within the cap of its values. The
  // later a pass, the more lines it has, so the last runs along rows, which are contiguous.
  const int longest = n.maxCoeff();
  std::vector<std::uint16_t> in(static_cast<std::size_t>(longest)), out(static_cast<std::size_t>(longest));
  std::vector<int> v(static_cast<std::size_t>(longest));
  std::vector<Breakpoint> zs(static_cast<std::size_t>(longest) + 1);
  const std::uint32_t far_from = cap2_;
  // One strided line through the scratch: transformed, its written span stored back; returns its reach.
  const auto strided_pass = [&](std::uint16_t* base, std::size_t stride, int length) {
    for (std::size_t q = 0; q < static_cast<std::size_t>(length); ++q) in[q] = base[q * stride];
    const Span written = transform_line(in.data(), length, far_from, cap_, out.data(), v, zs);
    for (int q = written.lo; q <= written.hi; ++q) base[static_cast<std::size_t>(q) * stride] = out[static_cast<std::size_t>(q)];
    return span_under(out.data(), written, far_from);
  };
  std::vector<std::uint8_t> y_lines(nz * nx, 0);  // (k, i): the y line holds a value after the z pass
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      if (!z_lines[j * nx + i]) continue;
      const Span reach = strided_pass(&scratch_[at(i, j, 0)], slice, n.z());
      for (int k = reach.lo; k <= reach.hi; ++k) y_lines[static_cast<std::size_t>(k) * nx + i] = 1;
    }
  std::vector<std::uint8_t> x_lines(nz * ny, 0);  // (k, j): the row holds a value after the y pass
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t i = 0; i < nx; ++i) {
      if (!y_lines[k * nx + i]) continue;
      const Span reach = strided_pass(&scratch_[at(i, 0, k)], nx, n.y());
      for (int j = reach.lo; j <= reach.hi; ++j) x_lines[k * ny + static_cast<std::size_t>(j)] = 1;
    }
  // Which blocks of the window end with a value under the cap: only they are folded in.
  const Eigen::Vector3i lo = block_of(window.min), hi = block_of(window.max);
  const Eigen::Vector3i nb = hi - lo + Eigen::Vector3i::Ones();
  std::vector<std::uint8_t> near(static_cast<std::size_t>(nb.prod()), 0);
  const auto near_at = [&](int bx, int by, int bz) -> std::uint8_t& {
    return near[(static_cast<std::size_t>(bz - lo.z()) * static_cast<std::size_t>(nb.y()) + static_cast<std::size_t>(by - lo.y())) *
                    static_cast<std::size_t>(nb.x()) +
                static_cast<std::size_t>(bx - lo.x())];
  };
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j) {
      if (!x_lines[k * ny + j]) continue;
      std::uint16_t* row = &scratch_[at(0, j, k)];
      std::copy(row, row + n.x(), in.begin());
      const Span reach = span_under(row, transform_line(in.data(), n.x(), far_from, cap_, row, v, zs), far_from);
      if (reach.empty()) continue;
      const int by = (window.min.y() + static_cast<int>(j)) >> 3, bz = (window.min.z() + static_cast<int>(k)) >> 3;
      for (int bx = (window.min.x() + reach.lo) >> 3; bx <= (window.min.x() + reach.hi) >> 3; ++bx) near_at(bx, by, bz) = 1;
    }

  // Fold in by minimum, block by block; blocks with nothing under the cap are not created.
  for (int bz = lo.z(); bz <= hi.z(); ++bz)
    for (int by = lo.y(); by <= hi.y(); ++by)
      for (int bx = lo.x(); bx <= hi.x(); ++bx) {
        if (!near_at(bx, by, bz)) continue;
        const Eigen::Vector3i origin = Eigen::Vector3i(bx, by, bz) * kBlock;
        const Eigen::Vector3i a = (window.min - origin).cwiseMax(0), c = (window.max - origin).cwiseMin(kBlock - 1);
        Block& b = block_at({bx, by, bz});
        if (std::all_of(b.bits.begin(), b.bits.end(), [](std::uint64_t w) { return w == kAll; })) continue;
        std::uint16_t* field = field_of(b);
        for (int z = a.z(); z <= c.z(); ++z)
          for (int y = a.y(); y <= c.y(); ++y) {
            const std::size_t base = at(static_cast<std::size_t>(origin.x() + a.x() - window.min.x()),
                                        static_cast<std::size_t>(origin.y() + y - window.min.y()),
                                        static_cast<std::size_t>(origin.z() + z - window.min.z()));
            std::uint16_t* cells = field + ((z << 6) | (y << 3) | a.x());
            for (int x = 0; x <= c.x() - a.x(); ++x) {
              cells[x] = std::min(cells[x], scratch_[base + static_cast<std::size_t>(x)]);
            }
          }
      }
}

}  // namespace slalom::scene
