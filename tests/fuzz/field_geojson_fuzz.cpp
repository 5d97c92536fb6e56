// Fuzzes the GeoJSON field reader (rumex::io::read_field_geojson): any bytes
// as a .geojson file. What it accepts must be finite metres in a local frame;
// what it refuses must be an InputError naming the file.
#include <cmath>

#include "fuzz_support.hpp"
#include "rumex/io/field_file.hpp"

namespace {

void require_finite(double value, const char* what) {
  if (!std::isfinite(value)) rumex::fuzz::finding(std::string("a non-finite ") + what + " accepted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const rumex::fuzz::TempFolder folder;
  const auto path = folder.write("field.geojson", {reinterpret_cast<const char*>(data), size});
  rumex::fuzz::expect_documented_errors(
      [&] {
        const rumex::io::LoadedField loaded = rumex::io::read_field_geojson(path);
        if (!loaded.frame) rumex::fuzz::finding("a GeoJSON field without its local frame");
        for (const auto& w : loaded.field.weeds) require_finite(w.x_m, "weed x"), require_finite(w.y_m, "weed y");
        for (const auto& p : loaded.field.boundary) require_finite(p.x_m, "corner x"), require_finite(p.y_m, "corner y");
        for (const auto& o : loaded.field.obstacles) {
          require_finite(o.center.x_m, "obstacle x");
          require_finite(o.center.y_m, "obstacle y");
          require_finite(o.radius_m, "obstacle radius");
        }
      },
      [&](const std::string& message) { return message.find(path.string()) != std::string::npos; });
  return 0;
}
