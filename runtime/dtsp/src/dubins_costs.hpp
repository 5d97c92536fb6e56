// Dubins lengths between (weed, heading) nodes of different weeds: the
// generalized-TSP costs of the coupled planner, computed on two threads.
//
// Up to kFullMatrixNodes nodes there is room for every length ((n K)^2
// doubles, 200 MB at the limit), but only the lengths from each weed to its
// candidate weeds are computed up front; any other is computed when first
// asked for and kept (computing all of them took 7 s at 400 weeds, K = 10,
// most never read). Beyond, only the candidate lengths are stored (n m K^2
// doubles: 2000 weeds, m = 12, K = 10 is 19 MB) and any other pair of
// weeds gets its K^2 slots when first read, filled as read: the local search
// joins a weed to a candidate's tour neighbours too, and computing those each
// time was most of the first local search at 10 000 weeds (9 s).
//
// Lookups are safe from several threads: a length computed by two threads at
// once is stored twice, with the same value.
//
// With free space, a blocked edge costs its detour (FreeSpaceLengths, which
// keeps them). The candidate edges' detours are searched up front with the
// rest of their lengths, on both cores: searched only when read, 74 % of them
// were read anyway (150 weeds, 20 obstacles, K = 10), most by the first
// local search, which runs on one thread. Any other blocked edge's detour is
// searched when first asked for.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "field_checks.hpp"
#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp::detail {

class DubinsCosts {
 public:
  static constexpr long kFullMatrixNodes = 5000;

  // `weeds` and `near` must outlive the costs. With `open`, the last weed is
  // the path's anchor: edges out of it start at open->start (whatever its
  // heading index), edges into it end at open->end, or cost nothing.
  // `free_space` (may be null; must outlive the costs): blocked edges cost their detours.
  // `pause` (may be empty) is called on the calling thread between weeds'
  // lengths and between blocks of 512 kB of the matrix's first fill, where a caller
  // that shares the machine may hold the set-up (PlanOptions::pause_point).
  DubinsCosts(const std::vector<Weed>& weeds, int headings, double turning_radius_m,
              const std::vector<std::vector<int>>& near, const std::optional<OpenEnds>& open = std::nullopt,
              const FreeSpaceLengths* free_space = nullptr, const std::function<void()>& pause = {});

  int headings() const { return k_; }
  // No path from weed a to weed b, whatever the headings, is shorter than
  // this (the straight line): moves skip lengths that cannot pay off, most
  // of which are not stored beyond kFullMatrixNodes.
  double at_least(int a, int b) const {
    if (b == anchor_) return open_->end ? distance(weeds_[a], {open_->end->x_m, open_->end->y_m}) : 0.0;
    return distance(weeds_[a], weeds_[b]);
  }
  double heading_rad(int h) const;
  bool stores_all() const { return !full_.empty(); }
  const FreeSpaceLengths* free_space() const { return free_space_; }
  // From weed a with heading index ha to weed b with heading index hb.
  double operator()(int a, int ha, int b, int hb) const {
    if (full_.empty()) return sparse(a, ha, b, hb);
    std::atomic<double>& slot = full_[(static_cast<std::size_t>(a) * k_ + ha) * nodes_ + b * k_ + hb];
    double length = slot.load(std::memory_order_relaxed);
    if (length < 0.0) {  // not computed yet
      length = a == b ? 0.0 : compute(a, ha, b, hb);
      slot.store(length, std::memory_order_relaxed);
    }
    return length;
  }

 private:
  double sparse(int a, int ha, int b, int hb) const;
  std::atomic<double>* extra_slots(int a, int b) const;
  double compute(int a, int ha, int b, int hb) const;
  std::pair<dubins::Pose, std::optional<dubins::Pose>> poses(int a, int ha, int b, int hb) const;

  const std::vector<Weed>& weeds_;
  const std::vector<std::vector<int>>& near_;
  std::optional<OpenEnds> open_;
  const FreeSpaceLengths* free_space_ = nullptr;
  int anchor_ = -1;
  double rho_;
  int k_;
  int nodes_;
  mutable std::vector<std::atomic<double>> full_;  // [(n K)^2], -1 until computed; or empty
  std::vector<double> candidates_;  // [n][m][K][K] when full_ is empty
  int m_ = 0;
  // When full_ is empty: per weed a, the other weeds b read so far with
  // their K^2 slots (-1 until computed), under a lock per weed, for the b
  // within keep_within_m_[a] (kKeptReach times a's farthest candidate) and
  // up to kMostExtraPairsPerWeed of them; lengths to any other weed are
  // computed each time. The kicks join weeds anywhere in the field, each
  // pair once or twice: keeping all of those took the clustered 2000-weed
  // field from 66 to 443 MiB at a 20 s limit for the same plan (3691.7 m)
  // and made the list scans grow with the kicks.
  static constexpr double kKeptReach = 3.0;
  static constexpr std::size_t kMostExtraPairsPerWeed = 64;
  std::vector<double> keep_within_m_;
  struct ExtraPairs {
    std::mutex lock;
    std::vector<std::pair<int, std::unique_ptr<std::atomic<double>[]>>> to;
  };
  mutable std::vector<ExtraPairs> extra_;
};

}  // namespace rumex::dtsp::detail
