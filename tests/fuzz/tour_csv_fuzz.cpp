// Fuzzes the tour.csv reader of `rumex simulate` (rumex::io::read_tour_csv)
// against a fixed field of four weeds: any bytes as the tour file. An
// accepted tour visits weeds of the field, each once, at their positions.
#include <cmath>
#include <set>

#include "fuzz_support.hpp"
#include "rumex/io/outputs.hpp"

namespace {

rumex::mission::Field square_field() {
  rumex::mission::Field field;
  field.weeds = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}};
  return field;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rumex::mission::Field field = square_field();
  const rumex::fuzz::TempFolder folder;
  const auto path = folder.write("tour.csv", {reinterpret_cast<const char*>(data), size});
  rumex::fuzz::expect_documented_errors(
      [&] {
        const rumex::io::TourStops tour = rumex::io::read_tour_csv(path, field);
        if (tour.order.size() != tour.stops.size()) rumex::fuzz::finding("as many stops as weeds, not so");
        if (tour.order.size() < 2) rumex::fuzz::finding("a tour of fewer than 2 weeds accepted");
        std::set<int> seen;
        for (std::size_t k = 0; k < tour.order.size(); ++k) {
          const int i = tour.order[k];
          if (i < 0 || i >= static_cast<int>(field.weeds.size())) rumex::fuzz::finding("an index outside the field");
          if (!seen.insert(i).second) rumex::fuzz::finding("a weed visited twice accepted");
          if (std::hypot(tour.stops[k].x_m - field.weeds[i].x_m, tour.stops[k].y_m - field.weeds[i].y_m) > 1e-6)
            rumex::fuzz::finding("a stop away from its weed accepted");
        }
      },
      [&](const std::string& message) { return message.find(path.string()) != std::string::npos; });
  return 0;
}
