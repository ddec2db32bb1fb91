// resolve, closures and contacts: loops that close the body tree (a point of one body held
// on a point of another) and the points that can touch the ground.
#include "compiler/mechanism/resolver.h"

namespace sinew::detail {
namespace {

const std::vector<std::string> kLoopKeys = {"name", "a", "b", "orientation", "angle_offset"};
const std::vector<std::string> kContactKeys = {"name", "point", "body", "at"};

const char* kLoopEndHint = "write {point: <name>} or {body: <name>, at: [x, y]}";

}  // namespace

void Resolver::read_loops() {
  read_list("loops", "loop", kLoopKeys, [this](const MapReader& map, const std::string& name) {
    const std::string& element = map.element();
    Loop l;
    l.name = name;
    l.loc = map.loc();
    l.a = read_point_ref(map.required("a", std::string("add 'a:', one end: ") + kLoopEndHint),
                         element, "loop end");
    const YAML::Node b = map.required("b", std::string("add 'b:', the other end: ") + kLoopEndHint);
    l.b = read_point_ref(b, element, "loop end");
    if (l.a.body == l.b.body)
      throw UserError(loc(b), element,
                      "loop between the same body '" + m_.bodies[l.a.body].name + "'",
                      "a loop holds a point of one body on a point of another body; put 'b' on "
                      "the other body of the closure");
    check_loop_can_move(l, b, element);
    if (map.has("orientation"))
      l.orientation = read_bool(map.get("orientation"), file(), element, "'orientation'");
    if (map.has("angle_offset")) {
      const YAML::Node offset = map.get("angle_offset");
      if (dim() == 3)
        throw UserError(loc(offset), element, "'angle_offset' is only defined for planar loops",
                        "a spatial loop with orientation: true keeps the two body frames "
                        "parallel; rotate a body frame with a fixed joint's 'rotation' instead");
      if (!l.orientation)
        throw UserError(loc(offset), element, "'angle_offset' needs orientation: true",
                        "add orientation: true to also hold the relative angle of the two "
                        "bodies, or remove 'angle_offset'");
      l.angle_offset = expr(offset, element, "'angle_offset'");
    }
    m_.loops.push_back(l);
  });
}

// Two bodies with only fixed joints between them are one rigid body: a loop between them
// either holds trivially or can never close, and its constraint Jacobian is zero.
void Resolver::check_loop_can_move(const Loop& l, const YAML::Node& node,
                                   const std::string& element) {
  std::vector<int> up_a = ancestors(l.a.body), up_b = ancestors(l.b.body);
  while (!up_a.empty() && !up_b.empty() && up_a.back() == up_b.back()) {
    up_a.pop_back();  // drop the common ancestors: their joints are not between a and b
    up_b.pop_back();
  }
  up_a.insert(up_a.end(), up_b.begin(), up_b.end());
  for (int body : up_a)
    if (m_.bodies[body].joint.type != JointType::Fixed) return;
  throw UserError(loc(node), element,
                  "loop between rigidly connected bodies '" + m_.bodies[l.a.body].name + "' and '" +
                      m_.bodies[l.b.body].name + "'",
                  "only fixed joints lie between them in the body tree, so the loop constrains "
                  "nothing; connect it to a body that moves relative to the other");
}

void Resolver::read_contacts() {
  read_list(
      "contacts", "contact", kContactKeys, [this](const MapReader& map, const std::string& name) {
        Contact c;
        c.name = name;
        c.loc = map.loc();
        c.point = point_ref_in(map, "contact");
        const YAML::Node where = map.has("point") ? map.get("point") : map.get("body");
        if (c.point.body == 0)
          throw UserError(loc(where), map.element(), "a contact point on the ground",
                          "contacts are points of moving bodies that can touch the ground (heel, "
                          "toe); put it on such a body");
        for (const Contact& other : m_.contacts)
          if (same_point(c.point, other.point))
            throw UserError(loc(where), map.element(),
                            "same point as contact '" + other.name + "' (line " +
                                std::to_string(other.loc.line) + ")",
                            "declare each contact point once");
        m_.contacts.push_back(c);
      });
}

}  // namespace sinew::detail
