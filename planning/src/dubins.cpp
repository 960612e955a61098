#include "slalom/planning/dubins.hpp"

#include "slalom/planning/angle_constants.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace slalom::planning {

namespace {

// Arcs within this of zero or of a full turn (unit radius) are zero: rounding must not turn an
// almost-straight departure into a full loop.
constexpr double kAngleEps = 1e-9;
// Circle centres closer than this (unit radius) coincide: the straight part vanishes.
constexpr double kTinyDistance = 1e-9;
// Inner tangents are accepted while the circles overlap by less than about 2.5e-8 radius (squared centre
// distance down to 4 - 1e-7, as OMPL): the path then misses the goal by that much, where the exact
// answer would jump to a longer word.
constexpr double kTangentSlack = 1e-7;
// Words are solved when their lower bound is below the best length so far plus this (unit radius), so
// that rounding in a bound never drops a word that ties.
constexpr double kBoundSlack = 1e-9;

[[gnu::always_inline]] inline double wrap(double a) {  // to [0, 2 pi); a multiply and a truncation, as floor and division cost more here
  if (std::abs(a) < 1e9) {
    a -= kTwoPi * static_cast<double>(static_cast<long long>(a * (1.0 / kTwoPi)));
  } else {
    a = std::fmod(a, kTwoPi);
  }
  a += static_cast<double>(a < 0.0) * kTwoPi;  // no branch: its sign is random
  return ((a >= kTwoPi - kAngleEps) | (a < 0.0)) ? 0.0 : a;  // `|`, not `||`: no branch
}

// sin and cos of two angles (the start heading and the relative one), inlined and branch-free: with
// libm's calls they cost more than the rest of a CSC length, and a branch on the quadrant of a random
// heading mispredicts three times in four. Cody-Waite reduction to [-pi/4, pi/4] and fdlibm's minimax
// kernels (< 1 ulp there), the sine and the cosine polynomial side by side in the two lanes of an SSE2
// register (GCC/Clang vector extensions); std:: beyond |x| = 1e5 where the two-part reduction loses bits.
using Double2 = double __attribute__((vector_size(16)));
struct SinCos2 {
  double s0, c0, s1, c1;
};
struct SinCos {
  double s, c;
};
[[gnu::always_inline]] inline SinCos sincos_reduced(double x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // 33 bits: k * kPio2Hi is exact
  constexpr double kPio2Lo = 6.07710050650619224932e-11;
  constexpr double kRound = 0x1.8p52;  // adding it rounds to an integer, which lands in the low bits
  // Lane 0: the sine kernel's coefficients, lane 1: the cosine's.
  constexpr Double2 p1{-1.66666666666666324348e-01, 4.16666666666666019037e-02},
      p2{8.33333333332248946124e-03, -1.38888888888741095749e-03},
      p3{-1.98412698298579493134e-04, 2.48015872894767294178e-05},
      p4{2.75573137070700676789e-06, -2.75573143513906633035e-07},
      p5{-2.50507602534068634195e-08, 2.08757232129817482790e-09},
      p6{1.58969099521155010221e-10, -1.13596475577881948265e-11};
  // sin(x), cos(x) from sin(r), cos(r) by the quadrant: (a, b, c, d) with sin = a sin_r + b cos_r and
  // cos = c sin_r + d cos_r.
  static constexpr double kQuadrant[4][4] = {{1, 0, 0, 1}, {0, 1, -1, 0}, {-1, 0, 0, -1}, {0, -1, 1, 0}};
  const double shifted = x * kTwoOverPi + kRound;
  const double k = shifted - kRound;
  const auto quadrant = static_cast<std::size_t>(std::bit_cast<std::uint64_t>(shifted) & 3);
  const double r = (x - k * kPio2Hi) - k * kPio2Lo, z = r * r;
  const Double2 zz{z, z};
  // Estrin's scheme: half the dependent steps of Horner's.
  const Double2 z2 = zz * zz;
  const Double2 p = (p1 + p2 * zz) + z2 * ((p3 + p4 * zz) + z2 * (p5 + p6 * zz));
  const double sin_r = r + r * z * p[0], cos_r = (1.0 - 0.5 * z) + z * z * p[1];
  const double* q = kQuadrant[quadrant];
  return {q[0] * sin_r + q[1] * cos_r, q[2] * sin_r + q[3] * cos_r};
}
[[gnu::always_inline]] inline SinCos2 sincos2(double a, double b) {
  if (!(std::abs(a) < 1e5 && std::abs(b) < 1e5)) return {std::sin(a), std::cos(a), std::sin(b), std::cos(b)};
  const SinCos sa = sincos_reduced(a), sb = sincos_reduced(b);
  return {sa.s, sa.c, sb.s, sb.c};
}

// sqrt of both lanes: one SSE2 instruction where there is SSE2 (std::sqrt checks for errno, a branch a
// lane).
[[gnu::always_inline]] inline Double2 sqrt2(Double2 a) {
#if defined(__SSE2__)
  return _mm_sqrt_pd(a);
#else
  return Double2{std::sqrt(a[0]), std::sqrt(a[1])};
#endif
}

// The counter-clockwise angles in [0, 2 pi) of two vectors (x, y) (any length but zero), lane by lane;
// angles within kAngleEps of a full turn are 0. Inlined and branch-free like sincos2(): an octant
// reduction with a single division to |r| <= tan(pi/8), then fdlibm's minimax atan kernel (valid to
// 7/16, within an ulp or two of libm).
using Mask2 = long long __attribute__((vector_size(16)));
[[gnu::always_inline]] inline Double2 angle_of2(Double2 x, Double2 y) {
  const Double2 zero{0.0, 0.0}, pi{std::numbers::pi, std::numbers::pi}, two_pi{kTwoPi, kTwoPi};
  const Double2 ax = x < zero ? -x : x, ay = y < zero ? -y : y;
  const Double2 lo = ax < ay ? ax : ay, hi = ax < ay ? ay : ax;
  const Mask2 past_eighth = lo > 0.41421356237309503 * hi;
  const Double2 r = (past_eighth ? lo - hi : lo) / (past_eighth ? lo + hi : hi);
  const Double2 base_hi = past_eighth ? Double2{7.85398163397448278999e-01, 7.85398163397448278999e-01} : zero;
  const Double2 base_lo = past_eighth ? Double2{3.06161699786838301793e-17, 3.06161699786838301793e-17} : zero;
  // fdlibm's atan kernel, its two polynomials in w = r^4 by Estrin's scheme (half Horner's latency).
  const Double2 z = r * r, w = z * z, w2 = w * w;
  const Double2 s1 = z * ((3.33333333333329318027e-01 + 1.42857142725034663711e-01 * w) +
                          w2 * ((9.09088713343650656196e-02 + 6.66107313738753120669e-02 * w) +
                                w2 * (4.97687799461593236017e-02 + 1.62858201153657823623e-02 * w)));
  const Double2 s2 = w * ((-1.99999999998764832476e-01 + -1.11111104054623557880e-01 * w) +
                          w2 * ((-7.69187620504482999495e-02 + -5.83357013379057348645e-02 * w) +
                                w2 * -3.65315727442169155270e-02));
  Double2 a = base_hi - ((r * (s1 + s2) - base_lo) - r);
  a = ay > ax ? std::numbers::pi / 2 - a : a;
  a = x < zero ? pi - a : a;
  return y < zero ? (a < kAngleEps ? zero : two_pi - a) : a;  // a full turn less a hair is none
}
[[gnu::always_inline]] inline double angle_of(double x, double y) {
  assert(x != 0.0 || y != 0.0);
  return angle_of2(Double2{x, x}, Double2{y, y})[0];
}

// Everything in units of the turning radius, in the frame of the start: start at the origin heading
// +x, so its left circle is centred at (0, 1) and its right one at (0, -1). The goal's circles: left
// (x - sin, y + cos), right (x + sin, y - cos) of its relative heading.
struct Problem {
  double c1, s1;      // cosine and sine of the goal heading relative to the start's
  double turn_left;   // wrap(yaw1 - yaw0): the net CCW heading change
  double turn_right;  // wrap(yaw0 - yaw1)
  double l1x, l1y, r1x, r1y;
};

// A word and the vector between the centres of its first and last circles, with its squared length.
struct Candidate {
  DubinsWord word;
  double vx, vy, d2;
};

using Segments = std::array<double, 3>;

Segments solve_csc_same(const Problem& pb, const Candidate& c, bool left) {
  const double s = std::sqrt(c.d2);
  if (s < kTinyDistance) return {left ? pb.turn_left : pb.turn_right, s, 0.0};
  // Outer tangent: the straight runs parallel to the centre line.
  const double t = angle_of(c.vx, left ? c.vy : -c.vy);
  return {t, s, wrap((left ? pb.turn_left : pb.turn_right) - t)};
}

Segments solve_csc_mixed(const Problem& pb, const Candidate& c, bool left_first) {
  const double s = std::sqrt(std::max(c.d2 - 4.0, 0.0));
  // Inner tangent: the centre vector is s*w +- 2*n with w the straight's direction and n its right
  // normal, so w = (s v +- 2 R90(v)) / |v|^2 with R90(x, y) = (-y, x).
  const double k = left_first ? 2.0 : -2.0;
  const double wx = s * c.vx - k * c.vy;  // times |v|^2, which the angles ignore
  const double wy = s * c.vy + k * c.vx;
  const double t = angle_of(wx, left_first ? wy : -wy);
  return {t, s, wrap(left_first ? t - pb.turn_left : pb.turn_left + t)};
}

Segments solve_ccc(const Problem& pb, const Candidate& c, bool left_first) {
  // The middle circle touches both end circles: centre at height h over the midpoint of their centre
  // line, on the side that makes its arc the long one (> pi), the only one that can be optimal.
  const double d = std::sqrt(c.d2);
  const double h = std::sqrt(std::max(4.0 - 0.25 * c.d2, 0.0));
  const double px = -c.vy / d, py = c.vx / d;  // left normal of the centre line
  const double side = left_first ? h : -h;
  // The middle circle's centre relative to the first circle's; the heading where they meet is R90 of it.
  const double mx = 0.5 * c.vx + side * px, my = 0.5 * c.vy + side * py;
  const double x = std::min(0.25 * d, 1.0);
  const double middle = kTwoPi - 2.0 * angle_of(std::sqrt((1.0 - x) * (1.0 + x)), x);  // 2 pi - 2 asin(d / 4)
  if (left_first) {
    const double t = angle_of(-my, mx);
    return {t, middle, wrap(pb.turn_left - t + middle)};
  }
  const double t = angle_of(my, mx);
  return {t, middle, wrap(middle - t - pb.turn_left)};
}

Segments solve(const Problem& pb, const Candidate& c) {
  switch (c.word) {
    case DubinsWord::LSL: return solve_csc_same(pb, c, true);
    case DubinsWord::RSR: return solve_csc_same(pb, c, false);
    case DubinsWord::LSR: return solve_csc_mixed(pb, c, true);
    case DubinsWord::RSL: return solve_csc_mixed(pb, c, false);
    case DubinsWord::LRL: return solve_ccc(pb, c, true);
    case DubinsWord::RLR: return solve_ccc(pb, c, false);
  }
  return {};
}

struct Best {
  DubinsWord word = DubinsWord::LSL;
  Segments segments{};  // unit radius
  double length = 0.0;
};

[[gnu::always_inline]] inline Problem make_problem(const Pose2D& start, const Pose2D& goal, double radius) {
  assert(radius > 0.0);
  const double relative_yaw = goal.yaw - start.yaw;
  const SinCos2 h = sincos2(start.yaw, relative_yaw);
  const double inv = 1.0 / radius, dx = (goal.x - start.x) * inv, dy = (goal.y - start.y) * inv;
  const double x = h.c0 * dx + h.s0 * dy, y = h.c0 * dy - h.s0 * dx;
  Problem pb{};
  pb.c1 = h.c1, pb.s1 = h.s1;
  pb.turn_left = wrap(relative_yaw);
  pb.turn_right = pb.turn_left == 0.0 ? 0.0 : kTwoPi - pb.turn_left;
  pb.l1x = x - pb.s1, pb.l1y = y + pb.c1, pb.r1x = x + pb.s1, pb.r1y = y - pb.c1;
  return pb;
}

[[gnu::always_inline]] inline Candidate make_candidate(DubinsWord w, double vx, double vy) { return {w, vx, vy, vx * vx + vy * vy}; }
// Centre vectors: from the start's left circle (0, 1) or right one (0, -1) to the goal's.
[[gnu::always_inline]] inline Candidate lsl(const Problem& pb) { return make_candidate(DubinsWord::LSL, pb.l1x, pb.l1y - 1.0); }
[[gnu::always_inline]] inline Candidate rsr(const Problem& pb) { return make_candidate(DubinsWord::RSR, pb.r1x, pb.r1y + 1.0); }
[[gnu::always_inline]] inline Candidate lsr(const Problem& pb) { return make_candidate(DubinsWord::LSR, pb.r1x, pb.r1y - 1.0); }
[[gnu::always_inline]] inline Candidate rsl(const Problem& pb) { return make_candidate(DubinsWord::RSL, pb.l1x, pb.l1y + 1.0); }
[[gnu::always_inline]] inline Candidate rlr(const Candidate& rsr) { return {DubinsWord::RLR, rsr.vx, rsr.vy, rsr.d2}; }
[[gnu::always_inline]] inline Candidate lrl(const Candidate& lsl) { return {DubinsWord::LRL, lsl.vx, lsl.vy, lsl.d2}; }

// Whether a word other than LSL and RSR needs solving at all, against the best length so far: the
// straight part plus the least net turning the word allows (t - q is fixed modulo 2 pi); a CCC middle
// arc exceeds pi and shrinks with the distance of the outer circles.
[[gnu::always_inline]] inline bool mixed_may_beat(const Problem& pb, const Candidate& c, double best) {
  return c.d2 >= 4.0 - kTangentSlack &&
         std::sqrt(std::max(c.d2 - 4.0, 0.0)) + std::min(pb.turn_left, pb.turn_right) < best;
}
// A CCC word's middle arc m = 2 pi - 2 asin(d / 4) (d: the distance of the outer circles) and its outer
// arcs add up to `turn` + m modulo 2 pi (`turn`: the net turn in the direction of the outer arcs).
// Without the asin: x <= asin(x) <= x + (pi/2 - 1) x^3 on [0, 1] bounds m, and where the bounds of
// turn + m fall in one turn, the outer arcs are at least the lower one modulo 2 pi.
[[gnu::always_inline]] inline bool ccc_may_beat(const Candidate& c, double turn, double best) {
  // The distance test first: it is known early, best only after every other word.
  if (!(c.d2 < 16.0 && c.d2 > kTinyDistance * kTinyDistance && best > std::numbers::pi)) return false;
  const double x = 0.25 * std::sqrt(c.d2);
  const double m_lo = kTwoPi - 2.0 * (x + (std::numbers::pi / 2 - 1.0) * x * x * x), m_hi = kTwoPi - 2.0 * x;
  const double lo = turn + m_lo, hi = turn + m_hi + kBoundSlack;  // both in [0, 4 pi)
  const bool one_turn = (lo >= kTwoPi) == (hi >= kTwoPi);
  const double arcs = one_turn ? (lo >= kTwoPi ? lo - kTwoPi : lo) : 0.0;
  return m_lo + arcs < best + kBoundSlack;
}

// The shortest word with its segments, in units of the radius.
Best shortest_unit(const Pose2D& start, const Pose2D& goal, double radius) {
  const Problem pb = make_problem(start, goal, radius);
  Best best;
  best.length = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Candidate& c) {
    const Segments seg = solve(pb, c);
    const double len = seg[0] + seg[1] + seg[2];
    if (len < best.length) best = {c.word, seg, len};
  };
  const Candidate l = lsl(pb), r = rsr(pb);
  consider(l);
  consider(r);
  for (const Candidate& c : {lsr(pb), rsl(pb)})
    if (mixed_may_beat(pb, c, best.length)) consider(c);
  if (const Candidate c = rlr(r); ccc_may_beat(c, pb.turn_right, best.length)) consider(c);
  if (const Candidate c = lrl(l); ccc_may_beat(c, pb.turn_left, best.length)) consider(c);
  return best;
}

// The shorter of LSL and RSR, in two lanes (RSR is LSL mirrored: every cross product negated), without
// trigonometry: the arcs add up to the net turn, plus a full loop unless the straight's direction v lies
// on the turn from the start heading to the goal's, an orientation test. The tolerances are those of
// angle_of() and wrap(), so that the result equals the sum of the segments solve_csc_same() finds.
[[gnu::always_inline]] inline double same_side_lengths(const Problem& pb) {
  const Double2 zero{0.0, 0.0}, one{1.0, 1.0}, mirror{1.0, -1.0};
  const Double2 vx{pb.l1x, pb.r1x}, vy{pb.l1y - 1.0, pb.r1y + 1.0};  // lane 0: LSL, lane 1: RSR
  const Double2 d2 = vx * vx + vy * vy;
  const Double2 s = sqrt2(d2);
  const Double2 turn{pb.turn_left, pb.turn_right};
  // v in the frame of the start heading (a0, b0) and of the goal heading (a1, b1); the net turn (tx, ty).
  const Double2 a0 = vx, b0 = mirror * vy;
  const Double2 a1 = pb.c1 * vx + pb.s1 * vy, b1 = mirror * (pb.c1 * vy - pb.s1 * vx);
  const Mask2 no_turn = turn == zero;
  const Double2 tx = no_turn ? one : Double2{pb.c1, pb.c1}, ty = no_turn ? zero : mirror * pb.s1;
  const Double2 tol = kAngleEps * s;
  const Double2 abs_b0 = b0 < zero ? -b0 : b0, abs_b1 = b1 < zero ? -b1 : b1;
  // Whether the angle of v is at most that of the net turn, both in [0, 2 pi): by half planes, then orientation.
  const Mask2 v_low = (b0 > zero) | ((b0 == zero) & (a0 >= zero)), t_low = (ty > zero) | ((ty == zero) & (tx >= zero));
  const Mask2 le = ((v_low != t_low) & v_low) | ((v_low == t_low) & (a0 * ty - b0 * tx >= zero));
  const Mask2 on_turn = ((a0 > zero) & (abs_b0 < tol)) | ((a1 > zero) & (abs_b1 < tol)) | le;
  const Double2 loop = on_turn ? zero : Double2{kTwoPi, kTwoPi};
  const Double2 len = s < kTinyDistance ? s + turn : s + turn + loop;
  return std::min(len[0], len[1]);
}

// The shorter of LSR and RSL (+inf where neither exists), both solved at once in the two lanes of a
// register, unconditionally: deciding which of them to solve cost more than solving both.
[[gnu::always_inline]] inline double mixed_lengths(const Problem& pb) {
  const Double2 zero{0.0, 0.0}, two_pi{kTwoPi, kTwoPi}, inf = zero + std::numeric_limits<double>::infinity();
  const Double2 vx{pb.r1x, pb.l1x}, vy{pb.r1y - 1.0, pb.l1y + 1.0};  // lane 0: LSR, lane 1: RSL
  const Double2 d2 = vx * vx + vy * vy, straight2 = d2 - 4.0;
  const Double2 s = sqrt2(straight2 > 0.0 ? straight2 : Double2{0.0, 0.0});
  const Double2 k{2.0, -2.0};
  // The straight's direction (times |v|^2) as in solve_csc_mixed(); the first arc t is its angle, for
  // RSL clockwise.
  const Double2 wx = s * vx - k * vy, wy = s * vy + k * vx;
  const Double2 t = angle_of2(wx, Double2{1.0, -1.0} * wy);
  // The last arc: wrap(t - turn) for LSR, wrap(turn + t) for RSL, with t, turn in [0, 2 pi).
  Double2 q = t + Double2{-pb.turn_left, pb.turn_left};
  q = q < zero ? q + two_pi : q;
  q = q >= two_pi ? q - two_pi : q;
  q = q >= kTwoPi - kAngleEps ? zero : q;
  const Double2 len = d2 >= 4.0 - kTangentSlack ? s + t + q : inf;
  return std::min(len[0], len[1]);
}

// The length alone: the four CSC words unconditionally, two at a time, CCC rarely.
[[gnu::always_inline]] inline double shortest_unit_length(const Pose2D& start, const Pose2D& goal, double radius) {
  const Problem pb = make_problem(start, goal, radius);
  double best = std::min(same_side_lengths(pb), mixed_lengths(pb));
  const auto ccc = [&](const Candidate& c, double turn) {
    if (!ccc_may_beat(c, turn, best)) return;
    const Segments seg = solve(pb, c);
    best = std::min(best, seg[0] + seg[1] + seg[2]);
  };
  ccc(rlr(rsr(pb)), pb.turn_right);
  ccc(lrl(lsl(pb)), pb.turn_left);
  return best;
}

}  // namespace

Pose2D DubinsPath::at(double s) const {
  static constexpr std::array<std::array<int, 3>, 6> kTurns{{
      {1, 0, 1}, {-1, 0, -1}, {1, 0, -1}, {-1, 0, 1}, {-1, 1, -1}, {1, -1, 1}}};  // +1 left, -1 right
  const auto& turns = kTurns[static_cast<std::size_t>(word)];
  Pose2D p = start;
  s = std::max(s, 0.0);
  for (std::size_t i = 0; i < 3 && s > 0.0; ++i) {
    const double v = std::min(s, segment_lengths[i]);
    s -= v;
    if (turns[i] == 0) {
      p.x += v * std::cos(p.yaw);
      p.y += v * std::sin(p.yaw);
      continue;
    }
    const double dyaw = turns[i] * v / radius;
    p.x += turns[i] * radius * (std::sin(p.yaw + dyaw) - std::sin(p.yaw));
    p.y -= turns[i] * radius * (std::cos(p.yaw + dyaw) - std::cos(p.yaw));
    p.yaw += dyaw;
  }
  return p;
}

std::vector<Pose2D> DubinsPath::sample(double step) const {
  assert(step > 0.0);
  const double total = length();
  const auto n = static_cast<std::size_t>(std::ceil(total / step));
  std::vector<Pose2D> out;
  out.reserve(std::max<std::size_t>(n, 1) + 1);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(static_cast<double>(i) * step));
  out.push_back(at(total));
  if (out.size() == 1) out.push_back(out.front());
  return out;
}

DubinsPath shortest_dubins_path(const Pose2D& start, const Pose2D& goal, double radius) {
  const Best b = shortest_unit(start, goal, radius);
  return {start, radius, b.word, {b.segments[0] * radius, b.segments[1] * radius, b.segments[2] * radius}};
}

double dubins_length(const Pose2D& start, const Pose2D& goal, double radius) {
  return shortest_unit_length(start, goal, radius) * radius;
}

}  // namespace slalom::planning
