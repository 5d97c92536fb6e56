#include "rumex/mission/live_mission.hpp"

#include <chrono>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace rumex::mission {
namespace {

constexpr int kNoLeg = -2;  // upcoming_id_: no leg after the stop driven to

double milliseconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Raises `flag` while it lives, and wakes whoever waits on it when lowered
// (also when the step throws: a search left waiting would hold the
// mission's destructor for ever).
class Raised {
 public:
  explicit Raised(std::atomic<bool>& flag) : flag_(flag) { flag_.store(true); }
  ~Raised() {
    flag_.store(false);
    flag_.notify_all();
  }
  Raised(const Raised&) = delete;
  Raised& operator=(const Raised&) = delete;

 private:
  std::atomic<bool>& flag_;
};

}  // namespace

const char* to_string(LiveEventKind kind) {
  switch (kind) {
    case LiveEventKind::kAdded: return "added";
    case LiveEventKind::kDropped: return "dropped";
    case LiveEventKind::kTreated: return "treated";
    case LiveEventKind::kMissed: return "missed";
    case LiveEventKind::kImproved: return "improved";
  }
  return "";
}

LiveMission::LiveMission(nmpc::NmpcController& controller, const std::vector<dtsp::Weed>& weeds, const dtsp::Plan& plan,
                         const dubins::Pose& robot, LiveMissionSettings settings)
    : controller_(controller), settings_(std::move(settings)), tour_(weeds, plan, settings_.tour) {
  // The follower's job ends on the last weed: a tour that must drive on to
  // an end pose is not one it can keep in step.
  if (settings_.tour.end) throw std::invalid_argument("live mission: the tour ends on its last weed (no end pose)");
  if (settings_.improve_fine_headings < 0)
    throw std::invalid_argument("live mission: improve_fine_headings must be >= 0 (0: the search's own headings)");
  if (settings_.improve_every < 1)
    throw std::invalid_argument("live mission: improve_every must be >= 1 (1: a search at every arrival)");
  settings_.follower.turning_radius_m = settings_.tour.turning_radius_m;
  settings_.follower.tour_may_go_on = true;  // its follower sees a leg at a time
  if (tour_.empty())
    idle_ = true;
  else
    restart(robot);
}

std::vector<dubins::Path> drivable_leg(const dtsp::FreeSpaceLengths* free_space, const dubins::Pose& from,
                                       const dubins::Pose& to, double turning_radius_m) {
  if (free_space) {
    detour::Detour around = free_space->chain(from, to, turning_radius_m);
    if (around.found()) return std::move(around.paths);
  }
  return {dubins::shortest_path(from, to, turning_radius_m)};
}

std::vector<dubins::Path> LiveMission::leg(const dubins::Pose& from, const dubins::Pose& to) const {
  return drivable_leg(settings_.tour.free_space.get(), from, to, settings_.tour.turning_radius_m);
}

void LiveMission::restart(const dubins::Pose& robot) {
  const dtsp::LiveStop& front = tour_.stops().front();
  std::vector<dubins::Path> first = leg(robot, front.pose());
  std::vector<bool> ends(first.size(), false);
  ends.back() = true;
  weed_of_segment_.assign(first.size(), -1);
  weed_of_segment_.back() = front.id;
  if (follower_) past_detours_ += follower_->detours_found();
  follower_ = std::make_unique<nmpc::TourFollower>(controller_, std::move(first), settings_.follower, std::move(ends));
  target_last_ = static_cast<int>(weed_of_segment_.size()) - 1;
  visits_booked_ = 0;
  arrived_on_ = -1;
  front_dropped_ = false;  // the new follower starts from the robot's pose already
  upcoming_id_ = kNoLeg;
  idle_ = false;
  refresh_upcoming();
}

void LiveMission::refresh_upcoming() {
  const auto& stops = tour_.stops();
  const int id = stops.size() >= 2 ? stops[1].id : kNoLeg;
  if (id == upcoming_id_ && (id == kNoLeg || stops[1].heading_rad == upcoming_heading_)) return;
  replace_upcoming(id == kNoLeg ? std::vector<dubins::Path>{} : leg(stops[0].pose(), stops[1].pose()), id);
  upcoming_id_ = id;
  upcoming_heading_ = id == kNoLeg ? 0.0 : stops[1].heading_rad;
}

void LiveMission::replace_upcoming(std::vector<dubins::Path> next, int weed_id) {
  std::vector<bool> ends(next.size(), false);  // via points, but the last: it ends on the weed
  if (!ends.empty()) ends.back() = true;
  weed_of_segment_.resize(static_cast<std::size_t>(target_last_) + 1);
  weed_of_segment_.insert(weed_of_segment_.end(), next.size(), -1);
  if (!next.empty()) weed_of_segment_.back() = weed_id;
  follower_->replace_after(target_last_, std::move(next), std::move(ends));
}

void LiveMission::follow_up() {
  const std::vector<nmpc::WeedVisit>& finished = follower_->visits();
  for (; visits_booked_ < finished.size(); ++visits_booked_) {
    const nmpc::WeedVisit& v = finished[visits_booked_];
    const int id = weed_of_segment_[v.segment];
    const double before = tour_.length_m();
    if (tour_.contains(id)) tour_.weed_done(id);
    visits_.push_back(v);
    visit_ids_.push_back(id);
    visit_poses_.push_back(follower_->visited_weed(visits_booked_));
    log_.push_back({v.treated_at_s, v.missed ? LiveEventKind::kMissed : LiveEventKind::kTreated, id, 0.0, before,
                    tour_.length_m()});
  }
  if (follower_->done()) {
    idle_ = true;  // a weed added later starts a follower from where the robot then is
    return;
  }
  if (follower_->segment() > target_last_) {  // on the leg to the stop after: it is the one driven to now
    target_last_ = follower_->segments() - 1;
    upcoming_id_ = kNoLeg;
    refresh_upcoming();
  }
}

nmpc::DriverOutput LiveMission::update(std::span<const double> state, double t_s, bool trusted,
                                       double position_std_m) {
  const dubins::Pose robot{state[0], state[1], state[2]};
  if (idle_ && !tour_.empty()) restart(robot);
  if (front_dropped_ && !idle_) {
    // The leg under the controller leads nowhere now: the follower leaves
    // it for a leg from where the robot is to the next stop.
    front_dropped_ = false;
    replace_upcoming(leg(robot, tour_.stops().front().pose()), tour_.stops().front().id);
    follower_->skip_to(target_last_ + 1);
    target_last_ = follower_->segments() - 1;
    upcoming_id_ = kNoLeg;
    refresh_upcoming();
  }
  if (idle_) {
    nmpc::DriverOutput out;
    out.step = controller_.brake(state);
    out.phase = nmpc::Phase::kDone;
    return out;
  }
  std::optional<Raised> solving;  // raised only where a paused search waits on it
  if (settings_.improve && settings_.pause_improvement_while_solving) solving.emplace(*solving_);
  nmpc::DriverOutput out = follower_->update(state, t_s, trusted, position_std_m);
  solving.reset();
  if (settings_.improve && out.phase == nmpc::Phase::kDwelling && follower_->segment() == target_last_ &&
      arrived_on_ != target_last_) {
    arrived_on_ = target_last_;
    on_arrival(t_s);
  }
  follow_up();
  return out;
}

void LiveMission::on_arrival(double t_s) {
  if (improvement_.valid() &&
      (settings_.wait_for_improvement ||
       improvement_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)) {
    Improvement found;
    try {
      found = improvement_.get();
    } catch (const std::exception&) {
      found.stops.clear();  // a search that failed improves nothing; the drive goes on
    }
    const auto& stops = tour_.stops();
    if (!found.stops.empty() && !stops.empty() && found.stops.front().id == stops.front().id &&
        found.stops.front().heading_rad == stops.front().heading_rad) {
      // Weeds found or found absent while it ran are put in or left out:
      // on the way through a field a third unmapped, a weed turns up on
      // most legs, and a plan taken only if none had would seldom be taken.
      const double before = tour_.length_m();
      if (tour_.adopt_rebased(found.stops)) {
        refresh_upcoming();
        log_.push_back({t_s, LiveEventKind::kImproved, tour_.stops().front().id, 1e3 * found.seconds, before,
                        tour_.length_m()});
      }
    }
  }
  // The next search: the rest after the stop that comes next, which is
  // fixed once the robot leaves this weed.
  const auto& stops = tour_.stops();
  const bool due = arrivals_++ % settings_.improve_every == 0;
  if (!due || improvement_.valid() || stops.size() < 4) return;
  std::vector<dtsp::LiveStop> rest(stops.begin() + 1, stops.end());
  dtsp::PlanOptions options = *settings_.improve;
  options.threads = 1;
  options.turning_radius_m = settings_.tour.turning_radius_m;
  options.headings = settings_.tour.headings;
  options.free_space = settings_.tour.free_space;
  options.open = dtsp::OpenEnds{rest.front().pose(), std::nullopt};
  options.euclidean_order.clear();  // of other weeds
  options.start_order.resize(rest.size() - 1);
  std::iota(options.start_order.begin(), options.start_order.end(), 0);  // the tour's order, as it stands
  options.progress = nullptr;       // not from another thread
  if (settings_.pause_improvement_while_solving)
    options.pause_point = [solving = solving_] { solving->wait(true); };
  ++searches_started_;
  improvement_ = std::async(std::launch::async, [rest = std::move(rest), options,
                                                  fine = settings_.improve_fine_headings] {
    const auto t0 = std::chrono::steady_clock::now();
    const dtsp::OneCoreScope one_core;  // the refinement too: the controller has the other core
    std::vector<dtsp::Weed> weeds;
    for (std::size_t i = 1; i < rest.size(); ++i) weeds.push_back(rest[i].weed);
    dtsp::Plan plan = dtsp::plan_coupled(weeds, options);
    if (fine > 0) {
      const double limit_s = std::min(options.time_limit_s, 1e7);  // a duration in nanoseconds must not overflow
      const auto deadline =
          t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(limit_s));
      plan = dtsp::refine_headings(weeds, plan, fine, options.turning_radius_m, options.open, options.free_space.get(),
                                   deadline, options.pause_point);
    }
    Improvement found{{rest.front()}, 0.0};
    for (std::size_t i = 0; i < plan.order.size(); ++i) {
      dtsp::LiveStop stop = rest[static_cast<std::size_t>(plan.order[i]) + 1];
      stop.heading_rad = plan.headings_rad[i];
      found.stops.push_back(stop);
    }
    found.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return found;
  });
}

bool LiveMission::done() const { return idle_ && tour_.empty(); }

bool LiveMission::search_under_way() const {
  return improvement_.valid() && improvement_.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
}

int LiveMission::detours_found() const { return past_detours_ + (follower_ ? follower_->detours_found() : 0); }

int LiveMission::add_weed(const dtsp::Weed& weed, double t_s) {
  const double before = tour_.length_m();
  const auto t0 = std::chrono::steady_clock::now();
  const int id = tour_.add_weed(weed);
  if (!idle_ && !front_dropped_) refresh_upcoming();
  const double latency_ms = milliseconds_since(t0);  // the insertion and the follower's next leg, as the loop pays them
  log_.push_back({t_s, LiveEventKind::kAdded, id, latency_ms, before, tour_.length_m()});
  return id;
}

void LiveMission::remove_weed(int id, double t_s) {
  const double before = tour_.length_m();
  const bool driven_to = !idle_ && tour_.contains(id) && tour_.stops().front().id == id;
  const auto t0 = std::chrono::steady_clock::now();
  tour_.remove_weed(id);
  if (driven_to && tour_.empty())
    idle_ = true;  // nothing left: brake where it is
  else if (driven_to)
    front_dropped_ = true;  // the next update leaves the leg, from the robot's pose
  else if (!idle_ && !front_dropped_)
    refresh_upcoming();
  const double latency_ms = milliseconds_since(t0);
  log_.push_back({t_s, LiveEventKind::kDropped, id, latency_ms, before, tour_.length_m()});
}

}  // namespace rumex::mission
