// resolve, linear motors: actuators between a point of one body and a point of another
// (the linear-motor leg of Chevallereau et al. 2021). Their lengths and lever arms are
// derived in compiler/model/derive_motors.cpp.
#include "compiler/mechanism/resolver.h"

namespace sinew::detail {
namespace {

const std::vector<std::string> kMotorKeys = {"name", "from", "to"};

const char* kMotorEndHint =
    "write {point: <name>}, {body: <name>, at: [x, y]} or {body: <name>, at: [x, y], polar: "
    "[distance, angle]}";

}  // namespace

void Resolver::read_motors() {
  read_list("motors", "motor", kMotorKeys, [this](const MapReader& map, const std::string& name) {
    const std::string& element = map.element();
    Motor mo;
    mo.name = name;
    mo.loc = map.loc();
    mo.from = read_point_ref(
        map.required("from", std::string("add 'from:', the attachment on one body: ") +
                                 kMotorEndHint),
        element, "motor end");
    const YAML::Node to =
        map.required("to", std::string("add 'to:', the attachment on the other body: ") +
                               kMotorEndHint);
    mo.to = read_point_ref(to, element, "motor end");
    if (mo.from.body == mo.to.body)
      throw UserError(loc(to), element,
                      "both ends of the motor are on body '" + m_.bodies[mo.from.body].name + "'",
                      "a motor between two points of one body keeps a constant length; attach "
                      "'to' on a body across the joint(s) it should drive");
    // at least one moving joint between the two bodies, else the length is constant too
    std::vector<int> up_a = ancestors(mo.from.body), up_b = ancestors(mo.to.body);
    while (!up_a.empty() && !up_b.empty() && up_a.back() == up_b.back()) {
      up_a.pop_back();
      up_b.pop_back();
    }
    up_a.insert(up_a.end(), up_b.begin(), up_b.end());
    bool moves = false;
    for (int body : up_a) moves = moves || m_.bodies[body].joint.type != JointType::Fixed;
    if (!moves)
      throw UserError(loc(to), element,
                      "motor between rigidly connected bodies '" +
                          m_.bodies[mo.from.body].name + "' and '" + m_.bodies[mo.to.body].name +
                          "'",
                      "only fixed joints lie between them, so its length never changes");
    m_.motors.push_back(mo);
  });
}

}  // namespace sinew::detail
