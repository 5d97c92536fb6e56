#include "rumex/mission/exploration.hpp"

#include <stdexcept>

namespace rumex::mission {
namespace {

bool same_cell(const Point& a, const Point& b) { return a.x_m == b.x_m && a.y_m == b.y_m; }

}  // namespace

Exploration::Exploration(LiveMission& mission, nmpc::NmpcController& controller, CoverageGrid grid, Camera camera,
                         ExplorationSettings settings)
    : mission_(mission), controller_(controller), grid_(std::move(grid)), camera_(camera),
      settings_(std::move(settings)) {
  if (!(settings_.budget_m >= 0.0)) throw std::invalid_argument("exploration: the budget must be >= 0 metres");
  if (settings_.max_failed_legs < 1) throw std::invalid_argument("exploration: max_failed_legs must be >= 1");
}

void Exploration::drop_leg() {
  if (leg_) past_detours_ += leg_->detours_found();
  leg_.reset();
}

void Exploration::next_leg(const dubins::Pose& robot) {
  drop_leg();
  for (;;) {
    if (explored_m_ >= settings_.budget_m || failed_in_a_row_ >= settings_.max_failed_legs) {
      exhausted_ = true;
      return;
    }
    if (start_leg(robot)) return;
    // No way there through free space (the robot stopped facing the fence
    // at its last weed, say): a failed leg, not driven, since the
    // controller would only be held at the fence's constraint.
    given_up_.push_back(target_);
    ++failed_in_a_row_;
  }
}

bool Exploration::start_leg(const dubins::Pose& robot) {
  // Room to turn round at the cell: a forward-only robot that arrives facing
  // the fence is held at the fence's constraint, unable to turn away.
  const double room_m = 2.0 * settings_.follower.turning_radius_m;
  const auto wanted = [&](const Point& p) {
    for (const Point& g : given_up_)
      if (same_cell(g, p)) return false;
    return !settings_.free_space ||
           settings_.free_space->space().clearance_m(freespace::Point{p.x_m, p.y_m}) >= room_m;
  };
  const std::optional<Point> target = grid_.nearest_unseen({robot.x_m, robot.y_m}, wanted);
  if (!target) {
    exhausted_ = true;
    return true;
  }
  target_ = *target;
  // Arrive facing on, the way the robot comes: what lies beyond is likely
  // unseen too.
  const dubins::Pose end{target_.x_m, target_.y_m, std::atan2(target_.y_m - robot.y_m, target_.x_m - robot.x_m)};
  const double rho = settings_.follower.turning_radius_m;
  if (settings_.free_space && settings_.free_space->length_m(robot, end, rho) >= dtsp::FreeSpaceLengths::kNoWay_m)
    return false;
  std::vector<dubins::Path> chain = drivable_leg(settings_.free_space.get(), robot, end, rho);
  const std::vector<bool> ends(chain.size(), false);  // looked at, not stopped on
  leg_ = std::make_unique<nmpc::TourFollower>(controller_, std::move(chain), settings_.follower, ends);
  ++legs_;
  return true;
}

nmpc::DriverOutput Exploration::update(std::span<const double> state, double t_s, bool trusted,
                                       double position_std_m) {
  const dubins::Pose robot{state[0], state[1], state[2]};
  if (trusted) grid_.see(robot, camera_);
  if (!mission_.done()) {  // weeds to drive to (found on a leg, too): the mission's
    drop_leg();
    last_position_.reset();
    exhausted_ = false;  // what is left to see is judged again once the tour is empty
    return mission_.update(state, t_s, trusted, position_std_m);
  }
  if (trusted) {
    const Point here{state[0], state[1]};
    if (leg_ && last_position_)
      explored_m_ += std::hypot(here.x_m - last_position_->x_m, here.y_m - last_position_->y_m);
    last_position_ = here;
    if (explored_m_ >= settings_.budget_m) {  // the budget ends a leg in progress too
      drop_leg();
      exhausted_ = true;
    } else if (!exhausted_ && !leg_) {
      next_leg(robot);
    } else if (leg_ && (leg_->done() || grid_.seen(target_))) {
      if (grid_.seen(target_)) {
        failed_in_a_row_ = 0;
      } else {  // driven to and still unseen (or not reached)
        given_up_.push_back(target_);
        ++failed_in_a_row_;
      }
      next_leg(robot);
    }
  }
  // Untrusted, a leg's follower brakes and stops its clocks itself.
  if (leg_) return leg_->update(state, t_s, trusted, position_std_m);
  nmpc::DriverOutput out;
  out.step = controller_.brake(state);
  out.phase = exhausted_ ? nmpc::Phase::kDone : nmpc::Phase::kDriving;
  out.event = trusted ? nmpc::Event::kNone : nmpc::Event::kSafeStop;
  return out;
}

}  // namespace rumex::mission
