// The coupled planner: generalized-TSP search over order and headings, its
// phases put together (the moves are in local_search, remove_reinsert,
// window_reorder and kicks; the population phase in population).
#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <thread>

#include "dubins_costs.hpp"
#include "edge_length.hpp"
#include "field_checks.hpp"
#include "kicks.hpp"
#include "local_search.hpp"
#include "neighbours.hpp"
#include "population.hpp"
#include "remove_reinsert.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/dtsp/planner.hpp"
#include "tour.hpp"
#include "two_cores.hpp"
#include "window_reorder.hpp"

namespace rumex::dtsp {
namespace {

using detail::DubinsCosts;
using detail::LengthedTour;
using detail::Tour;
using detail::length;
using detail::best_headings;
using detail::local_search;

// Default remove-and-reinsert rounds (PlanOptions::removal_rounds < 0), and
// at least kLeastRemovalRounds: small fields cost little per round, and 100
// per weed left one of 20 clustered 16-weed fields (rho 1, K 10) 4.5 % above
// the exact optimum; with 10 000 rounds 0.04 % (dtsp_exact_bench).
constexpr int kRemovalRoundsPerWeed = 100;
constexpr int kLeastRemovalRounds = 10000;
// Remove-and-reinsert: up to this many weeds per round, and a first
// threshold of a tenth of a mean edge (measured on the clustered 150-weed
// field: 4, 12 and 16 weeds, thresholds 0 to 0.3, all within 0.2 %).
constexpr int kMostRemoved = 12;
constexpr double kStartThresholdEdges = 0.1;
// Stretches re-ordered exactly: 6 weeds (a patch); 7 costs 4x the time for
// nothing more on the benchmark fields.
constexpr int kWindow = 6;
constexpr int kMostPolishPasses = 10;
// A round of the kicks is one kick per five weeds (30 at 150 weeds): a kick
// searched only where it cut costs 0.1-0.2 ms there, a local search of the
// whole tour 3-10 ms, so a round is less work than one kick was before.
constexpr int kWeedsPerKick = 5;
long kicks_per_round(int weeds) { return std::max(1, (weeds + kWeedsPerKick - 1) / kWeedsPerKick); }
// The progress line is told every so many kicks; the kicks stop once the
// limit is less than this many of them away (or than a polish).
constexpr long kKicksPerProgress = 64;
constexpr double kKicksOfMargin = 2.0;
// With a population (PlanOptions::population): each new member and child
// is kicked until this many rounds in a row found nothing (210 kicks in a
// row at 150 weeds), and set apart from the first member by 10 double
// bridges at once. On the dense clustered fields 100 or 400 kicks in a row
// instead were within the spread of two builds at 200, 3 rounds gave
// longer plans (benchmarks/RESULTS.md).
constexpr long kRoundsPerChild = 7;
constexpr int kBridgesApart = 10;

// Exact re-ordering of short stretches, then the local search again, while
// either improves (one pass at least, more while time is left).
template <class TimeLeft>
void polish(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t, TimeLeft&& time_left) {
  for (int pass = 0; pass < kMostPolishPasses && time_left(); ++pass) {
    const double before = length(c, t);
    detail::reorder_windows(c, t, kWindow);
    local_search(c, near, t, time_left);
    if (length(c, t) >= before - 1e-9 || !time_left()) return;
  }
}

// The starting order: the caller's (an open path's after the anchor), else
// the Euclidean tour; for an open path, with the anchor put where it
// lengthens the tour least, then rotated to the front.
std::vector<int> starting_order(const std::vector<Weed>& weeds, const std::vector<Weed>& all, int anchor,
                                const PlanOptions& options) {
  if (!options.start_order.empty()) {
    std::vector<int> order;
    if (anchor >= 0) order.push_back(anchor);
    order.insert(order.end(), options.start_order.begin(), options.start_order.end());
    return order;
  }
  std::vector<int> order = detail::euclidean_order(weeds, options);
  if (anchor < 0) return order;
  const int n = static_cast<int>(order.size());
  int best = 0;
  double best_added = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Weed &a = all[order[i]], &b = all[order[(i + 1) % n]], &s = all[anchor];
    const double added = detail::distance(a, s) + detail::distance(s, b) - detail::distance(a, b);
    if (added < best_added) best_added = added, best = i;
  }
  order.insert(order.begin() + best + 1, anchor);
  std::rotate(order.begin(), order.begin() + best + 1, order.end());
  return order;
}

// Beyond the paper, for the decoupled baseline among obstacles: a heading
// the Alternating Algorithm gives can leave an edge with no free way at all
// (a weed near the fence faced at it, with no room to turn). Such a weed's
// heading is re-chosen among the K headings and the Alternating one turned
// round, for the shortest of its two edges through free space; the others
// keep theirs, so where every edge has a way the plan is the Alternating
// Algorithm's to the bit.
void drivable_headings(const std::vector<Weed>& weeds, const std::vector<int>& order, const PlanOptions& options,
                       std::vector<double>& headings) {
  const std::size_t n = order.size();
  const double rho = options.turning_radius_m;
  auto pose = [&](std::size_t i, double heading) {
    const Weed& w = weeds[order[i % n]];
    return dubins::Pose{w.x_m, w.y_m, heading};
  };
  auto edge = [&](std::size_t i) {  // from the i-th visited weed to the next
    return options.free_space->length_m(pose(i, headings[i]), pose(i + 1, headings[(i + 1) % n]), rho);
  };
  auto around = [&](std::size_t i, double heading) {
    const std::size_t before = (i + n - 1) % n;
    return options.free_space->length_m(pose(before, headings[before]), pose(i, heading), rho) +
           options.free_space->length_m(pose(i, heading), pose(i + 1, headings[(i + 1) % n]), rho);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (edge(i) < FreeSpaceLengths::kNoWay_m) continue;
    // Either end of the edge may be the one facing the wall.
    for (const std::size_t end : {i, (i + 1) % n}) {
      double best_heading = headings[end], best = around(end, headings[end]);
      std::vector<double> candidates{headings[end] + std::numbers::pi};
      for (int h = 0; h < options.headings; ++h) candidates.push_back(2.0 * std::numbers::pi * h / options.headings);
      for (const double heading : candidates)
        if (const double length = around(end, heading); length < best) best = length, best_heading = heading;
      headings[end] = best_heading;
      if (edge(i) < FreeSpaceLengths::kNoWay_m) break;
    }
  }
}

}  // namespace

double dubins_path_length(const std::vector<Weed>& weeds, const std::vector<int>& order,
                          const std::vector<double>& headings_rad, double rho, const OpenEnds& ends,
                          const FreeSpaceLengths* free_space) {
  auto pose = [&](std::size_t i) {
    const Weed& w = weeds.at(order[i]);
    return dubins::Pose{w.x_m, w.y_m, headings_rad[i]};
  };
  const auto edge = [&](const dubins::Pose& a, const dubins::Pose& b) {
    return detail::edge_length_m(free_space, a, b, rho);
  };
  if (order.empty()) return ends.end ? edge(ends.start, *ends.end) : 0.0;
  double total = edge(ends.start, pose(0));
  for (std::size_t i = 0; i + 1 < order.size(); ++i) total += edge(pose(i), pose(i + 1));
  if (ends.end) total += edge(pose(order.size() - 1), *ends.end);
  return total;
}

double dubins_tour_length(const std::vector<Weed>& weeds, const std::vector<int>& order,
                          const std::vector<double>& headings_rad, double rho,
                          const FreeSpaceLengths* free_space) {
  double total = 0.0;
  const std::size_t n = order.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Weed& a = weeds.at(order[i]);
    const Weed& b = weeds.at(order[(i + 1) % n]);
    total += detail::edge_length_m(free_space, {a.x_m, a.y_m, headings_rad[i]},
                                   {b.x_m, b.y_m, headings_rad[(i + 1) % n]}, rho);
  }
  return total;
}

Plan plan_coupled(const std::vector<Weed>& weeds, const PlanOptions& options) {
  detail::check_field(weeds);
  detail::check_options(options);
  if (!options.start_order.empty()) detail::check_permutation(options.start_order, weeds.size(), "start_order");
  const bool one_thread = options.threads == 1 || detail::one_core_only;  // asked, or inside a one-core planner call
  const detail::OneCore on_this_thread(one_thread);
  const auto start = std::chrono::steady_clock::now();
  PhaseClock clock;
  // An open path is a closed tour through one more node, the anchor: from it
  // to the first weed is the lead-in from the start pose, from the last weed
  // back to it is the way to the end pose (or nothing).
  std::vector<Weed> all = weeds;
  const int anchor = options.open ? static_cast<int>(weeds.size()) : -1;
  if (options.open) all.push_back({options.open->start.x_m, options.open->start.y_m});
  // The search's clock: time since the start, less what the caller's pause
  // point blocked (one thread then: check_options).
  std::chrono::steady_clock::duration paused{};
  std::function<void()> pause;  // empty without a pause point
  if (options.pause_point)
    pause = [&] {
      const auto before = std::chrono::steady_clock::now();
      options.pause_point();
      paused += std::chrono::steady_clock::now() - before;
    };
  auto seconds_so_far = [&] {
    if (pause) pause();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start - paused).count();
  };

  const auto near = detail::planning_neighbours(all, options.turning_radius_m);
  clock.end("neighbour lists");
  const DubinsCosts costs(all, options.headings, options.turning_radius_m, near, options.open,
                          options.free_space.get(), pause);
  clock.end("Dubins costs");
  auto within_limit = [&] { return seconds_so_far() <= options.time_limit_s; };

  const double first_search_from_s = seconds_so_far();
  Tour start_tour{starting_order(weeds, all, anchor, options), std::vector<int>(all.size(), 0), anchor};
  best_headings(costs, start_tour);
  // At most half the limit: the search's phases improve more per second.
  local_search(costs, near, start_tour, [&] { return seconds_so_far() <= 0.5 * options.time_limit_s; });
  clock.end("first local search");
  // The search's phases share what the set-up left of the limit.
  const double setup_s = seconds_so_far();
  const double first_search_s = setup_s - first_search_from_s;
  const double removal_until_s = setup_s + 0.6 * std::max(0.0, options.time_limit_s - setup_s);

  // Two independent searches from the same local optimum, one per core, with
  // seeds `seed` and `seed + 1`; the shorter wins (the first on a tie), so
  // the result depends on the seed only (and on the speed, with a time limit).
  auto search = [&](std::uint64_t seed, bool report) {
    std::mt19937_64 rng(seed);
    // Phases, cheapest per weed first: remove-and-reinsert rounds (up to
    // 60 % of the time the set-up left), exact stretch re-ordering, then
    // double-bridge kicks of the whole tour, each searched where it cut (of
    // one tour, or of a population's members and children), and a last
    // re-ordering with full local searches. Each phase stops at its share of
    // the limit or after its rounds. (Kicks inside short stretches were
    // tried: 580 us a round at 150 weeds for 0.3 % on one field of eight;
    // kicks cut close together in the tour, 10 or 30 positions, found longer
    // plans than cuts anywhere on the dense fields.)
    Tour tour = start_tour;
    detail::RemovalSettings removal;
    removal.rounds = options.removal_rounds >= 0
                         ? options.removal_rounds
                         : std::max(kRemovalRoundsPerWeed * static_cast<int>(weeds.size()), kLeastRemovalRounds);
    removal.start_threshold_edges = kStartThresholdEdges;
    removal.most_removed = kMostRemoved;
    long removal_round = 0;
    removal.keep_going = [&](double length_m) {
      if (++removal_round % 16 != 0) return true;  // the clock is read every 16 rounds
      const double elapsed_s = seconds_so_far();
      if (report && options.progress) options.progress(elapsed_s, length_m);
      return elapsed_s <= removal_until_s;
    };
    detail::remove_and_reinsert(costs, near, tour, removal, rng);
    const double polish_from_s = seconds_so_far();
    polish(costs, near, tour, within_limit);
    // The last polish, after the kicks, costs about what this one did, or
    // what the first local search did where lengths are still being read
    // (among obstacles, detours): the kicks leave it that much of the limit.
    // Run to the limit, at 2000 weeds they cost the refinement after the
    // search its share; on the paddock the turning bound its.
    const double reserve_s = std::max(seconds_so_far() - polish_from_s, first_search_s);
    LengthedTour out{tour, length(costs, tour)};
    // Kicks until options.rounds rounds in a row found nothing: a count, not
    // the clock, so that the plan depends on the seed, and a run of failures
    // rather than a total, since on dense clustered fields improvements
    // still come after thousands of failed kicks. Each kick is searched only
    // where it cut; a round is as many kicks as cost about one local search
    // of the whole tour, which is what a kick was searched with until
    // session 14: at the same time limit those found 0.5-2 % longer plans on
    // the dense clustered fields (benchmarks/RESULTS.md).
    const long kicks_a_round = kicks_per_round(static_cast<int>(all.size()));
    const double kicks_from_s = seconds_so_far();
    long kicks = 0;
    double shown_m = out.length_m;  // the population's shortest tour so far, for the progress line
    auto room_for_a_kick = [&](double elapsed_s) {
      const double per_kick_s = kicks > 0 ? (elapsed_s - kicks_from_s) / static_cast<double>(kicks) : 0.0;
      return elapsed_s + std::max(kKicksOfMargin * per_kick_s, reserve_s) <= options.time_limit_s;
    };
    auto before_kick = [&] {
      const double elapsed_s = seconds_so_far();
      if (report && options.progress && kicks % kKicksPerProgress == 0)
        options.progress(elapsed_s, std::min(shown_m, out.length_m));  // out: the single tour's kicks
      if (!room_for_a_kick(elapsed_s)) return false;
      ++kicks;
      return true;
    };
    bool improved = false;
    if (options.population >= 2) {
      const detail::PopulationSettings settings{
          .members = options.population, .bridges_apart = kBridgesApart, .generations_in_a_row = options.generations};
      auto improve = [&](LengthedTour& t) {
        detail::kick_until_stuck(costs, near, t, kRoundsPerChild * kicks_a_round, rng, before_kick,
                                 within_limit);
        shown_m = std::min(shown_m, t.length_m);
      };
      LengthedTour best = detail::evolve(costs, near, out, settings, rng, improve,
                                         [&] { return room_for_a_kick(seconds_so_far()); }, within_limit);
      improved = best.length_m < out.length_m - 1e-9;
      if (improved) out = std::move(best);
    } else {
      improved = detail::kick_until_stuck(costs, near, out, static_cast<long>(options.rounds) * kicks_a_round,
                                          rng, before_kick, within_limit);
    }
    // The stretches of an unchanged tour are re-ordered already.
    if (improved) polish(costs, near, out.tour, within_limit);
    out.length_m = length(costs, out.tour);
    return out;
  };
  LengthedTour second{{}, std::numeric_limits<double>::infinity()};  // with one thread, no second search
  std::thread other;
  if (!one_thread) other = std::thread([&] { second = search(options.seed + 1, false); });
  LengthedTour first = search(options.seed, true);
  if (other.joinable()) other.join();
  const Tour& best = second.length_m < first.length_m - 1e-9 ? second.tour : first.tour;
  Plan plan = detail::to_plan(weeds, costs, best, options.turning_radius_m, options.open);
  clock.end("search");
  plan.phases = clock.phases();
  return plan;
}

Plan plan_euclidean(const std::vector<Weed>& weeds, const PlanOptions& options) {
  detail::check_field(weeds);
  Plan plan{detail::euclidean_order(weeds, options), {}, 0.0};
  const std::size_t n = plan.order.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Weed& a = weeds[plan.order[i]];
    const Weed& b = weeds[plan.order[(i + 1) % n]];
    plan.headings_rad.push_back(std::atan2(b.y_m - a.y_m, b.x_m - a.x_m));
  }
  return plan;
}

Plan plan_decoupled(const std::vector<Weed>& weeds, const PlanOptions& options) {
  detail::check_field(weeds);
  detail::check_options(options);
  const std::vector<int> order = detail::euclidean_order(weeds, options);
  const std::size_t n = order.size();
  // Alternating Algorithm: odd-numbered edges (1st, 3rd, ...) are driven
  // straight, so both of their ends take that edge's direction; the even
  // edges are whatever Dubins path joins the resulting poses.
  std::vector<double> headings(n);
  for (std::size_t i = 0; i < n; i += 2) {
    const Weed& a = weeds[order[i]];
    const Weed& b = weeds[order[(i + 1) % n]];
    const double direction = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
    headings[i] = direction;
    if (i + 1 < n) headings[i + 1] = direction;
  }
  if (options.free_space) drivable_headings(weeds, order, options, headings);
  Plan plan{order, headings, 0.0};
  plan.length_m = dubins_tour_length(weeds, order, headings, options.turning_radius_m, options.free_space.get());
  return plan;
}

}  // namespace rumex::dtsp
