// The files a plan or a run writes, as text (write them with
// write_file_atomically), and the reader of a tour written earlier.
#pragma once

#include <filesystem>
#include <string>

#include "rumex/geo/local_frame.hpp"
#include "rumex/mission/drive.hpp"
#include "rumex/mission/plan.hpp"
#include "rumex_nlp.h"

namespace rumex::io {

// A local point in longitude and latitude as rumex's GeoJSON files hold it:
// rounded to 1e-8 degrees, about a millimetre (enough, and files stay
// readable).
geo::LonLat lon_lat_for_files(const geo::LocalFrame& frame, double x_m, double y_m);

// index,x,y,heading: the visited weeds in order (index: the weed's row in the
// input, 0-based; heading in radians, counter-clockwise from x).
std::string tour_csv(const mission::Tour& tour, const mission::Field& field);

// The stops of a tour.csv, for `rumex simulate`. Throws InputError naming the
// line for a bad row, and for an index outside the field or given twice.
struct TourStops {
  std::vector<int> order;
  std::vector<dubins::Pose> stops;
};
TourStops read_tour_csv(const std::filesystem::path& path, const mission::Field& field);

// segment,s_m,x,y,heading: the path sampled every step_m.
std::string path_csv(const std::vector<dubins::Path>& segments, double step_m = 0.05);

// One row per sample of the closed loop.
// Columns named by the module's states and inputs where it names them (NULL:
// x, y, heading, state3, ..., input0, ...).
std::string log_csv(const sim::SimulationResult& run, const rumex_nlp* model = nullptr);

// GeoJSON in lon/lat: the weeds in visiting order (sequence, heading) and the
// planned path as a LineString sampled every step_m.
std::string plan_geojson(const mission::Tour& tour, const geo::LocalFrame& frame, double step_m = 0.25);

// GeoJSON in lon/lat: the driven trajectory as a LineString.
std::string trajectory_geojson(const sim::SimulationResult& run, const geo::LocalFrame& frame);

}  // namespace rumex::io
