// resolve: SpecDoc (raw YAML) -> Mechanism. Names become ids here, once; every check that
// needs the whole spec (parents, cycles, cable paths) happens here, so later stages can
// trust the Mechanism. The order of the phases is chosen so that every name an error
// message could mention is already known when the error is detected.
#include "compiler/mechanism/resolve.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <queue>
#include <set>
#include <sstream>

#include "compiler/mechanism/expr.h"
#include "compiler/spec/node_reader.h"
#include "compiler/spec/spec_doc.h"
#include "compiler/spec/suggest.h"
#include "compiler/spec/value_reader.h"

namespace sinew {
namespace {

const std::vector<std::string> kTopKeys = {"model",   "planar",     "gravity", "reference_q",
                                           "support", "parameters", "ground",  "bodies",
                                           "pulleys", "cables",     "springs"};
const std::vector<std::string> kBodyKeys = {"name", "parent",  "joint", "mass",
                                            "com",  "inertia", "points"};
const std::vector<std::string> kJointKeys = {"name", "type", "at", "axis", "offset"};
const std::vector<std::string> kParamKeys = {"value", "symbolic", "unit", "doc"};
const std::vector<std::string> kPulleyKeys = {"name", "body", "center", "radius"};
const std::vector<std::string> kCableKeys = {"name", "path", "model"};
const std::vector<std::string> kPathKeys = {"attach", "at", "point", "pulley", "side"};
const std::vector<std::string> kElasticKeys = {"stiffness", "rest_length", "tension_only"};
const std::vector<std::string> kSpringKeys = {"name", "from", "to", "stiffness", "rest_length"};
const std::vector<std::string> kPointRefKeys = {"point", "body", "at"};

const char* kCableModelHint =
    "write model: inextensible, or model: {elastic: {stiffness: K, rest_length: l_v}}";

std::string quoted(const std::string& kind, const std::string& name) {
  return kind + " '" + name + "'";
}

// "body 'tibia'" when the entry has a usable name, else "body #3": errors found while
// opening the mapping (duplicate or unknown keys) still say which entry they are in
std::string entry_element(const YAML::Node& node, const std::string& kind, size_t index) {
  if (node.IsMap()) {
    const YAML::Node name = node["name"];
    if (name.IsDefined() && name.IsScalar() && is_identifier(name.Scalar()))
      return kind + " '" + name.Scalar() + "'";
  }
  return kind + " #" + std::to_string(index + 1);
}

std::string plural(size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

template <class Range, class Name>
std::string list_names(const Range& items, Name name) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ", ") + name(item);
  return s.empty() ? "none" : s;
}

// What pass 1 learns about a body before the parameters exist.
struct BodyDraft {
  MapReader map;
  MapReader joint;
  std::string name;
  YAML::Node parent_node;
  int parent = -1;  // spec index of the parent; -1 is ground
  int id = 0;       // Mechanism body id after sorting
};

class Resolver {
 public:
  Resolver(const SpecDoc& doc, const LoadOptions& options)
      : doc_(doc),
        options_(options),
        top_(doc.root, doc.file, "", kTopKeys, "the spec"),
        values_(doc.file, scope_, defaults_) {}

  Mechanism run() {
    read_header();
    scan_bodies();
    read_parameters();
    m_.gravity =
        top_.has("gravity") ? vec(top_.get("gravity"), "", "'gravity'") : default_gravity();
    read_ground();
    sort_bodies();
    read_bodies();
    read_pulleys();
    read_cables();
    read_springs();
    read_reference_q();
    read_support();
    return std::move(m_);
  }

 private:
  const std::string& file() const { return doc_.file; }
  SourceLoc loc(const YAML::Node& node) const { return loc_of(node, doc_.file); }
  size_t dim() const { return static_cast<size_t>(m_.dim); }

  GiNaC::ex expr(const YAML::Node& node, const std::string& element, const std::string& what) {
    return values_.expr(node, element, what);
  }
  Vec vec(const YAML::Node& node, const std::string& element, const std::string& what) {
    return values_.vec(node, dim(), element, what);
  }
  Vec vec_or_origin(const MapReader& map, const std::string& key) {
    return map.has(key) ? vec(map.get(key), map.element(), "'" + key + "'") : zeros();
  }
  Vec zeros() const { return Vec(dim(), GiNaC::ex(0)); }
  Vec default_gravity() const {
    Vec g = zeros();
    g.back() = number_ex(-9.81);
    return g;
  }

  // an optional section left empty ("pulleys:" with everything below commented out) is
  // the same as no section
  bool has_section(const std::string& key) const {
    return top_.has(key) && !top_.get(key).IsNull();
  }

  // ---- header ---------------------------------------------------------------------------
  void read_header() {
    m_.file = file();
    m_.loc = loc(doc_.root);
    m_.name = read_name(top_.required("model",
                                      "add 'model: <name>' (a C identifier such as "
                                      "quail_leg); it names the generated files"),
                        file(), "", "model name");
    if (top_.has("planar")) m_.dim = read_bool(top_.get("planar"), file(), "", "'planar'") ? 2 : 3;
  }

  // ---- bodies, pass 1: names, parents and joint names (parameters may not shadow them) ----
  void scan_bodies() {
    const YAML::Node list =
        top_.required("bodies", "add 'bodies:' with at least one body (see docs/spec.md)");
    expect_sequence(list, file(), "", "'bodies'", "write one '- name: ...' entry per body");
    if (list.size() == 0)
      throw UserError(loc(list), "", "'bodies' is empty", "declare at least one body");
    std::set<std::string> joint_names;
    for (size_t i = 0; i < list.size(); ++i) {
      MapReader map(list[i], file(), entry_element(list[i], "body", i), kBodyKeys, "a body");
      const YAML::Node name_node = map.required("name", "give every body a unique name");
      const std::string name = read_name(name_node, file(), map.element(), "body name");
      if (name == "ground")
        throw UserError(loc(name_node), map.element(), "'ground' is reserved for the fixed world",
                        "rename the body; put fixed points under 'ground: points:'");
      for (const BodyDraft& other : drafts_)
        if (other.name == name)
          throw UserError(
              loc(name_node), quoted("body", name),
              "duplicate body name (first at line " + std::to_string(other.map.loc().line) + ")",
              "body names must be unique");
      map.set_element(quoted("body", name));
      const YAML::Node parent = map.required(
          "parent", "add 'parent: ground' or 'parent: <body>' (known: " + body_names() + ")");
      read_string(parent, file(), map.element(), "parent");
      MapReader joint(map.required("joint", "add 'joint: {name: q1, type: revolute}'"), file(),
                      map.element(), kJointKeys, "'joint'");
      const JointType type = joint_type(joint);
      if (type != JointType::Fixed || joint.has("name")) {
        const YAML::Node jn = joint.required(
            "name", "name the joint: its name is the name of the generalized coordinate");
        const std::string jname = read_name(jn, file(), map.element(), "joint name");
        if (is_reserved_name(jname))
          throw UserError(loc(jn), map.element(), "joint name '" + jname + "' is reserved",
                          "pi, Pi, I, Euler and Catalan are constants in expressions; rename it");
        if (!joint_names.insert(jname).second)
          throw UserError(loc(jn), map.element(), "duplicate joint name '" + jname + "'",
                          "joint names are coordinate names and must be unique");
        if (type != JointType::Fixed) {
          scope_.coordinates.insert(jname);
          coordinate_body_[jname] = name;
        }
      }
      drafts_.push_back(BodyDraft{map, joint, name, parent});
    }
  }

  JointType joint_type(const MapReader& joint) const {
    if (!joint.has("type")) return JointType::Revolute;
    const std::string t = read_string(joint.get("type"), file(), joint.element(), "joint type");
    if (t == "revolute") return JointType::Revolute;
    if (t == "prismatic") return JointType::Prismatic;
    if (t == "fixed") return JointType::Fixed;
    throw UserError(loc(joint.get("type")), joint.element(), "unknown joint type '" + t + "'",
                    "use revolute, prismatic or fixed");
  }

  std::vector<std::string> body_list() const {
    std::vector<std::string> names{"ground"};
    for (const BodyDraft& d : drafts_) names.push_back(d.name);
    return names;
  }
  std::string body_names() const {
    return list_names(body_list(), [](const std::string& n) { return n; });
  }

  // ---- parameters -------------------------------------------------------------------------
  void read_parameters() {
    std::vector<MapEntry> entries;
    if (has_section("parameters"))
      entries = map_entries(top_.get("parameters"), file(), "", "'parameters'");
    for (const MapEntry& e : entries) {
      const std::string element = quoted("parameter", e.key);
      if (!is_identifier(e.key))
        throw UserError(loc(e.key_node), element, "parameter name is not a C identifier",
                        "use letters, digits and '_' only, not starting with a digit");
      if (is_reserved_name(e.key))
        throw UserError(loc(e.key_node), element, "'" + e.key + "' is a reserved constant",
                        "pi, Pi, I, Euler and Catalan are predefined in expressions; rename it");
      if (scope_.coordinates.count(e.key))
        throw UserError(loc(e.key_node), element,
                        "shadows the joint coordinate '" + e.key + "' of body '" +
                            coordinate_body_.at(e.key) + "'",
                        "parameters and coordinates share one namespace; rename one of them");
      scope_.later_params.insert(e.key);
    }
    const std::vector<std::string> names(scope_.later_params.begin(), scope_.later_params.end());
    for (const auto& [name, v] : options_.set) {
      if (!scope_.later_params.count(name))
        throw UserError(SourceLoc{}, quoted("parameter", name), "--set names an unknown parameter",
                        did_you_mean(name, names) + "known parameters: " +
                            list_names(entries, [](const MapEntry& e) { return e.key; }));
      if (!std::isfinite(v))
        throw UserError(SourceLoc{}, quoted("parameter", name), "--set value is not finite",
                        "give a finite number");
    }
    for (const MapEntry& e : entries) read_parameter(e);
  }

  void read_parameter(const MapEntry& e) {
    Parameter p;
    p.name = e.key;
    p.sym = GiNaC::symbol(e.key);  // created once, in spec order: GiNaC orders terms by it
    p.loc = loc(e.key_node);
    const std::string element = quoted("parameter", e.key);
    scope_.later_params.erase(e.key);  // a parameter may not use itself either
    YAML::Node value = e.value;
    if (e.value.IsMap()) {
      MapReader map(e.value, file(), element, kParamKeys, "a parameter");
      value = map.required("value",
                           "give the parameter a number or an expression: "
                           "{value: 0.02, symbolic: true}");
      if (map.has("symbolic"))
        p.symbolic = read_bool(map.get("symbolic"), file(), element, "'symbolic'");
      if (map.has("unit")) p.unit = read_text(map.get("unit"), element, "'unit'");
      if (map.has("doc")) p.doc = read_text(map.get("doc"), element, "'doc'");
    }
    p.definition = expr(value, element, "the value");
    const auto override_it = options_.set.find(p.name);
    if (override_it != options_.set.end()) p.definition = number_ex(override_it->second);
    p.value = values_.value(p.definition);
    defaults_[p.sym] = GiNaC::numeric(p.value);
    scope_.symbols[p.name] = p.sym;
    m_.params.push_back(p);
  }

  std::string read_text(const YAML::Node& node, const std::string& element,
                        const std::string& what) const {
    if (!node.IsScalar())
      throw UserError(loc(node), element, what + " must be text, found " + describe(node),
                      "write a single line of text, quoted if it contains ':' or '#'");
    return node.Scalar();
  }

  // ---- points -------------------------------------------------------------------------------
  void read_points(const YAML::Node& node, int body, const std::string& element) {
    for (const MapEntry& e : map_entries(node, file(), element, "'points'")) {
      if (!is_identifier(e.key))
        throw UserError(loc(e.key_node), element,
                        "point name '" + e.key + "' is not a C identifier",
                        "use letters, digits and '_' only, not starting with a digit");
      for (const Point& other : m_.points)
        if (other.name == e.key)
          throw UserError(loc(e.key_node), element,
                          "duplicate point name '" + e.key + "' (first at line " +
                              std::to_string(other.loc.line) + ")",
                          "point names are unique over the whole mechanism");
      m_.points.push_back(
          Point{e.key, body, vec(e.value, element, "point '" + e.key + "'"), loc(e.key_node)});
    }
  }

  void read_ground() {
    Body ground;
    ground.name = "ground";
    ground.id = 0;
    ground.joint.type = JointType::Fixed;
    ground.joint.parent = -1;
    ground.joint.at = zeros();
    ground.joint.axis = {0, 0, 1};
    ground.com = zeros();
    ground.inertia = GiNaC::matrix(dim() == 2 ? 1 : 3, dim() == 2 ? 1 : 3);
    ground.loc = m_.loc;
    if (has_section("ground")) {
      MapReader map(top_.get("ground"), file(), "ground", {"points"}, "'ground'");
      ground.loc = map.loc();
      if (map.has("points")) read_points(map.get("points"), 0, "ground");
    }
    m_.bodies.push_back(ground);
  }

  // ---- bodies, pass 2: tree order, then geometry and inertia -------------------------------
  void sort_bodies() {
    std::vector<std::vector<int>> children(drafts_.size() + 1);  // [0]: ground's children
    for (size_t i = 0; i < drafts_.size(); ++i) {
      BodyDraft& d = drafts_[i];
      const std::string parent = d.parent_node.Scalar();
      if (parent != "ground") {
        d.parent = find_draft(parent);
        if (d.parent < 0)
          throw UserError(loc(d.parent_node), d.map.element(), "parent '" + parent + "' not found",
                          did_you_mean(parent, body_list()) + "known bodies: " + body_names());
      }
      children[d.parent + 1].push_back(static_cast<int>(i));
    }
    // Kahn's algorithm; the smallest spec index goes first, so a spec already written
    // parents-first keeps its order
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready(children[0].begin(),
                                                                        children[0].end());
    int next_id = 1;
    while (!ready.empty()) {
      const int i = ready.top();
      ready.pop();
      drafts_[i].id = next_id++;
      for (int c : children[i + 1]) ready.push(c);
    }
    if (next_id <= static_cast<int>(drafts_.size())) report_cycle();
  }

  int find_draft(const std::string& name) const {
    for (size_t i = 0; i < drafts_.size(); ++i)
      if (drafts_[i].name == name) return static_cast<int>(i);
    return -1;
  }

  // Every unsorted body hangs from another unsorted body, so following parents from the
  // first one in spec order must run into a cycle.
  [[noreturn]] void report_cycle() const {
    int i = 0;
    while (drafts_[i].id != 0) ++i;
    std::vector<int> walk;
    while (std::find(walk.begin(), walk.end(), i) == walk.end()) {
      walk.push_back(i);
      i = drafts_[i].parent;
    }
    walk.erase(walk.begin(), std::find(walk.begin(), walk.end(), i));
    const int first = *std::min_element(walk.begin(), walk.end());
    std::rotate(walk.begin(), std::find(walk.begin(), walk.end(), first), walk.end());
    std::string cycle;
    for (int b : walk) cycle += drafts_[b].name + " -> ";
    cycle += drafts_[first].name;
    throw UserError(loc(drafts_[first].parent_node), drafts_[first].map.element(),
                    "the body tree has a cycle: " + cycle + " (each arrow points to the parent)",
                    "bodies form a tree rooted at ground: give one body in the cycle another "
                    "parent (closed loops are declared separately)");
  }

  void read_bodies() {
    m_.bodies.resize(drafts_.size() + 1);
    for (const BodyDraft& d : drafts_) {
      Body b;
      b.name = d.name;
      b.id = d.id;
      b.loc = d.map.loc();
      b.joint = read_joint(d);
      b.mass = expr_or_zero(d.map, "mass");
      if (values_.value(b.mass) < 0)
        throw UserError(loc(d.map.get("mass")), d.map.element(), "negative mass",
                        "a mass is >= 0 kg at the parameter defaults");
      b.com = vec_or_origin(d.map, "com");
      b.inertia = read_inertia(d.map);
      m_.bodies[b.id] = b;
      if (d.map.has("points")) read_points(d.map.get("points"), b.id, d.map.element());
    }
  }

  GiNaC::ex expr_or_zero(const MapReader& map, const std::string& key) {
    return map.has(key) ? expr(map.get(key), map.element(), "'" + key + "'") : GiNaC::ex(0);
  }

  Joint read_joint(const BodyDraft& d) {
    const MapReader& jm = d.joint;
    Joint j;
    j.type = joint_type(jm);
    j.name = jm.has("name") ? jm.get("name").Scalar() : d.name + "_fixed";
    j.parent = d.parent < 0 ? 0 : drafts_[d.parent].id;
    j.at = vec_or_origin(jm, "at");
    j.axis = read_axis(jm, j.type);
    j.offset = expr_or_zero(jm, "offset");
    j.loc = jm.loc();
    if (j.type != JointType::Fixed) {
      j.coord = static_cast<int>(m_.coords.size());
      m_.coords.push_back(Coordinate{j.name, d.id, j.type == JointType::Revolute ? "rad" : "m",
                                     loc(jm.get("name"))});
    }
    return j;
  }

  // Planar: revolute joints turn about z ("z" or "-z"); prismatic ones slide along a
  // direction [x, y] (default [1, 0]). Spatial: a unit 3-vector (default [0, 0, 1]).
  Vec read_axis(const MapReader& jm, JointType type) {
    const YAML::Node node = jm.get("axis");
    if (dim() == 2 && type != JointType::Prismatic) {
      if (!node.IsDefined()) return {0, 0, 1};
      if (node.IsScalar() && node.Scalar() == "z") return {0, 0, 1};
      if (node.IsScalar() && node.Scalar() == "-z") return {0, 0, -1};
      throw UserError(loc(node), jm.element(),
                      "planar joint axis must be z or -z, found " + describe(node),
                      "-z flips the positive direction of the coordinate");
    }
    Vec axis;
    if (!node.IsDefined())
      axis = dim() == 2 ? Vec{1, 0} : Vec{0, 0, 1};
    else
      axis = vec(node, jm.element(), "'axis'");
    double norm2 = 0;
    for (const GiNaC::ex& a : axis) norm2 += values_.value(a) * values_.value(a);
    if (std::fabs(norm2 - 1) > 1e-9)
      throw UserError(loc(node), jm.element(), "joint axis is not a unit vector at the defaults",
                      "write a unit vector such as [0, 0, 1]");
    if (dim() == 2) axis.push_back(0);
    return axis;
  }

  GiNaC::matrix read_inertia(const MapReader& map) {
    const YAML::Node node = map.get("inertia");
    const std::string& element = map.element();
    if (dim() == 2) {
      GiNaC::matrix izz(1, 1);
      if (!node.IsDefined()) return izz;
      izz(0, 0) = expr(node, element, "'inertia'");
      if (values_.value(izz(0, 0)) < 0)
        throw UserError(loc(node), element, "negative inertia",
                        "the planar inertia izz about the centre of mass is >= 0 kg m^2");
      return izz;
    }
    GiNaC::matrix I(3, 3);
    if (!node.IsDefined()) return I;
    const char* shape_hint = "write [ixx, iyy, izz] or a 3x3 list [[ixx, ixy, ixz], ...]";
    if (!node.IsSequence() || node.size() != 3)
      throw UserError(
          loc(node), element,
          "spatial 'inertia' must be [ixx, iyy, izz] or a 3x3 list, found " + describe(node),
          shape_hint);
    const bool full = node[0].IsSequence();
    for (size_t r = 0; r < 3; ++r) {
      if (!full) {
        I(r, r) = expr(node[r], element, "'inertia'");
        continue;
      }
      if (!node[r].IsSequence() || node[r].size() != 3)
        throw UserError(loc(node[r]), element,
                        "row " + std::to_string(r + 1) +
                            " of 'inertia' "
                            "must have 3 entries",
                        shape_hint);
      for (size_t c = 0; c < 3; ++c) I(r, c) = expr(node[r][c], element, "'inertia'");
    }
    check_inertia(I, node, element);
    return I;
  }

  using Mat3 = double[3][3];

  // A rigid body's inertia about its centre of mass is symmetric and positive
  // semi-definite, and so is its second moment of mass tr(I)/2 E - I (which is the
  // triangle inequality ixx + iyy >= izz and its permutations, in any axes).
  void check_inertia(const GiNaC::matrix& I, const YAML::Node& node, const std::string& element) {
    Mat3 v, second;
    double scale = 0;
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned c = 0; c < 3; ++c) {
        v[r][c] = values_.value(I(r, c));
        scale = std::max(scale, std::fabs(v[r][c]));
      }
    const double tol = 1e-12 * scale;  // absorbs rounding of the inputs
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < r; ++c)
        if (std::fabs(v[r][c] - v[c][r]) > tol)
          throw UserError(loc(node), element, "'inertia' is not symmetric",
                          "the inertia matrix about the centre of mass is symmetric");
    if (!semi_definite(v, tol))
      throw UserError(loc(node), element, "'inertia' is not positive semi-definite",
                      "check the signs of the products of inertia and that the moments are >= 0");
    const double half_trace = (v[0][0] + v[1][1] + v[2][2]) / 2;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) second[r][c] = (r == c ? half_trace : 0) - v[r][c];
    if (!semi_definite(second, tol))
      throw UserError(loc(node), element,
                      "'inertia' violates the triangle inequality of rigid bodies",
                      "principal moments satisfy ixx + iyy >= izz and its permutations");
  }

  // Sylvester's test for semi-definiteness needs every principal minor, not only the
  // leading ones; `tol` is an absolute tolerance on the entries
  static bool semi_definite(const Mat3& v, double tol) {
    const double scale = tol * 1e12;
    auto minor2 = [&](int a, int b) { return v[a][a] * v[b][b] - v[a][b] * v[b][a]; };
    const double det = v[0][0] * minor2(1, 2) - v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
                       v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
    return v[0][0] >= -tol && v[1][1] >= -tol && v[2][2] >= -tol && minor2(0, 1) >= -tol * scale &&
           minor2(0, 2) >= -tol * scale && minor2(1, 2) >= -tol * scale &&
           det >= -tol * scale * scale;
  }

  // ---- bodies by name, points by name ------------------------------------------------------
  int body_id(const YAML::Node& node, const std::string& element, const std::string& what) {
    const std::string name = read_string(node, file(), element, what);
    const int id = m_.find_body(name);
    if (id < 0)
      throw UserError(loc(node), element, "body '" + name + "' not found",
                      did_you_mean(name, body_list()) + "known bodies: " + body_names());
    return id;
  }

  const Point& point(const YAML::Node& node, const std::string& element) {
    const std::string name = read_string(node, file(), element, "point");
    for (const Point& p : m_.points)
      if (p.name == name) return p;
    std::vector<std::string> names;
    for (const Point& p : m_.points) names.push_back(p.name);
    throw UserError(loc(node), element, "point '" + name + "' not found",
                    did_you_mean(name, names) +
                        "declare it under a body's or the ground's 'points:' (known: " +
                        list_names(m_.points, [](const Point& p) { return p.name; }) + ")");
  }

  // A list of named objects: a sequence of mappings, each with a unique `name`.
  template <class F>
  void read_list(const std::string& key, const std::string& kind,
                 const std::vector<std::string>& keys, F read_one) {
    if (!has_section(key)) return;
    const YAML::Node list = top_.get(key);
    expect_sequence(list, file(), "", "'" + key + "'", "write one '- name: ...' entry per " + kind);
    std::map<std::string, int> seen;  // name -> line
    for (size_t i = 0; i < list.size(); ++i) {
      MapReader map(list[i], file(), entry_element(list[i], kind, i), keys, "a " + kind);
      const YAML::Node name_node = map.required("name", "give every " + kind + " a unique name");
      const std::string name = read_name(name_node, file(), map.element(), kind + " name");
      map.set_element(quoted(kind, name));
      if (seen.count(name))
        throw UserError(
            loc(name_node), map.element(),
            "duplicate " + kind + " name (first at line " + std::to_string(seen[name]) + ")",
            kind + " names must be unique");
      seen[name] = loc(name_node).line;
      read_one(map, name);
    }
  }

  // ---- pulleys --------------------------------------------------------------------------------
  void read_pulleys() {
    read_list(
        "pulleys", "pulley", kPulleyKeys, [this](const MapReader& map, const std::string& name) {
          Pulley p;
          p.name = name;
          p.loc = map.loc();
          p.body =
              body_id(map.required("body", "add 'body: <name>', the body the pulley is fixed to"),
                      map.element(), "body");
          p.center = vec_or_origin(map, "center");
          const YAML::Node r = map.required("radius", "add 'radius: <value>' (m)");
          p.radius = expr(r, map.element(), "'radius'");
          if (values_.value(p.radius) <= 0)
            throw UserError(
                loc(r), map.element(), "radius must be positive at the defaults",
                "use side: left/right to change the winding instead of a negative radius");
          m_.pulleys.push_back(p);
        });
  }

  // ---- cables ---------------------------------------------------------------------------------
  void read_cables() {
    read_list("cables", "cable", kCableKeys, [this](const MapReader& map, const std::string& name) {
      Cable c;
      c.name = name;
      c.loc = map.loc();
      const YAML::Node path =
          map.required("path", "add 'path:' from an attachment over pulleys to an attachment");
      expect_sequence(path, file(), map.element(), "'path'",
                      "write the path as a list: [{attach: ...}, {pulley: ..., side: ...}, ...]");
      if (path.size() < 2)
        throw UserError(loc(path), map.element(), "a cable path needs at least two elements",
                        "start and end the path with an attachment ('attach:' or 'point:')");
      for (size_t i = 0; i < path.size(); ++i) c.path.push_back(read_path_element(path[i], i, map));
      check_path(c, map.element());
      if (map.has("model")) read_cable_model(map.get("model"), map.element(), c);
      m_.cables.push_back(c);
    });
  }

  PathElement read_path_element(const YAML::Node& node, size_t index, const MapReader& cable) {
    const std::string element = cable.element();
    MapReader map(node, file(), element, kPathKeys, "a path element");
    const int kinds = map.has("attach") + map.has("point") + map.has("pulley");
    if (kinds != 1)
      throw UserError(map.loc(), element,
                      "path element " + std::to_string(index + 1) +
                          " must have exactly one of 'attach', 'point' or 'pulley'",
                      "write {attach: <body>, at: [x, y]}, {point: <name>} or "
                      "{pulley: <name>, side: left|right}");
    PathElement e;
    e.loc = map.loc();
    if (map.has("side") && !map.has("pulley"))
      throw UserError(loc(map.get("side")), element, "'side' belongs to pulley wraps only",
                      "remove 'side' or make the element {pulley: <name>, side: left|right}");
    if (map.has("at") && !map.has("attach"))
      throw UserError(loc(map.get("at")), element, "'at' belongs to 'attach' elements only",
                      "a named point already has its position; write {attach: <body>, at: ...}");
    if (map.has("attach")) {
      e.body = body_id(map.get("attach"), element, "attach");
      e.at = vec_or_origin(map, "at");
    } else if (map.has("point")) {
      const Point& p = point(map.get("point"), element);
      e.body = p.body;
      e.at = p.at;
      e.point = p.name;
    } else {
      e.kind = PathElement::Kind::Wrap;
      const YAML::Node pn = map.get("pulley");
      const std::string name = read_string(pn, file(), element, "pulley");
      e.pulley = m_.find_pulley(name);
      std::vector<std::string> names;
      for (const Pulley& p : m_.pulleys) names.push_back(p.name);
      if (e.pulley < 0)
        throw UserError(loc(pn), element, "pulley '" + name + "' not found",
                        did_you_mean(name, names) +
                            "declare it under 'pulleys:' or fix the name (known: " +
                            list_names(m_.pulleys, [](const Pulley& p) { return p.name; }) + ")");
      if (!map.has("side"))
        throw UserError(map.loc(), element, "wrap of pulley '" + name + "' has no 'side'",
                        "add side: left or side: right (the side of the pulley centre the cable "
                        "passes, looking along the cable)");
      const YAML::Node sn = map.get("side");
      const std::string side = read_string(sn, file(), element, "side");
      if (side != "left" && side != "right")
        throw UserError(loc(sn), element, "unknown side '" + side + "'", "use left or right");
      e.side = side == "left" ? Side::Left : Side::Right;
    }
    return e;
  }

  void check_path(const Cable& c, const std::string& element) const {
    const auto& path = c.path;
    if (path.front().kind != PathElement::Kind::Attach)
      throw UserError(path.front().loc, element, "a cable path must start with an attachment",
                      "begin with {attach: <body>, at: [x, y]} or {point: <name>}");
    if (path.back().kind != PathElement::Kind::Attach)
      throw UserError(path.back().loc, element, "a cable path must end with an attachment",
                      "end with {attach: <body>, at: [x, y]} or {point: <name>}");
    size_t from = 0;  // the attachment before the current stretch of wraps
    for (size_t i = 1; i < path.size(); ++i) {
      if (path[i].kind == PathElement::Kind::Attach) {
        from = i;
        continue;
      }
      if (path[i - 1].kind == PathElement::Kind::Wrap && path[i - 1].pulley == path[i].pulley)
        throw UserError(
            path[i].loc, element,
            "pulley '" + m_.pulleys[path[i].pulley].name + "' is wrapped twice in a row",
            "merge the two wraps into one; a single wrap may exceed half a turn");
      size_t to = i + 1;
      while (path[to].kind != PathElement::Kind::Attach) ++to;
      check_wrap_on_path(path[i], path[from].body, path[to].body, element);
    }
  }

  // A stretch of cable between two attachments spans the joints on the tree path between
  // their bodies; a pulley on any other body cannot be on its way.
  void check_wrap_on_path(const PathElement& wrap, int a, int b, const std::string& element) const {
    const std::vector<int> span = tree_path(a, b);
    const Pulley& p = m_.pulleys[wrap.pulley];
    if (std::find(span.begin(), span.end(), p.body) != span.end()) return;
    throw UserError(wrap.loc, element,
                    "cable path through a pulley on an unrelated body: pulley '" + p.name +
                        "' is on body '" + m_.bodies[p.body].name + "', which is not between '" +
                        m_.bodies[a].name + "' and '" + m_.bodies[b].name + "' in the body tree",
                    "the cable can only wrap pulleys on the bodies it spans: " +
                        list_names(span, [this](int id) { return m_.bodies[id].name; }));
  }

  // bodies on the tree path from a to b, both included, in order
  std::vector<int> tree_path(int a, int b) const {
    auto ancestors = [this](int id) {
      std::vector<int> up{id};
      while (id != 0) up.push_back(id = m_.bodies[id].joint.parent);
      return up;
    };
    std::vector<int> up_a = ancestors(a), up_b = ancestors(b);
    while (up_a.size() > 1 && up_b.size() > 1 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2]) {
      up_a.pop_back();
      up_b.pop_back();
    }
    up_b.pop_back();  // the common ancestor is the last entry of up_a
    up_a.insert(up_a.end(), up_b.rbegin(), up_b.rend());
    return up_a;
  }

  void read_cable_model(const YAML::Node& node, const std::string& element, Cable& c) {
    if (node.IsScalar() && node.Scalar() == "inextensible") return;
    if (node.IsScalar() && node.Scalar() == "elastic")
      throw UserError(loc(node), element, "elastic cable without stiffness and rest length",
                      kCableModelHint);
    if (!node.IsMap())
      throw UserError(loc(node), element, "unknown cable model " + describe(node), kCableModelHint);
    MapReader model(node, file(), element, {"elastic"}, "'model'");
    MapReader elastic(model.required("elastic", kCableModelHint), file(), element, kElasticKeys,
                      "'elastic'");
    c.model = CableModel::Elastic;
    const YAML::Node k =
        elastic.required("stiffness", "add 'stiffness: <N/m>' to the elastic model");
    c.stiffness = expr(k, element, "'stiffness'");
    if (values_.value(c.stiffness) <= 0)
      throw UserError(loc(k), element, "stiffness must be positive at the defaults",
                      "a stiffness is > 0 N/m; use an inextensible cable for a rigid one");
    const YAML::Node l =
        elastic.required("rest_length", "add 'rest_length: <m>', the unloaded length");
    c.rest_length = expr(l, element, "'rest_length'");
    if (values_.value(c.rest_length) < 0)
      throw UserError(loc(l), element, "negative rest length", "a rest length is >= 0 m");
    if (elastic.has("tension_only"))
      c.tension_only = read_bool(elastic.get("tension_only"), file(), element, "'tension_only'");
  }

  // ---- springs --------------------------------------------------------------------------------
  void read_springs() {
    read_list(
        "springs", "spring", kSpringKeys, [this](const MapReader& map, const std::string& name) {
          Spring s;
          s.name = name;
          s.loc = map.loc();
          s.from = read_point_ref(map.required("from",
                                               "add 'from: {point: <name>}' or "
                                               "'from: {body: <name>, at: [x, y]}'"),
                                  map.element());
          const YAML::Node to = map.required("to",
                                             "add 'to: {point: <name>}' or "
                                             "'to: {body: <name>, at: [x, y]}'");
          s.to = read_point_ref(to, map.element());
          if (same_point(s.from, s.to))
            throw UserError(loc(to), map.element(), "both ends of the spring are the same point",
                            "a spring connects two different points");
          const YAML::Node k = map.required("stiffness", "add 'stiffness: <N/m>'");
          s.stiffness = expr(k, map.element(), "'stiffness'");
          if (values_.value(s.stiffness) <= 0)
            throw UserError(loc(k), map.element(), "stiffness must be positive at the defaults",
                            "a stiffness is > 0 N/m");
          s.rest_length = expr_or_zero(map, "rest_length");
          if (values_.value(s.rest_length) < 0)
            throw UserError(loc(map.get("rest_length")), map.element(), "negative rest length",
                            "a rest length is >= 0 m");
          m_.springs.push_back(s);
        });
  }

  PointRef read_point_ref(const YAML::Node& node, const std::string& element) {
    MapReader map(node, file(), element, kPointRefKeys, "a spring end");
    PointRef r;
    r.loc = map.loc();
    if (map.has("point") == map.has("body"))
      throw UserError(map.loc(), element, "a spring end needs exactly one of 'point' or 'body'",
                      "write {point: <name>} or {body: <name>, at: [x, y]}");
    if (map.has("point")) {
      if (map.has("at"))
        throw UserError(loc(map.get("at")), element, "'at' belongs to 'body' ends only",
                        "a named point already has its position");
      const Point& p = point(map.get("point"), element);
      r.body = p.body;
      r.at = p.at;
      r.point = p.name;
      return r;
    }
    r.body = body_id(map.get("body"), element, "body");
    r.at = vec_or_origin(map, "at");
    return r;
  }

  bool same_point(const PointRef& a, const PointRef& b) const {
    if (!a.point.empty() && a.point == b.point) return true;
    if (a.body != b.body) return false;
    for (size_t k = 0; k < a.at.size(); ++k)
      if (values_.value(a.at[k]) != values_.value(b.at[k])) return false;
    return true;
  }

  // ---- reference configuration and support ---------------------------------------------------
  void read_reference_q() {
    m_.reference_q.assign(m_.coords.size(), 0.0);
    if (!top_.has("reference_q")) return;
    const YAML::Node node = top_.get("reference_q");
    const std::string names = list_names(m_.coords, [](const Coordinate& c) { return c.name; });
    expect_sequence(node, file(), "", "'reference_q'", "write one value per coordinate: " + names);
    if (node.size() != m_.coords.size())
      throw UserError(loc(node), "",
                      "'reference_q' has " + std::to_string(node.size()) + " entries" +
                          " but the model has " + plural(m_.coords.size(), "coordinate"),
                      "write one value per coordinate, in order: " + names);
    for (size_t i = 0; i < node.size(); ++i)
      m_.reference_q[i] = values_.value(expr(node[i], "", "'reference_q'"));
  }

  void read_support() {
    if (!top_.has("support")) return;
    const YAML::Node node = top_.get("support");
    if (dim() != 2)
      throw UserError(loc(node), "", "'support' is only defined for planar models",
                      "remove it, or set planar: true");
    Vec s = values_.vec(node, 2, "", "'support'");
    if (values_.value(s[0]) > values_.value(s[1]))
      throw UserError(loc(node), "", "'support' must be [x_min, x_max] with x_min <= x_max",
                      "swap the two entries");
    m_.support_x = s;
  }

  const SpecDoc& doc_;
  const LoadOptions& options_;
  MapReader top_;
  ExprScope scope_;
  GiNaC::exmap defaults_;  // parameter symbol -> numeric default, for checks at the defaults
  ValueReader values_;
  std::vector<BodyDraft> drafts_;                       // in spec order
  std::map<std::string, std::string> coordinate_body_;  // joint coordinate -> body name
  Mechanism m_;
};

}  // namespace

Mechanism parse_mechanism(const std::string& yaml_text, const std::string& file_name,
                          const LoadOptions& options) {
  return Resolver(parse_spec_doc(yaml_text, file_name), options).run();
}

Mechanism load_mechanism(const std::string& path, const LoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw UserError(SourceLoc{path, 0, 0}, "", "cannot open the spec file", "check the path");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_mechanism(text.str(), path, options);
}

}  // namespace sinew
