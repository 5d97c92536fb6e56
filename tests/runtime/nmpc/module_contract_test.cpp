// The contract an optimal-control module states about itself, as the runtime
// reads it: row kinds from the shared vocabulary, the pose where the runtime
// looks for it, a forward speed, the unused slots' values, every block
// described, slot and segment sizes. Checked on every module of the build, so a new model that breaks
// the contract fails here, not in a run.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include "rumex/modules/registry.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"
#include "rumex/nmpc/ocp_layout.hpp"
#include "../../support/edited_module.hpp"
#include "unicycle_accel_nlp.h"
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
    // An unused slot is the module's default, disabled (resolve_layout
    // checks every slot's default is that one).
    REQUIRE(layout.unused_obstacle.size() == 4);
    CHECK(layout.unused_obstacle[3] == 0.0);  // disabled
    REQUIRE(layout.unused_half_plane.size() == 4);
    CHECK(layout.unused_half_plane[3] == 0.0);
    for (int b = 0; b < nlp->n_p_blocks; ++b) {
      INFO("block p." << nlp->p_blocks[b].name);
      CHECK(nlp->p_blocks[b].description != nullptr);
    }
    for (int b = 0; b < nlp->n_x_blocks; ++b) {
      INFO("block x." << nlp->x_blocks[b].name);
      CHECK(nlp->x_blocks[b].description != nullptr);
    }
  }
}

TEST_CASE("a module whose pose is not the first three states is refused when it is loaded", "[nmpc][layout][errors]") {
  test::EditedModule moved(unicycle_nlp);
  moved.set("pose_heading_state", 3.0);
  CHECK_THROWS_WITH(nmpc::resolve_layout(moved.nlp()),
                    Catch::Contains("module unicycle") && Catch::Contains("pose_heading_state must be 2"));
  test::EditedModule unsaid(unicycle_nlp);
  unsaid.remove("pose_");
  CHECK_THROWS_WITH(nmpc::resolve_layout(unsaid.nlp()), Catch::Contains("pose_x_state must be 0"));
}

TEST_CASE("a module's speed must name an input or a state; one that names none has no speed",
          "[nmpc][layout][errors]") {
  test::EditedModule beyond(unicycle_nlp);
  beyond.set("speed_input", 2.0);  // the unicycle has inputs 0 and 1
  CHECK_THROWS_WITH(nmpc::resolve_layout(beyond.nlp()), Catch::Contains("speed_input 2 is no input (it has 2)"));
  test::EditedModule both(unicycle_nlp);
  both.set("speed_state", 0.0).set("acceleration_input", 0.0);
  CHECK_THROWS_WITH(nmpc::resolve_layout(both.nlp()), Catch::Contains("both speed_input and speed_state"));
  test::EditedModule unaccelerated(unicycle_accel_nlp);
  unaccelerated.remove("acceleration_input");
  CHECK_THROWS_WITH(nmpc::resolve_layout(unaccelerated.nlp()), Catch::Contains("come together"));
  test::EditedModule fractional(unicycle_nlp);
  fractional.set("speed_input", 0.5);
  CHECK_THROWS_WITH(nmpc::resolve_layout(fractional.nlp()), Catch::Contains("not a whole number"));

  test::EditedModule silent(unicycle_nlp);
  silent.remove("speed_input");
  const nmpc::OcpLayout layout = nmpc::resolve_layout(silent.nlp());
  CHECK(layout.speed_input == -1);
  CHECK(layout.speed_state == -1);
}

TEST_CASE("a module whose slots are not the runtime's four values is refused when it is loaded",
          "[nmpc][layout][errors]") {
  test::EditedModule wide(unicycle_nlp);
  wide.set("obstacle_slot_size", 5.0);
  CHECK_THROWS_WITH(nmpc::resolve_layout(wide.nlp()),
                    Catch::Contains("obstacle_slot_size is 5, this runtime writes 4"));
  test::EditedModule unsized(unicycle_nlp);
  unsized.remove("segment_size");
  CHECK_THROWS_WITH(nmpc::resolve_layout(unsized.nlp()), Catch::Contains("segment_size is missing"));
}

TEST_CASE("the controller writes the module's own unused value into every slot it leaves empty", "[nmpc][layout]") {
  nmpc::NmpcController controller(unicycle_nlp);
  const nmpc::OcpLayout& layout = controller.layout();
  controller.set_obstacles(std::vector<nmpc::Circle>{{2.0, 3.0, 0.5}});
  controller.set_half_planes({});
  const std::span<const double> p = controller.parameters();
  CHECK(p[layout.obstacles.offset + 0] == 2.0);  // the one given
  CHECK(p[layout.obstacles.offset + 3] == 1.0);
  for (int i = nmpc::kSlotSize; i < layout.obstacles.size; ++i)
    CHECK(p[layout.obstacles.offset + i] == unicycle_nlp.p_default[layout.obstacles.offset + i]);
  for (int i = 0; i < layout.half_planes.size; ++i)
    CHECK(p[layout.half_planes.offset + i] == unicycle_nlp.p_default[layout.half_planes.offset + i]);
}
