// The turning-aware lower bound: the ascent of the split's penalties and the
// choice of theta. The derivation is in rumex/dtsp/turning_bound.hpp, the
// charges in turning_charges.cpp, the tree side in split_tree.cpp.
#include "rumex/dtsp/turning_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "field_checks.hpp"
#include "split_tree.hpp"
#include "turning_charges.hpp"

namespace rumex::dtsp {
namespace {

using detail::Evaluation;
using detail::Lengths;
using detail::Penalties;

constexpr double kInf = std::numeric_limits<double>::infinity();
// One theta for every pair (fields beyond kSplitUpTo): 0 prices turning alone; near 1 the Euclidean part carries
// the length and the charges only what turning adds. Which wins depends on
// the field; sparse ones, the likeliest at scale, first, in case the
// deadline comes.
constexpr double kThetas[] = {1.0, 0.9, 0.75, 0.5, 0.0};
// The ascent's step shrinks after this many steps without a better bound.
constexpr int kPatience = 20;
// The potentials' steps against the penalties' (measured on the benchmark
// fields: at full size they swamp the ascent).
constexpr double kPotentialStep = 0.3;
// Up to this many weeds each candidate pair's length is split between the
// tree and the charges (an O(n^2) 1-tree a step); beyond, one theta for all.
constexpr int kSplitUpTo = 2000;
// The split's pairs beyond the candidates: all on the tree's side (theta0;
// 0.9 was measured too, no row better by more than 3 %).
constexpr double kBeyondCandidatesTheta = 1.0;
// The split's two ascents, by the largest gap a step aims at, as a share of
// the bound so far. The first steps boldly at the tour's length, which
// suits sparse and clustered fields; on dense fields (10 weeds per square
// turning radius) such steps threw the bound to -900 m first, and it had
// not recovered in 400 steps: the second aims at most 25 % above.
constexpr double kSplitGapCaps[] = {kInf, 0.25};

// The minimum spanning tree's length over `points` (Prim, O(n^2)): an open
// path through them all is a spanning tree, so no shorter.
double spanning_tree_m(const std::vector<Weed>& points) {
  const int n = static_cast<int>(points.size());
  if (n < 2) return 0.0;
  std::vector<double> reach(n, kInf);
  std::vector<bool> in_tree(n, false);
  reach[0] = 0.0;
  double total = 0.0;
  for (int added = 0; added < n; ++added) {
    int next = -1;
    for (int v = 0; v < n; ++v)
      if (!in_tree[v] && (next < 0 || reach[v] < reach[next])) next = v;
    in_tree[next] = true;
    total += reach[next];
    for (int v = 0; v < n; ++v)
      if (!in_tree[v]) reach[v] = std::min(reach[v], detail::distance(points[next], points[v]));
  }
  return total;
}

void check(const std::vector<Weed>& weeds, const TurningBoundOptions& o) {
  detail::check_field(weeds);
  if (!(o.turning_radius_m > 0.0) || !std::isfinite(o.turning_radius_m))
    throw std::invalid_argument("turning_bound: the turning radius must be a positive number of metres");
  if (o.headings_rad.empty()) throw std::invalid_argument("turning_bound: at least one heading, please");
  for (double h : o.headings_rad)
    if (!std::isfinite(h)) throw std::invalid_argument("turning_bound: headings must be finite");
  if (o.iterations < 1) throw std::invalid_argument("turning_bound: iterations must be >= 1");
  if (o.candidates < 1) throw std::invalid_argument("turning_bound: candidates must be >= 1");
  if (!(o.candidate_radii >= 0.0) || !std::isfinite(o.candidate_radii))
    throw std::invalid_argument("turning_bound: candidate_radii must be a number >= 0");
  if (o.held_karp_m && !(*o.held_karp_m >= 0.0 && std::isfinite(*o.held_karp_m)))
    throw std::invalid_argument("turning_bound: held_karp_m must be a length >= 0");
  if (o.tour_length_m && !(*o.tour_length_m > 0.0 && std::isfinite(*o.tour_length_m)))
    throw std::invalid_argument("turning_bound: tour_length_m must be a positive length");
  if (o.open && (!std::isfinite(o.open->start.x_m) || !std::isfinite(o.open->start.y_m) ||
                 !std::isfinite(o.open->start.heading_rad) ||
                 (o.open->end && (!std::isfinite(o.open->end->x_m) || !std::isfinite(o.open->end->y_m) ||
                                  !std::isfinite(o.open->end->heading_rad)))))
    throw std::invalid_argument("turning_bound: the open path's ends must be finite poses");
}

}  // namespace

std::vector<double> candidate_headings(int k) {
  if (k < 1) throw std::invalid_argument("candidate_headings: K must be >= 1");
  std::vector<double> headings(k);
  for (int h = 0; h < k; ++h) headings[h] = 2.0 * std::numbers::pi * h / k;
  return headings;
}

namespace {

// One subgradient ascent: `evaluate_at()` gives the bound at the current
// penalties and its slope's squared norm, `step_by(t)` moves them t along
// the slope; steps of Polyak's size toward `aim` (but at most gap_cap times
// the best bound above it), halved after kPatience steps without a better
// bound. (Going back to the best penalties at each halving was tried: it
// stalls sooner.) Returns the best value.
template <class Evaluate, class Step>
double ascend(int iterations, double aim, double gap_cap, const std::optional<std::chrono::steady_clock::time_point>& deadline,
              int& steps, Evaluate&& evaluate_at, Step&& step_by) {
  double best = -kInf, scale = 2.0;
  int since_better = 0;
  for (int it = 0; it < iterations; ++it) {
    if (steps > 0 && deadline && std::chrono::steady_clock::now() > *deadline) break;
    ++steps;
    const auto [value, norm] = evaluate_at();
    if (value > best + 1e-12) {
      best = value;
      since_better = 0;
    } else if (++since_better >= kPatience) {
      scale /= 2.0;
      since_better = 0;
    }
    if (norm == 0.0) break;  // every weed picked once each way: nothing left to move
    step_by(scale * std::min(std::max(aim - value, 0.01 * aim), gap_cap * std::fabs(best)) / norm);
  }
  return best;
}

double squared_norm(const Penalties& slope) {
  double norm = 0.0;
  for (const auto* part : {&slope.lambda, &slope.mu, &slope.u})
    for (double g : *part) norm += g * g;
  return norm;
}

void step_penalties(Penalties& p, const Penalties& slope, double t) {
  for (std::size_t i = 0; i < p.lambda.size(); ++i) {
    p.lambda[i] += t * slope.lambda[i];
    p.mu[i] += t * slope.mu[i];
  }
  for (std::size_t v = 0; v < p.u.size(); ++v) p.u[v] += kPotentialStep * t * slope.u[v];
}

Penalties zero_penalties(const Lengths& l, bool open) {
  Penalties p;
  p.lambda.assign(open ? l.n + 1 : l.n, 0.0);
  p.mu.assign(p.lambda.size(), 0.0);
  p.u.assign(static_cast<std::size_t>(l.n) * l.k, 0.0);
  return p;
}

}  // namespace

TurningBound turning_bound(const std::vector<Weed>& weeds, const TurningBoundOptions& options) {
  check(weeds, options);
  const int n = static_cast<int>(weeds.size());
  const bool open = options.open.has_value();
  TurningBound result;
  result.theta = 1.0;
  // The lengths first: where the clock stops them, nothing else is spent.
  const std::optional<Lengths> lengths = detail::lengths_of(weeds, options);
  if (!lengths) {
    result.length_m = open ? 0.0 : options.held_karp_m.value_or(0.0);
    return result;
  }
  const Lengths& l = *lengths;
  double euclidean_m = 0.0;
  if (open) {
    std::vector<Weed> points = weeds;
    points.push_back({options.open->start.x_m, options.open->start.y_m});
    if (options.open->end) points.push_back({options.open->end->x_m, options.open->end->y_m});
    euclidean_m = spanning_tree_m(points);
  } else {
    euclidean_m = options.held_karp_m ? *options.held_karp_m : held_karp_bound(weeds, 300, std::nullopt, options.deadline);
  }
  result.length_m = euclidean_m;  // theta = 1 with nothing charged: the Euclidean part alone
  result.charged = true;
  const double aim = options.tour_length_m ? *options.tour_length_m : 2.0 * std::max(euclidean_m, 1e-9);

  if (n <= kSplitUpTo) {
    const detail::Pairs pairs = detail::pairs_of(l);
    const double theta0 = kBeyondCandidatesTheta;
    const int tree_nodes = open ? n + 1 : n;  // an open path's start is one more node of the tree
    for (const double gap_cap : kSplitGapCaps) {
      Penalties p = zero_penalties(l, open);
      std::vector<double> pi(tree_nodes, 0.0);
      std::vector<double> share = pairs.line_m;  // all on the tree's side: the Euclidean 1-tree at first
      std::vector<int> degree(tree_nodes);
      std::vector<char> used(pairs.count);
      std::vector<double> tree_share(l.slots()), share_slope(pairs.count);
      Evaluation e;
      const double best = ascend(
          options.iterations, aim, gap_cap, options.deadline, result.steps,
          [&] {
            for (int c = 0; c < l.slots(); ++c) tree_share[c] = share[pairs.id[c]];
            const double tree =
                open ? detail::split_open_tree(weeds, l, pairs, share, theta0, pi, *options.open, degree, used)
                     : detail::split_one_tree(weeds, l, pairs, share, theta0, pi, degree, used);
            e = detail::evaluate_charges(l, tree_share, theta0, p, open);
            for (int q = 0; q < pairs.count; ++q) share_slope[q] = used[q];
            for (int c = 0; c < l.slots(); ++c) share_slope[pairs.id[c]] -= e.picks[c];
            double norm = squared_norm(e.slope);
            for (int v = 0; v < tree_nodes; ++v) norm += (degree[v] - 2.0) * (degree[v] - 2.0);
            for (double g : share_slope) norm += g * g;
            return std::pair{tree + e.value, norm};
          },
          [&](double t) {
            step_penalties(p, e.slope, t);
            for (int v = 0; v < tree_nodes; ++v) pi[v] += t * (degree[v] - 2.0);
            for (int q = 0; q < pairs.count; ++q) share[q] += t * share_slope[q];
          });
      if (best > result.length_m) result.length_m = best, result.theta = theta0;
    }
    return result;
  }

  for (const double theta : kThetas) {
    Penalties p = zero_penalties(l, open);
    std::vector<double> tree_share(l.slots());
    for (int c = 0; c < l.slots(); ++c) tree_share[c] = theta * l.line_m[c];
    Evaluation e;
    const double best = ascend(
        options.iterations, aim, kInf, options.deadline, result.steps,
        [&] {
          e = detail::evaluate_charges(l, tree_share, theta, p, open);
          return std::pair{theta * euclidean_m + e.value, squared_norm(e.slope)};
        },
        [&](double t) { step_penalties(p, e.slope, t); });
    if (best > result.length_m) result.length_m = best, result.theta = theta;
  }
  return result;
}

}  // namespace rumex::dtsp
