// The contract an optimal-control module states about itself, as the runtime
// reads it: row kinds from the shared vocabulary, the pose where the runtime
// looks for it, a forward speed, the unused slots' values, every block
// described. Checked on every module of the build, so a new model that breaks
// the contract fails here, not in a run.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include "rumex/modules/registry.hpp"
#include "rumex/nmpc/ocp_layout.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

std::vector<const rumex_nlp*> optimal_control_modules() {
  std::vector<const rumex_nlp*> found;
  for (const modules::Module& m : modules::all())
    if (m.nlp->ode) found.push_back(m.nlp);
  return found;
}

}  // namespace

TEST_CASE("every optimal-control module keeps the contract the runtime reads", "[nmpc][layout]") {
  const std::set<std::string> vocabulary{RUMEX_ROW_DYNAMICS,           RUMEX_ROW_TURNING_RADIUS, RUMEX_ROW_INPUT_RATE,
                                         RUMEX_ROW_OBSTACLE_CLEARANCE, RUMEX_ROW_FENCE,          RUMEX_ROW_TERMINAL_BAND,
                                         RUMEX_ROW_STOP};
  const std::vector<const rumex_nlp*> ocps = optimal_control_modules();
  REQUIRE(ocps.size() >= 3);  // unicycle, unicycle_accel, bicycle
  for (const rumex_nlp* nlp : ocps) {
    INFO("module " << nlp->name);
    const nmpc::OcpLayout layout = nmpc::resolve_layout(*nlp);
    REQUIRE(nlp->g_kinds != nullptr);
    for (int j = 0; j < nlp->m; ++j) {
      INFO("row " << j << " kind \"" << nlp->g_kinds[j] << "\"");
      CHECK(vocabulary.count(nlp->g_kinds[j]) == 1);
    }
    CHECK((layout.speed_input >= 0 || layout.speed_state >= 0));
    // The runtime fills an unused slot with the module's own defaults.
    REQUIRE(layout.unused_obstacle.size() == 4);
    for (int j = 0; j < layout.obstacle_slots; ++j)
      for (int i = 0; i < 4; ++i) CHECK(nlp->p_default[layout.obstacles.offset + 4 * j + i] == layout.unused_obstacle[i]);
    CHECK(layout.unused_obstacle[3] == 0.0);  // disabled
    for (int b = 0; b < nlp->n_p_blocks; ++b) {
      const std::string name = nlp->p_blocks[b].name;
      const bool common = name == "x0" || name == "u_prev" || name == "segment" || name == "obstacles" ||
                          name == "half_planes" || name == "robot_radius" || name.starts_with("terminal_");
      INFO("block p." << name);
      if (common) CHECK(nlp->p_blocks[b].description != nullptr);
    }
  }
}

TEST_CASE("a module whose pose is not the first three states is refused when it is loaded", "[nmpc][layout][errors]") {
  std::vector<rumex_nlp_constant> constants(unicycle_nlp.constants, unicycle_nlp.constants + unicycle_nlp.n_constants);
  for (rumex_nlp_constant& c : constants)
    if (std::string(c.name) == "pose_heading_state") c.value = 3.0;
  rumex_nlp moved = unicycle_nlp;
  moved.constants = constants.data();
  CHECK_THROWS_WITH(nmpc::resolve_layout(moved),
                    Catch::Contains("module unicycle") && Catch::Contains("pose_heading_state must be 2"));

  std::vector<rumex_nlp_constant> unsaid;
  for (const rumex_nlp_constant& c : constants)
    if (!std::string(c.name).starts_with("pose_")) unsaid.push_back(c);
  moved.constants = unsaid.data();
  moved.n_constants = static_cast<int>(unsaid.size());
  CHECK_THROWS_WITH(nmpc::resolve_layout(moved), Catch::Contains("pose_x_state must be 0"));
}

TEST_CASE("a module whose speed names no input is refused; one that names none has no speed", "[nmpc][layout][errors]") {
  std::vector<rumex_nlp_constant> constants(unicycle_nlp.constants, unicycle_nlp.constants + unicycle_nlp.n_constants);
  rumex_nlp changed = unicycle_nlp;
  changed.constants = constants.data();
  for (rumex_nlp_constant& c : constants)
    if (std::string(c.name) == "speed_input") c.value = 2.0;  // the unicycle has inputs 0 and 1
  CHECK_THROWS_WITH(nmpc::resolve_layout(changed), Catch::Contains("speed_input"));
  for (rumex_nlp_constant& c : constants)
    if (std::string(c.name) == "speed_input") c.name = "not_a_speed";
  const nmpc::OcpLayout layout = nmpc::resolve_layout(changed);
  CHECK(layout.speed_input == -1);
  CHECK(layout.speed_state == -1);
}
