// The joints' 'stops' key (docs/spec.md): the simulator's law at the ends of a range, read
// onto every coordinate of the joint that has a range. Bad values are in tests/error/stops_*.
#include <gtest/gtest.h>

#include "compiler/mechanism/resolve.h"

namespace sinew {
namespace {

TEST(SpecStops, PlasticAndRestitutionReachTheRangedCoordinates) {
  const Mechanism bar = load_mechanism(SINEW_SOURCE_DIR "/tests/specs/bar_stop.yaml");
  ASSERT_EQ(bar.coords.size(), 1u);
  EXPECT_EQ(bar.coords[0].stop, Coordinate::Stop::Restitution);
  EXPECT_DOUBLE_EQ(bar.coords[0].restitution, 0.5);  // the parameter e
  // a folded --set changes it
  LoadOptions set;
  set.set["e"] = 0.25;
  EXPECT_DOUBLE_EQ(load_mechanism(SINEW_SOURCE_DIR "/tests/specs/bar_stop.yaml", set)
                       .coords[0].restitution, 0.25);

  // plastic on a floating joint: only the coordinates with a range get stops
  const Mechanism m = parse_mechanism(R"(model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating, range: {y: [0, 1]}, stops: plastic}
    mass: 1
  - name: b
    parent: a
    joint: {name: q1, range: [-1, 1]}
)", "stops.yaml");
  ASSERT_EQ(m.coords.size(), 4u);
  EXPECT_EQ(m.coords[0].stop, Coordinate::Stop::None);     // base_x
  EXPECT_EQ(m.coords[1].stop, Coordinate::Stop::Plastic);  // base_y
  EXPECT_EQ(m.coords[2].stop, Coordinate::Stop::None);     // base_theta
  EXPECT_EQ(m.coords[3].stop, Coordinate::Stop::None);     // q1: a range, no stops: the run ends
  EXPECT_TRUE(m.coords[3].has_range);
}

}  // namespace
}  // namespace sinew
