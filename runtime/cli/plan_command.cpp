#include "plan_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "rumex/dtsp/planner.hpp"
#include "rumex/io/atomic_file.hpp"
#include "rumex/io/field_csv.hpp"

namespace rumex::cli {
namespace {

struct PlanArguments {
  std::string field;
  std::string out_dir;
  std::string method = "coupled";
  dtsp::PlanOptions options;
  int refine = 80;
};

dtsp::Plan euclidean_plan(const std::vector<dtsp::Weed>& weeds) {
  const auto tour = dtsp::euclidean_tour(weeds);
  dtsp::Plan plan{tour.order, {}, tour.length_m};
  const std::size_t n = tour.order.size();
  for (std::size_t i = 0; i < n; ++i) {  // heading toward the next weed
    const auto& a = weeds[tour.order[i]];
    const auto& b = weeds[tour.order[(i + 1) % n]];
    plan.headings_rad.push_back(std::atan2(b.y_m - a.y_m, b.x_m - a.x_m));
  }
  return plan;
}

int run_plan(const PlanArguments& a, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<dtsp::Weed> weeds = io::read_field_csv(a.field);
  dtsp::Plan plan;
  if (a.method == "coupled") {
    plan = dtsp::plan_coupled(weeds, a.options);
    if (a.refine > 0) plan = dtsp::refine_headings(weeds, plan, a.refine, a.options.turning_radius_m);
  } else if (a.method == "decoupled") {
    plan = dtsp::plan_decoupled(weeds, a.options);
  } else {
    plan = euclidean_plan(weeds);
  }
  const double euclid = dtsp::euclidean_tour(weeds).length_m;
  const double bound = dtsp::held_karp_bound(weeds);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Everything is computed: only now touch the output folder.
  const std::filesystem::path dir(a.out_dir);
  std::filesystem::create_directories(dir);
  std::string tour_csv = "index,x,y,heading\n";
  for (std::size_t i = 0; i < plan.order.size(); ++i) {
    const auto& w = weeds[plan.order[i]];
    tour_csv += fmt::format("{},{:.17g},{:.17g},{:.17g}\n", plan.order[i], w.x_m, w.y_m, plan.headings_rad[i]);
  }
  nlohmann::ordered_json json{{"method", a.method},
                              {"length_m", plan.length_m},
                              {"euclidean_tour_m", euclid},
                              {"lower_bound_m", bound},
                              {"ratio_to_lower_bound", plan.length_m / bound},
                              {"seconds", seconds},
                              {"closed", true},
                              {"weeds", weeds.size()},
                              {"turning_radius_m", a.options.turning_radius_m},
                              {"headings", a.options.headings},
                              {"refine_headings", a.method == "coupled" ? a.refine : 0},
                              {"seed", a.options.seed}};
  io::write_file_atomically(dir / "tour.csv", tour_csv);
  io::write_file_atomically(dir / "plan.json", json.dump(2) + "\n");
  out << fmt::format("{} tour of {} weeds: {:.2f} m (Euclidean tour {:.2f} m, lower bound {:.2f} m, {:.3f} x bound), {:.2f} s\n",
                     a.method, weeds.size(), plan.length_m, euclid, bound, plan.length_m / bound, seconds);
  out << fmt::format("wrote {} and {}\n", (dir / "tour.csv").string(), (dir / "plan.json").string());
  return 0;
}

}  // namespace

std::function<int()> add_plan_command(CLI::App& app, std::ostream& out) {
  auto args = std::make_shared<PlanArguments>();
  CLI::App* plan = app.add_subcommand("plan", "Plan the tour through a field of weeds (closed Dubins tour)");
  plan->add_option("field", args->field, "CSV of weeds: header line naming x and y, metres")
      ->required()
      ->check(CLI::ExistingFile);
  plan->add_option("--out", args->out_dir, "Output folder for tour.csv and plan.json")->required();
  plan->add_option("--method", args->method, "coupled (the paper's), decoupled (Alternating Algorithm) or euclidean")
      ->check(CLI::IsMember({"coupled", "decoupled", "euclidean"}))
      ->capture_default_str();
  plan->add_option("--radius", args->options.turning_radius_m, "Minimum turning radius of the plan, metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  plan->add_option("--headings", args->options.headings, "Candidate headings per weed (K)")
      ->check(CLI::Range(1, 360))
      ->capture_default_str();
  plan->add_option("--seed", args->options.seed, "Seed of the coupled search")->capture_default_str();
  plan->add_option("--rounds", args->options.rounds, "Perturbation rounds of the coupled search")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  plan->add_option("--time-limit", args->options.time_limit_s, "Stop the coupled search's rounds after this, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  plan->add_option("--refine", args->refine, "Re-choose the coupled plan's headings from this many per weed (0: off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return [plan, args, &out]() { return plan->parsed() ? run_plan(*args, out) : -1; };
}

}  // namespace rumex::cli
