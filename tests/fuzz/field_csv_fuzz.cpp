// Fuzzes the CSV field reader (rumex::io::read_field_csv): any bytes as a
// field file. A field it accepts must hold what its contract promises; a
// field it refuses must be refused with an InputError naming the file.
#include <cmath>
#include <set>
#include <utility>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const rumex::fuzz::TempFolder folder;
  const auto path = folder.write("field.csv", {reinterpret_cast<const char*>(data), size});
  rumex::fuzz::expect_documented_errors(
      [&] {
        const auto weeds = rumex::io::read_field_csv(path);
        if (weeds.size() < 2) rumex::fuzz::finding("a field of fewer than 2 weeds accepted");
        std::set<std::pair<double, double>> seen;
        for (const auto& w : weeds) {
          if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m)) rumex::fuzz::finding("a non-finite weed accepted");
          if (!seen.emplace(w.x_m, w.y_m).second) rumex::fuzz::finding("a duplicate weed accepted");
        }
      },
      [&](const std::string& message) { return message.find(path.string()) != std::string::npos; });
  return 0;
}
