// The run's pictures, as SVG text:
//   map:        the paper's Figure 1 for our run: weeds (green stars), the
//               planned Dubins tour (red, arrows along it), the closed-loop
//               trajectory (blue), obstacles and geofence, metres on the axes;
//   planners:   coupled and decoupled tours side by side, lengths in the titles;
//   timeseries: the ground speed, each input of the model under its name
//               and unit with its bounds (all from the module), s-bar, and
//               the solve time per step.
#pragma once

#include <string>

#include "rumex/mission/drive.hpp"
#include "rumex/mission/metrics.hpp"
#include "rumex/mission/plan.hpp"

namespace rumex::report {

std::string map_figure(const mission::Field& field, const mission::PlannedTour& planned, const mission::Drive* drive,
                       const std::string& title);

std::string planners_figure(const mission::Field& field, const mission::PlannedTour& coupled,
                            const mission::PlannedTour& decoupled);

std::string timeseries_figure(const sim::SimulationResult& run, const mission::InputLimits& limits);

}  // namespace rumex::report
