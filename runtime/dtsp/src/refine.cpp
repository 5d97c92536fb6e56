// Heading refinement for a fixed order: the cycle DP over a fine heading set.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cycle_dp.hpp"
#include "edge_length.hpp"
#include "field_checks.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"
#include "two_cores.hpp"

namespace rumex::dtsp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A fine pair's length through free space: its plain Dubins length where
// that path is free, else +infinity. Searching detours for the n fine^2
// pairs would cost thousands of lattice searches for edges no tour keeps;
// the plan's own headings (with their detours) stay a candidate instead.
// `clear_*` is each end's clearance: a path of length L has every point
// within L / 2 of one of its ends, so a pair shorter than twice the smaller
// clearance is free without a check.
double free_or_infinite(const FreeSpaceLengths& space, const dubins::Pose& from, const dubins::Pose& to,
                        double clear_from, double clear_to, double rho) {
  const dubins::Path path = dubins::shortest_path(from, to, rho);
  const double length = path.length_m();
  if (length < 2.0 * std::min(clear_from, clear_to)) return length;
  return space.space().is_free(path) ? length : kInf;
}

// Closed tours up to this many weeds get the exact cycle DP, O(n k^3); larger
// ones the path DP cut at the first weed (below).
constexpr int kExactCycleUpTo = 1000;
// Weeds whose pairs are timed to size the fine set under a deadline.
constexpr int kProbeWeeds = 200;
// Positions whose pair lengths are computed at a time.
constexpr int kStretch = 64;

using Clock = std::chrono::steady_clock;

// The pair lengths of a stretch of kStretch positions, computed on both
// cores when the DP first asks for one of them: the DPs walk positions in
// order, so each is computed once, and only k^2 kStretch are kept.
class EdgeStretch {
 public:
  using Length = std::function<double(int i, int a, int b)>;
  EdgeStretch(int n, int k, Length length, std::function<void()> pause_point)
      : n_(n), k_(k), length_(std::move(length)), pause_point_(std::move(pause_point)),
        values_(static_cast<std::size_t>(kStretch) * k * k) {}
  bool holds(int i) const { return i >= first_ && i < first_ + kStretch; }
  // False if `deadline` came first (the stretch is then incomplete).
  bool fill_from(int i, const std::optional<Clock::time_point>& deadline) {
    first_ = i;
    const int last = std::min(n_, i + kStretch);
    std::atomic<bool> late{false};
    detail::on_two_cores([&](int start, int stride) {
      for (int p = i + start; p < last && !late; p += stride) {
        detail::pause_on_caller(pause_point_, start);
        if (deadline && Clock::now() >= *deadline) late = true;
        for (int a = 0; a < k_; ++a)
          for (int b = 0; b < k_; ++b) values_[(static_cast<std::size_t>(p - i) * k_ + a) * k_ + b] = length_(p, a, b);
      }
    });
    return !late;
  }
  double operator()(int i, int a, int b) const {
    return values_[(static_cast<std::size_t>(i - first_) * k_ + a) * k_ + b];
  }
  // Computed now, not kept.
  double length(int i, int a, int b) const { return length_(i, a, b); }

 private:
  int n_, k_;
  Length length_;
  std::function<void()> pause_point_;
  std::vector<double> values_;
  int first_ = -kStretch - 1;
};

}  // namespace

Plan refine_headings(const std::vector<Weed>& weeds, const Plan& plan, int fine, double rho,
                     const std::optional<OpenEnds>& open, const FreeSpaceLengths* free_space,
                     std::optional<std::chrono::steady_clock::time_point> deadline,
                     const std::function<void()>& pause_point) {
  detail::check_field(weeds);
  if (fine < 1) throw std::invalid_argument("refine_headings: fine_headings must be at least 1");
  // On two cores only the calling thread's share would stand still.
  if (pause_point && !detail::one_core_only)
    throw std::invalid_argument("refine_headings: a pause point needs one core (inside a dtsp::OneCoreScope)");
  const int n = static_cast<int>(plan.order.size());
  for (int i : plan.order) (void)weeds.at(i);  // an index out of range throws here, not on a thread
  if (plan.headings_rad.size() != plan.order.size())
    throw std::invalid_argument("refine_headings: one heading per visited weed, please");
  const auto now = [] { return std::chrono::steady_clock::now(); };
  // The plan's own length, as the result's is priced (a caller's plan may
  // leave length_m unset, e.g. an order with headings still to choose).
  Plan kept = plan;
  kept.closed = !open;
  kept.length_m = open ? dubins_path_length(weeds, plan.order, plan.headings_rad, rho, *open, free_space)
                       : dubins_tour_length(weeds, plan.order, plan.headings_rad, rho, free_space);
  if (deadline && now() >= *deadline) return kept;
  std::vector<double> clearance(n, kInf);
  if (free_space)
    for (int i = 0; i < n; ++i) {
      const Weed& w = weeds[plan.order[i]];
      clearance[i] = free_space->space().clearance_m(freespace::Point{w.x_m, w.y_m});
    }
  auto pair_length = [&](const dubins::Pose& from, const dubins::Pose& to, double clear_from, double clear_to,
                         bool both_planned) {
    if (!free_space) return dubins::shortest_path(from, to, rho).length_m();
    if (both_planned) return free_space->length_m(from, to, rho);  // the planner's own edge, detour kept
    return free_or_infinite(*free_space, from, to, clear_from, clear_to, rho);
  };
  // With a deadline the time left may not allow every fine heading: the
  // pair lengths are the work, n fine^2 of them (timed on the first pairs),
  // and the cycle DP's n fine^3 steps about as much again on small fields.
  // Then the fine set shrinks to what it allows, and the plan's own headings
  // stay candidates (so that any fine set, not only multiples of the plan's
  // K, never lengthens it). Where all fit, the result is the one without a
  // deadline.
  bool reduced = false;
  if (deadline) {
    const Clock::time_point started = now();
    int pairs = 0;
    for (int i = 0; i < std::min(n, kProbeWeeds); ++i) {
      if (pause_point) pause_point();
      for (int h = 0; h < fine; h += std::max(1, fine / 8), ++pairs) {
        const Weed& a = weeds[plan.order[i]];
        const Weed& b = weeds[plan.order[(i + 1) % n]];
        (void)pair_length({a.x_m, a.y_m, 0.0}, {b.x_m, b.y_m, 2.0 * std::numbers::pi * h / fine}, clearance[i],
                          clearance[(i + 1) % n], false);
      }
    }
    const double per_pair_s = std::chrono::duration<double>(now() - started).count() / pairs;
    const double left_s = std::chrono::duration<double>(*deadline - now()).count();
    // n k^2 pairs on two cores, and the DP after them.
    const double dp_factor = !open && n <= kExactCycleUpTo ? 2.0 : 1.35;
    const int affordable = static_cast<int>(std::sqrt(std::max(0.0, left_s * 2.0 / dp_factor / (per_pair_s * n))));
    if (affordable < fine) {
      reduced = true;
      fine = affordable - 1;  // and the plan's own heading
      if (fine < 2) return kept;
    }
  }
  const bool keep_own = free_space || reduced;
  // Through free space (and with a reduced set), each position also keeps the
  // plan's own heading as candidate `fine`: the plan's tour, detours and all,
  // stays feasible for the DP, so the result is never longer than the plan.
  // Without either, the candidates are the fine set alone.
  const int k = keep_own ? fine + 1 : fine;
  auto heading = [&](int i, int h) { return h == fine ? plan.headings_rad[i] : 2.0 * std::numbers::pi * h / fine; };
  auto pose = [&](int i, int h) {
    const Weed& w = weeds[plan.order[i]];
    return dubins::Pose{w.x_m, w.y_m, heading(i, h)};
  };
  // The pair lengths from the i-th visited weed with heading a to the next
  // with b are most of the work (12.8 M at 2000 weeds and 80 headings): on
  // both cores, a stretch of positions at a time, as the DP walks the tour
  // (k^2 per position for the stretch in hand, not n k^2 at once: 512 MB
  // at 10 000 weeds).
  EdgeStretch stretch(n, k, [&](int i, int a, int b) {
    const int j = (i + 1) % n;
    return pair_length(pose(i, a), pose(j, b), clearance[i], clearance[j], a == fine && b == fine);
  }, pause_point);
  bool cut = false;
  auto edge_cost = [&](int i, int a, int b) {
    if (!stretch.holds(i) && !cut) cut = !stretch.fill_from(i, deadline);
    return cut ? 0.0 : stretch(i, a, b);
  };
  Plan refined{plan.order, {}, 0.0, !open};
  if (!open && n <= kExactCycleUpTo && !reduced) {
    // The cycle DP reads every pair k times: all n k^2 kept.
    std::vector<std::vector<double>> edge(n, std::vector<double>(static_cast<std::size_t>(k) * k));
    std::atomic<bool> late{false};
    detail::on_two_cores([&](int first, int stride) {
      for (int i = first; i < n && !late; i += stride) {
        detail::pause_on_caller(pause_point, first);
        if (deadline && now() >= *deadline) late = true;
        for (int a = 0; a < k; ++a)
          for (int b = 0; b < k; ++b) edge[i][a * k + b] = stretch.length(i, a, b);
      }
    });
    if (late) return kept;
    auto cycle_cost = [&](int i, int a, int b) { return edge[i][a * k + b]; };
    for (int i = 0; const int h : detail::best_cycle_headings(n, k, cycle_cost)) refined.headings_rad.push_back(heading(i++, h));
  } else if (!open) {
    // Large closed tours: the cycle cut at its first weed, which keeps the
    // plan's heading, and the path DP through the rest: O(n k^2) instead of
    // the cycle DP's O(n k^3) (2.6 G steps at 5000 weeds and 80 headings),
    // never longer than the plan, and the cycle DP's optimum but for the
    // first weed's heading.
    const dubins::Pose first{weeds[plan.order[0]].x_m, weeds[plan.order[0]].y_m, plan.headings_rad[0]};
    auto from_first = [&](int b) { return pair_length(first, pose(1, b), clearance[0], clearance[1], b == fine); };
    auto to_first = [&](int a) {
      return pair_length(pose(n - 1, a), first, clearance[n - 1], clearance[0], a == fine);
    };
    auto inner = [&](int i, int a, int b) { return edge_cost(i + 1, a, b); };
    const auto best = detail::best_path_headings(n - 1, k, from_first, inner, to_first);
    refined.headings_rad.push_back(plan.headings_rad[0]);
    for (int i = 1; const int h : best) refined.headings_rad.push_back(heading(i++, h));
  } else {
    const double clear_start = free_space ? free_space->space().clearance_m(freespace::Point{open->start.x_m, open->start.y_m}) : kInf;
    const double clear_end =
        free_space && open->end ? free_space->space().clearance_m(freespace::Point{open->end->x_m, open->end->y_m}) : kInf;
    const auto best = detail::best_path_headings(
        n, k, [&](int b) { return pair_length(open->start, pose(0, b), clear_start, clearance[0], b == fine); },
        edge_cost,
        [&](int a) {
          return open->end ? pair_length(pose(n - 1, a), *open->end, clearance[n - 1], clear_end, a == fine) : 0.0;
        });
    for (int i = 0; const int h : best) refined.headings_rad.push_back(heading(i++, h));
  }
  if (cut) return kept;  // the deadline came in the middle: the plan stands
  refined.length_m = open ? dubins_path_length(weeds, refined.order, refined.headings_rad, rho, *open, free_space)
                          : dubins_tour_length(weeds, refined.order, refined.headings_rad, rho, free_space);
  refined.fine_headings = fine;
  // Never longer than the plan: a fine set without the plan's headings
  // (fewer than its K, or no multiple of it), or every candidate blocked on
  // some edge (no plan heading kept, or a plan whose edge has no detour
  // either), leaves the plan as it was.
  if (!(refined.length_m <= kept.length_m)) return kept;
  return refined;
}

}  // namespace rumex::dtsp
