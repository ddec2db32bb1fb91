// resolve, joints: joint types and their coordinates (pass 1, so that parameters cannot
// shadow a coordinate), axes, fixed rotations, and which coordinates are actuated (on the
// joint or in the top-level 'actuators' list).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "compiler/mechanism/resolver.h"
#include "compiler/spec/suggest.h"

namespace sinew {

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Fixed:
      return "fixed";
    case JointType::PlanarFloating:
      return "planar_floating";
    case JointType::Free:
      return "free";
  }
  return "?";
}

namespace detail {
namespace {

const std::vector<std::string> kJointKeys = {"name",     "type",     "at",       "axis",
                                             "offset",   "names",    "rotation", "actuated",
                                             "range",    "stops",    "prescribed"};

const JointType kJointTypes[] = {JointType::Revolute, JointType::Prismatic, JointType::Fixed,
                                 JointType::PlanarFloating, JointType::Free};

// What each coordinate of a multi-coordinate joint is, in coordinate order; also the
// suffixes of the default coordinate names (<joint>_x) and the words 'actuated: [..]' takes.
const std::vector<std::string>& coordinate_roles(JointType type) {
  static const std::vector<std::string> planar = {"x", "y", "theta"};
  static const std::vector<std::string> free = {"x", "y", "z", "yaw", "pitch", "roll"};
  static const std::vector<std::string> none;
  if (type == JointType::PlanarFloating) return planar;
  if (type == JointType::Free) return free;
  return none;
}

std::string coordinate_unit(JointType type, size_t index) {
  if (type == JointType::Revolute) return "rad";
  if (type == JointType::Prismatic) return "m";
  const std::string& role = coordinate_roles(type).at(index);
  return role == "x" || role == "y" || role == "z" ? "m" : "rad";
}

std::string join(const std::vector<std::string>& items) {
  return list_names(items, [](const std::string& s) { return s; });
}

// "a planar_floating joint" (no type name starts with a vowel)
std::string type_phrase(JointType type) {
  return std::string("a ") + joint_type_name(type) + " joint";
}

GiNaC::matrix rotation_z(const GiNaC::ex& a) {
  const GiNaC::ex c = GiNaC::cos(a), s = GiNaC::sin(a);
  return GiNaC::matrix{{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
}
GiNaC::matrix rotation_y(const GiNaC::ex& a) {
  const GiNaC::ex c = GiNaC::cos(a), s = GiNaC::sin(a);
  return GiNaC::matrix{{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
}
GiNaC::matrix rotation_x(const GiNaC::ex& a) {
  const GiNaC::ex c = GiNaC::cos(a), s = GiNaC::sin(a);
  return GiNaC::matrix{{1, 0, 0}, {0, c, -s}, {0, s, c}};
}

// Rodrigues: rotation by `angle` (rad) about the unit vector k
GiNaC::matrix rotation_about(const Vec& k, const GiNaC::ex& angle) {
  const GiNaC::ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  const GiNaC::matrix cross{{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
  GiNaC::matrix r(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      r(i, j) = (i == j ? c : GiNaC::ex(0)) + (1 - c) * k[i] * k[j] + s * cross(i, j);
  return r;
}

std::string format_number(double v) {
  std::ostringstream out;
  out << std::setprecision(6) << v;
  return out.str();
}

const char* kRotationHint =
    "write Z-Y-X Euler angles [yaw, pitch, roll] (rad) or an axis and an angle "
    "{axis: [x, y, z], angle: a}";

}  // namespace

// ---- pass 1: type and coordinate names ------------------------------------------------------
MapReader Resolver::open_joint(const MapReader& body) const {
  return MapReader(body.required("joint", "add 'joint: {name: q1, type: revolute}'"), file(),
                   body.element(), kJointKeys, "'joint'");
}

void Resolver::scan_joint(BodyDraft& d, std::set<std::string>& joint_names) {
  const MapReader& joint = d.joint;
  const std::string& element = d.map.element();
  d.type = joint_type(joint);
  const size_t dofs = static_cast<size_t>(joint_dofs(d.type));
  const std::vector<std::string>& roles = coordinate_roles(d.type);
  if (joint.has("names") && dofs < 2)
    throw UserError(loc(joint.get("names")), element,
                    "'names' is only for joints with several coordinates",
                    "planar_floating and free joints name their coordinates with 'names'; a "
                    "revolute or prismatic joint's coordinate is named by its 'name'");
  YAML::Node jn;
  std::string jname;
  if (d.type != JointType::Fixed || joint.has("name")) {
    jn =
        joint.required("name", dofs > 1 ? "name the joint: its coordinates are <name>_" +
                                              join(roles) + " unless 'names' is given"
                                        : "name the joint: its name is the name of the generalized "
                                          "coordinate");
    jname = read_name(jn, file(), element, "joint name");
    if (is_reserved_name(jname))
      throw UserError(loc(jn), element, "joint name '" + jname + "' is reserved",
                      "pi, Pi, I, Euler and Catalan are constants in expressions; rename it");
    if (!joint_names.insert(jname).second)
      throw UserError(loc(jn), element, "duplicate joint name '" + jname + "'",
                      "joint names are coordinate names and must be unique");
  }
  if (dofs == 1) {
    d.coord_names = {jname};
    d.coord_nodes = {jn};
  } else if (dofs > 1 && joint.has("names")) {
    const YAML::Node names = joint.get("names");
    expect_sequence(names, file(), element, "'names'",
                    "write one name per coordinate, in the order " + join(roles));
    if (names.size() != dofs)
      throw UserError(loc(names), element,
                      "'names' has " + std::to_string(names.size()) +
                          (names.size() == 1 ? " entry" : " entries") + " but " +
                          type_phrase(d.type) + " has " + plural(dofs, "coordinate") + " (" +
                          join(roles) + ")",
                      "give one name per coordinate, in the order " + join(roles));
    for (size_t i = 0; i < dofs; ++i) {
      const std::string name = read_name(names[i], file(), element, "coordinate name");
      if (is_reserved_name(name))
        throw UserError(loc(names[i]), element, "coordinate name '" + name + "' is reserved",
                        "pi, Pi, I, Euler and Catalan are constants in expressions; rename it");
      d.coord_names.push_back(name);
      d.coord_nodes.push_back(names[i]);
    }
  } else {
    for (const std::string& role : roles) {
      d.coord_names.push_back(jname + "_" + role);
      d.coord_nodes.push_back(jn);
    }
  }
  for (size_t i = 0; i < d.coord_names.size(); ++i) {
    const std::string& name = d.coord_names[i];
    const auto other = coordinate_body_.find(name);
    if (other != coordinate_body_.end())
      throw UserError(loc(d.coord_nodes[i]), element,
                      "duplicate coordinate name '" + name + "' (also a coordinate of body '" +
                          other->second + "')",
                      "coordinate names must be unique: rename the joint, or name the "
                      "coordinates with 'names: [...]'");
    scope_.coordinates.insert(name);
    coordinate_body_[name] = d.name;
  }
}

JointType Resolver::joint_type(const MapReader& joint) const {
  if (!joint.has("type")) return JointType::Revolute;
  const YAML::Node node = joint.get("type");
  const std::string t = read_string(node, file(), joint.element(), "joint type");
  std::vector<std::string> names;
  for (JointType type : kJointTypes) {
    names.push_back(joint_type_name(type));
    if (t != names.back()) continue;
    if (type == JointType::PlanarFloating && dim() == 3)
      throw UserError(loc(node), joint.element(),
                      "joint type 'planar_floating' is only for planar models",
                      "the model is spatial (planar: false): a floating body has type: free "
                      "(x, y, z, yaw, pitch, roll)");
    if (type == JointType::Free && dim() == 2)
      throw UserError(loc(node), joint.element(), "joint type 'free' is only for spatial models",
                      "the model is planar: a floating body has type: planar_floating (x, y, "
                      "theta); or set planar: false");
    return type;
  }
  throw UserError(loc(node), joint.element(), "unknown joint type '" + t + "'",
                  did_you_mean(t, names) +
                      "use revolute, prismatic, fixed, planar_floating (planar models) or free "
                      "(spatial models)");
}

// ---- pass 2: geometry, coordinates ----------------------------------------------------------
Joint Resolver::read_joint(const BodyDraft& d) {
  const MapReader& jm = d.joint;
  Joint j;
  j.type = d.type;
  j.name = jm.has("name") ? jm.get("name").Scalar() : d.name + "_fixed";
  j.parent = d.parent < 0 ? 0 : drafts_[d.parent].id;
  j.loc = jm.loc();
  if (joint_dofs(j.type) > 1) {
    // the coordinates are the body frame's pose in the parent frame, nothing else
    for (const std::string key : {"at", "axis", "offset", "rotation"})
      if (jm.has(key))
        throw UserError(loc(jm.get(key)), jm.element(),
                        "'" + key + "' does not apply to " + type_phrase(j.type),
                        "its coordinates (" + join(coordinate_roles(j.type)) +
                            ") are the pose of the body frame in the parent frame; give the "
                            "starting pose in 'reference_q'");
    j.at = zeros();
    j.axis = {0, 0, 1};
  } else {
    j.at = vec_or_origin(jm, "at");
    j.axis = read_axis(jm, j.type);
    j.offset = expr_or_zero(jm, "offset");
    if (jm.has("rotation")) j.rotation = read_rotation(jm.get("rotation"), jm.element());
  }
  if (j.type != JointType::Fixed) {
    j.coord = static_cast<int>(m_.coords.size());
    for (size_t i = 0; i < d.coord_names.size(); ++i)
      m_.coords.push_back(
          Coordinate{d.coord_names[i], d.id, coordinate_unit(j.type, i), loc(d.coord_nodes[i]),
                     false, false, 0, 0, {}});
  }
  read_joint_actuation(jm, j);
  read_joint_range(jm, j);
  read_joint_stops(jm, j);
  read_joint_program(jm, j);
  return j;
}

// ---- ranges ---------------------------------------------------------------------------------
// 'range: [lo, hi]' (one coordinate), or for a joint with several coordinates a mapping from
// coordinate roles or names to [lo, hi]: range: {theta: [-1, 1], y: [0, 2]}.
void Resolver::read_joint_range(const MapReader& jm, const Joint& j) {
  if (!jm.has("range")) return;
  const YAML::Node node = jm.get("range");
  const std::string& element = jm.element();
  const char* pair_hint = "write range: [lo, hi] with lo < hi (rad, or m for a prismatic joint)";
  if (j.type == JointType::Fixed)
    throw UserError(loc(node), element, "a fixed joint has no coordinate to give a range",
                    "remove 'range', or give the joint a moving type (revolute, prismatic, ...)");
  auto read_pair = [&](const YAML::Node& pair, int coord) {
    if (!pair.IsSequence() || pair.size() != 2)
      throw UserError(loc(pair), element, "a range is two numbers, found " + describe(pair),
                      pair_hint);
    const double lo = values_.value(expr(pair[0], element, "range lower bound"));
    const double hi = values_.value(expr(pair[1], element, "range upper bound"));
    Coordinate& c = m_.coords[coord];
    if (!(lo < hi))
      throw UserError(loc(pair), element,
                      "range of '" + c.name + "' is empty: lower bound " + format_number(lo) +
                          " is not below upper bound " + format_number(hi),
                      "write [lo, hi] with lo < hi");
    c.has_range = true;
    c.range_lo = lo;
    c.range_hi = hi;
    c.range_loc = loc(pair);
  };
  const size_t n = static_cast<size_t>(joint_dofs(j.type));
  if (n == 1) return read_pair(node, j.coord);
  const std::vector<std::string>& roles = coordinate_roles(j.type);
  std::vector<std::string> candidates = roles;
  for (size_t i = 0; i < n; ++i) candidates.push_back(m_.coords[j.coord + i].name);
  if (!node.IsMap())
    throw UserError(loc(node), element,
                    "the range of " + type_phrase(j.type) + " is given per coordinate",
                    "write range: {" + roles.back() + ": [lo, hi], ...} with some of: " +
                        join(candidates));
  for (const auto& item : node) {
    const std::string s = read_string(item.first, file(), element, "range coordinate");
    size_t k = 0;
    while (k < n && s != m_.coords[j.coord + k].name) ++k;
    if (k == n) k = static_cast<size_t>(std::find(roles.begin(), roles.end(), s) - roles.begin());
    if (k == n)
      throw UserError(loc(item.first), element,
                      "joint '" + j.name + "' has no coordinate '" + s + "'",
                      did_you_mean(s, candidates) + "give ranges for some of: " + join(candidates));
    read_pair(item.second, j.coord + static_cast<int>(k));
  }
}

// 'stops: plastic' or 'stops: {restitution: e}' (e in [0, 1]): the simulator's impact law at
// the ends of the joint's range, for every coordinate of the joint that has a range.
void Resolver::read_joint_stops(const MapReader& jm, const Joint& j) {
  if (!jm.has("stops")) return;
  const YAML::Node node = jm.get("stops");
  const std::string& element = jm.element();
  const char* hint = "write stops: plastic (held on the stop after the impact) or stops: "
                     "{restitution: e} with e in [0, 1]";
  if (j.type == JointType::Fixed)
    throw UserError(loc(node), element, "a fixed joint has no coordinate to stop",
                    "remove 'stops', or give the joint a moving type and a range");
  const size_t n = static_cast<size_t>(joint_dofs(j.type));
  bool ranged = false;
  for (size_t i = 0; i < n; ++i) ranged = ranged || m_.coords[j.coord + i].has_range;
  if (!ranged)
    throw UserError(loc(node), element,
                    "'stops' needs a range: joint '" + j.name + "' has none",
                    "give the joint range: [lo, hi] (the stops are its ends), or remove 'stops'");
  Coordinate::Stop stop = Coordinate::Stop::Plastic;
  double e = 0;
  if (node.IsScalar()) {
    const std::string s = node.Scalar();
    if (s != "plastic")
      throw UserError(loc(node), element, "unknown stops value '" + s + "'",
                      did_you_mean(s, {"plastic", "restitution"}) + hint);
  } else if (node.IsMap()) {
    const MapReader sm(node, file(), element, {"restitution"}, "stops");
    const YAML::Node en = sm.required("restitution", hint);
    e = values_.value(expr(en, element, "'restitution'"));
    if (!(e >= 0 && e <= 1))
      throw UserError(loc(en), element,
                      "restitution " + format_number(e) + " is outside [0, 1]",
                      "give e in [0, 1]: 0 is plastic (held on the stop), 1 elastic");
    stop = Coordinate::Stop::Restitution;
  } else {
    throw UserError(loc(node), element, "'stops' must be plastic or {restitution: e}, found " +
                                            describe(node),
                    hint);
  }
  for (size_t i = 0; i < n; ++i) {
    Coordinate& c = m_.coords[j.coord + i];
    if (!c.has_range) continue;
    c.stop = stop;
    c.restitution = e;
  }
}

// 'prescribed: <expression of t and parameters>': the coordinate is a given function of
// time (rheonomic). Checked here: one-coordinate joints only, no name but parameters and t,
// and a finite real value, rate and acceleration at t = 0 and the parameter defaults.
void Resolver::read_joint_program(const MapReader& jm, const Joint& j) {
  if (!jm.has("prescribed")) return;
  const YAML::Node node = jm.get("prescribed");
  const std::string& element = jm.element();
  if (joint_dofs(j.type) != 1)
    throw UserError(loc(node), element, "'prescribed' does not apply to " + type_phrase(j.type),
                    "prescribe a revolute or prismatic joint's coordinate; split a floating "
                    "joint into single-coordinate joints to prescribe some of its coordinates");
  if (scope_.symbols.count("t"))
    throw UserError(loc(node), element,
                    "'prescribed' uses t for time, but a parameter is named 't'",
                    "rename the parameter 't' (e.g. t_step): in a program t is the time, s");
  if (!node.IsScalar() || node.Scalar().empty())
    throw UserError(loc(node), element,
                    "'prescribed' must be an expression of t and parameters, found " +
                        describe(node),
                    "write e.g. prescribed: alpha_m/2*(1 - cos(omega*t))");
  ExprScope scope = scope_;
  scope.symbols["t"] = m_.time;
  GiNaC::exmap at_zero = defaults_;
  at_zero[m_.time] = 0;
  const GiNaC::ex program = exact_numbers(parse_expr(node.Scalar(), scope, loc(node), element,
                                                     &at_zero));
  const char* what[] = {"value", "rate", "acceleration"};
  GiNaC::ex d = program;
  for (int k = 0; k < 3; ++k, d = d.diff(m_.time)) {
    double v = 0;
    if (!real_value(d, at_zero, &v))
      throw UserError(loc(node), element,
                      std::string("the program's ") + what[k] + " is not a finite real number at "
                          "t = 0 and the parameter defaults",
                      "a program must be twice differentiable from t = 0 on: check divisions by "
                      "t, square roots and logarithms");
  }
  Coordinate& c = m_.coords[j.coord];
  c.prescribed = true;
  c.program = program;
  if (!prescribed_at_) prescribed_at_ = loc(node);
}

// With prescribed coordinates the reduced equations are the rows of the unactuated
// coordinates (no unknown force acts there) solved for the accelerations of the free ones:
// the two sets must have the same size.
void Resolver::check_prescribed() const {
  if (!prescribed_at_) return;
  std::vector<std::string> rows, unknowns;
  for (const Coordinate& c : m_.coords) {
    if (!c.actuated) rows.push_back(c.name);
    if (!c.prescribed) unknowns.push_back(c.name);
  }
  if (!m_.loops.empty())
    throw UserError(*prescribed_at_, "model '" + m_.name + "'",
                    "prescribed coordinates are not supported together with 'loops'",
                    "open the loop into a tree, or remove 'prescribed'");
  if (rows.size() != unknowns.size())
    throw UserError(
        *prescribed_at_, "model '" + m_.name + "'",
        "the reduced equations of motion need as many unactuated coordinates (equations: " +
            join(rows) + ") as free coordinates (unknowns: " + join(unknowns) + ")",
        "a driven program is 'actuated: true'; a free coordinate whose force is unknown "
        "(a motor that keeps a balance) is 'actuated' too");
}

// Planar: revolute joints turn about z ("z" or "-z"); prismatic ones slide along a direction
// [x, y] (default [1, 0]). Spatial: a unit 3-vector in the parent frame (default [0, 0, 1]).
Vec Resolver::read_axis(const MapReader& jm, JointType type) {
  const YAML::Node node = jm.get("axis");
  if (dim() == 2 && type != JointType::Prismatic) {
    if (!node.IsDefined()) return {0, 0, 1};
    if (node.IsScalar() && node.Scalar() == "z") return {0, 0, 1};
    if (node.IsScalar() && node.Scalar() == "-z") return {0, 0, -1};
    throw UserError(loc(node), jm.element(),
                    "planar joint axis must be z or -z, found " + describe(node),
                    "-z flips the positive direction of the coordinate");
  }
  if (!node.IsDefined()) return dim() == 2 ? Vec{1, 0, 0} : Vec{0, 0, 1};
  Vec axis = vec(node, jm.element(), "'axis'");
  check_unit(axis, node, jm.element(), "joint axis");
  if (dim() == 2) axis.push_back(0);
  return axis;
}

void Resolver::check_unit(const Vec& axis, const YAML::Node& node, const std::string& element,
                          const std::string& what) {
  double norm2 = 0;
  for (const GiNaC::ex& a : axis) norm2 += values_.value(a) * values_.value(a);
  const std::string example = axis.size() == 2 ? "[1, 0]" : "[0, 0, 1]";
  if (norm2 == 0)
    throw UserError(loc(node), element, what + " is zero",
                    "give the direction as a unit vector such as " + example);
  if (std::fabs(norm2 - 1) > 1e-9) {
    std::ostringstream length;
    length << std::setprecision(6) << std::sqrt(norm2);
    throw UserError(
        loc(node), element, what + " is not a unit vector at the defaults",
        "write a unit vector such as " + example + "; this one has length " + length.str());
  }
}

GiNaC::matrix Resolver::read_rotation(const YAML::Node& node, const std::string& element) {
  if (dim() == 2)
    throw UserError(loc(node), element, "'rotation' is only for spatial models",
                    "a planar joint turns about z: give the body angle at q = 0 as 'offset'");
  if (node.IsSequence()) {
    if (node.size() != 3)
      throw UserError(
          loc(node), element,
          "'rotation' must have 3 entries [yaw, pitch, roll], found " + std::to_string(node.size()),
          kRotationHint);
    const GiNaC::ex yaw = expr(node[0], element, "'rotation'");
    const GiNaC::ex pitch = expr(node[1], element, "'rotation'");
    const GiNaC::ex roll = expr(node[2], element, "'rotation'");
    return rotation_z(yaw).mul(rotation_y(pitch)).mul(rotation_x(roll));
  }
  if (!node.IsMap())
    throw UserError(loc(node), element,
                    "'rotation' must be [yaw, pitch, roll] or {axis: [x, y, z], angle: a}, found " +
                        describe(node),
                    kRotationHint);
  MapReader map(node, file(), element, {"axis", "angle"}, "'rotation'");
  const YAML::Node axis_node = map.required("axis", kRotationHint);
  const Vec axis = vec(axis_node, element, "rotation 'axis'");
  check_unit(axis, axis_node, element, "rotation axis");
  const GiNaC::ex angle =
      expr(map.required("angle", "add 'angle: <rad>', the angle about the axis"), element,
           "rotation 'angle'");
  return rotation_about(axis, angle);
}

// ---- actuation --------------------------------------------------------------------------------
// 'actuated: true' (all the joint's coordinates), 'false', or a list of coordinate roles
// (x, theta, ...) or coordinate names.
void Resolver::read_joint_actuation(const MapReader& jm, const Joint& j) {
  if (!jm.has("actuated")) return;
  const YAML::Node node = jm.get("actuated");
  const std::string& element = jm.element();
  if (j.type == JointType::Fixed)
    throw UserError(
        loc(node), element, "a fixed joint has no coordinate to actuate",
        "remove 'actuated', or give the joint a moving type (revolute, prismatic, ...)");
  const size_t n = static_cast<size_t>(joint_dofs(j.type));
  const std::vector<std::string>& roles = coordinate_roles(j.type);
  std::vector<std::string> candidates = roles;
  for (size_t i = 0; i < n; ++i) candidates.push_back(m_.coords[j.coord + i].name);
  std::vector<bool> selected(n, false);
  if (node.IsSequence()) {
    if (node.size() == 0)
      throw UserError(loc(node), element, "'actuated' lists no coordinates",
                      "write actuated: true for all of them, or remove 'actuated'");
    for (const YAML::Node& item : node) {
      const std::string s = read_string(item, file(), element, "actuated coordinate");
      // a coordinate name first, so that names: [y, x, theta] with actuated: [x] means 'x'
      size_t k = 0;
      while (k < n && s != m_.coords[j.coord + k].name) ++k;
      if (k == n && !roles.empty())
        k = static_cast<size_t>(std::find(roles.begin(), roles.end(), s) - roles.begin());
      if (k == n)
        throw UserError(loc(item), element, "joint '" + j.name + "' has no coordinate '" + s + "'",
                        did_you_mean(s, candidates) + "list some of: " + join(candidates));
      if (selected[k])
        throw UserError(
            loc(item), element,
            "coordinate '" + m_.coords[j.coord + k].name + "' is listed twice in 'actuated'",
            "list each coordinate once");
      selected[k] = true;
    }
  } else {
    bool on = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, on))
      throw UserError(
          loc(node), element,
          "'actuated' must be true, false or a list of coordinates, found " + describe(node),
          "write actuated: true (all the joint's coordinates) or a list such as "
          "actuated: [" +
              join(candidates) + "]");
    selected.assign(n, on);
  }
  for (size_t i = 0; i < n; ++i)
    if (selected[i]) {
      m_.coords[j.coord + i].actuated = true;
      actuated_at_[j.coord + static_cast<int>(i)] = loc(node);
    }
}

// Top-level 'actuators: [q1, q3]': coordinate names.
void Resolver::read_actuators() {
  if (!has_section("actuators")) return;
  const YAML::Node list = top_.get("actuators");
  const std::string known = list_names(m_.coords, [](const Coordinate& c) { return c.name; });
  expect_sequence(list, file(), "", "'actuators'",
                  "write a list of coordinate names such as [q1, q3] (known: " + known + ")");
  std::vector<std::string> names;
  for (const Coordinate& c : m_.coords) names.push_back(c.name);
  std::set<int> listed;
  for (const YAML::Node& item : list) {
    const std::string name = read_string(item, file(), "", "actuator");
    int k = 0;
    while (k < static_cast<int>(names.size()) && names[k] != name) ++k;
    if (k == static_cast<int>(names.size())) {
      std::string hint = did_you_mean(name, names) + "list coordinates (known: " + known + ")";
      for (const Body& b : m_.bodies)
        if (b.id != 0 && b.joint.name == name && b.joint.type == JointType::Fixed)
          hint = "'" + name +
                 "' is a fixed joint, which has no coordinate; known coordinates: " + known;
        else if (b.id != 0 && b.joint.name == name && joint_dofs(b.joint.type) > 1) {
          std::string own;
          for (int i = 0; i < joint_dofs(b.joint.type); ++i)
            own += (i ? ", " : "") + names[b.joint.coord + i];
          hint = "joint '" + name + "' has the coordinates " + own +
                 ": list the actuated ones, or write actuated: true on the joint";
        }
      throw UserError(loc(item), "", "actuator '" + name + "' is not a coordinate", hint);
    }
    if (!listed.insert(k).second)
      throw UserError(loc(item), "", "coordinate '" + name + "' is listed twice in 'actuators'",
                      "list each actuated coordinate once");
    const auto joint_flag = actuated_at_.find(k);
    if (joint_flag != actuated_at_.end())
      throw UserError(loc(item), "",
                      "coordinate '" + name + "' is already actuated by its joint's 'actuated' " +
                          "(line " + std::to_string(joint_flag->second.line) + ")",
                      "declare each actuator once: remove it here or remove 'actuated' from the "
                      "joint");
    m_.coords[k].actuated = true;
  }
}

}  // namespace detail
}  // namespace sinew
