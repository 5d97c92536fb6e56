// Edge lengths that respect the fence and the obstacles: the plain Dubins
// length where that path is free, the detour's where it is blocked. The
// planners take one through PlanOptions::free_space.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>

#include "rumex/detour/detour.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"

namespace rumex::dtsp {

class FreeSpaceLengths {
 public:
  // The length of an edge no detour was found for (its goal pose walled in,
  // its start facing a wall, or the search limits spent), metres: far more
  // than any field's tour, so that a search avoids such an edge whenever any
  // other order or heading can, and a plan that still has one shows it.
  static constexpr double kNoWay_m = 1e6;

  // The detour limits planning uses by default: a coarser lattice (cells of
  // 0.7 rho, 16 headings), a heuristic weighted by 1.3 and fewer descent
  // sweeps than find_detour's defaults. A coupled search at 150 weeds and
  // K = 10 among 20 obstacles searches 14 000-19 000 detours, most to far
  // candidates with poor headings that no tour keeps: these limits take
  // 4-7 x less time, for a few percent on such edges and under 0.2 % on the
  // tours (benchmarks/RESULTS.md).
  static detour::SearchLimits planning_limits();

  // `limits` bound each detour search (rumex::detour::SearchLimits).
  explicit FreeSpaceLengths(freespace::FreeSpace space, detour::SearchLimits limits = planning_limits());

  // Metres from `from` to `to` with turning radius `turning_radius_m`: the
  // plain Dubins length, bit for bit, when its path is free; else the
  // detour's length; else kNoWay_m. A detour is searched for once per edge
  // and kept: keyed by the positions' bits, the headings to a nanoradian and
  // the radius, and shared with the same edge driven the other way (from
  // `to` turned round to `from` turned round: the same curve backwards), so
  // both directions cost the same. Safe from any number of threads; two
  // threads asking for the same new detour at once may both search, and
  // find the same.
  double length_m(const dubins::Pose& from, const dubins::Pose& to, double turning_radius_m) const;

  // The driven geometry of an edge: the plain path alone when it is free,
  // else the detour whose length length_m gives (searched again, not kept;
  // for an edge searched the other way, that chain driven backwards).
  detour::Detour chain(const dubins::Pose& from, const dubins::Pose& to, double turning_radius_m) const;

  // Detour searches run so far (blocked edges asked for the first time).
  std::size_t detours_searched() const { return searched_.load(std::memory_order_relaxed); }

  const freespace::FreeSpace& space() const { return space_; }

 private:
  struct Key {
    // from x, y bits, heading in nanoradians; the same for to; the radius's bits
    std::array<std::int64_t, 7> numbers;
    bool operator==(const Key& o) const;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  struct Oriented {
    dubins::Pose from, to;  // the direction the detour is searched in
    bool reversed = false;  // the asked edge driven the other way
    Key key;
  };
  static Oriented canonical(const dubins::Pose& from, const dubins::Pose& to, double rho);
  // Shards with a lock each, so that the two search threads rarely wait on each other.
  static constexpr std::size_t kShards = 64;
  static constexpr double kSearching = std::numeric_limits<double>::quiet_NaN();  // a search under way
  struct Shard {
    std::mutex lock;
    std::condition_variable found;  // a search of this shard finished
    std::unordered_map<Key, double, KeyHash> lengths_m;
  };

  freespace::FreeSpace space_;
  detour::SearchLimits limits_;
  mutable std::unique_ptr<std::array<Shard, kShards>> shards_;
  mutable std::atomic<std::size_t> searched_{0};
};

}  // namespace rumex::dtsp
