// log.csv names its columns by the module's states and inputs.
#include <catch2/catch.hpp>

#include <string>

#include "rumex/io/outputs.hpp"
#include "unicycle_accel_nlp.h"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

std::string header_of(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

sim::SimulationResult one_sample(std::size_t nx) {
  sim::SimulationResult run;
  sim::LogRow row;
  row.state.assign(nx, 0.0);
  row.input = {0.1, 0.2};
  run.log.push_back(row);
  return run;
}

}  // namespace

TEST_CASE("log.csv takes its column names from the module", "[io][log]") {
  SECTION("the acceleration model: five states, its inputs are accelerations") {
    const std::string csv = io::log_csv(one_sample(5), &unicycle_accel_nlp);
    CHECK(header_of(csv).rfind("t_s,x,y,heading,v,omega,a,alpha,s,segment,", 0) == 0);
  }
  SECTION("the unicycle, by its own names") {
    CHECK(header_of(io::log_csv(one_sample(3), &unicycle_nlp)).rfind("t_s,x,y,heading,v,omega,s,", 0) == 0);
  }
  SECTION("no module: the pose, then numbers") {
    CHECK(header_of(io::log_csv(one_sample(5))).rfind("t_s,x,y,heading,state3,state4,input0,input1,s,", 0) == 0);
  }
}
