#include "fault_option.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rumex::cli {
namespace {

constexpr sim::FaultKind kKinds[] = {sim::FaultKind::kDropout,         sim::FaultKind::kNonFinite,
                                     sim::FaultKind::kMeasurementJump, sim::FaultKind::kPoseJump,
                                     sim::FaultKind::kSolverFailure,   sim::FaultKind::kSolverOverrun,
                                     sim::FaultKind::kSlowSolver};

std::string quoted(const std::string& text) { return "'" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "'"; }

// A field of the option: empty keeps `fallback`; else a number in [lo, hi].
double number(const std::string& field, const char* what, double lo, double hi, double fallback) {
  if (field.empty()) return fallback;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size() || !std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream message;
    message << "--fault: " << what << " must be a number within [" << lo << ", " << hi << "], got " << quoted(field);
    throw std::invalid_argument(message.str());
  }
  return value;
}

}  // namespace

sim::Fault parse_fault(const std::string& text) {
  std::vector<std::string> fields;
  std::stringstream in(text);
  for (std::string field; std::getline(in, field, ':');) fields.push_back(field);
  if (fields.size() < 2 || fields.size() > 4)
    throw std::invalid_argument("--fault: KIND:FROM_S[:DURATION_S[:JUMP_M]], got " + quoted(text));
  sim::Fault fault;
  bool known = false;
  std::string names;
  for (const sim::FaultKind kind : kKinds) {
    names += std::string(names.empty() ? "" : ", ") + sim::to_string(kind);
    if (fields[0] == sim::to_string(kind)) fault.kind = kind, known = true;
  }
  if (!known) throw std::invalid_argument("--fault: unknown kind " + quoted(fields[0]) + " (one of " + names + ")");
  fault.from_s = number(fields[1], "FROM_S", 0.0, 1e6, 0.0);
  fault.duration_s = number(fields.size() > 2 ? fields[2] : "", "DURATION_S", 0.0, 3600.0, fault.duration_s);
  const std::string size = fields.size() > 3 ? fields[3] : "";
  if (fault.kind == sim::FaultKind::kSlowSolver) {
    const double iterations = number(size, "ITERATIONS", 1.0, 1000.0, fault.iterations);
    if (iterations != std::floor(iterations))
      throw std::invalid_argument("--fault: ITERATIONS must be a whole number, got " + quoted(size));
    fault.iterations = static_cast<int>(iterations);
  } else {
    fault.jump_m = number(size, "JUMP_M", 0.0, 100.0, fault.jump_m);
  }
  return fault;
}

}  // namespace rumex::cli
