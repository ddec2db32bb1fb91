// resolve, bodies: names and parents (pass 1, before the parameters), the tree order, named
// points, mass, centre of mass and inertia (pass 2). Joints are in resolve_joints.cpp.
#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include "compiler/mechanism/resolver.h"
#include "compiler/spec/suggest.h"

namespace sinew::detail {
namespace {

const std::vector<std::string> kBodyKeys = {"name", "parent",  "joint", "mass",
                                            "com",  "inertia", "points"};
const std::vector<std::string> kInertiaKeys = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};

using Mat3 = double[3][3];

// Sylvester's test for semi-definiteness needs every principal minor, not only the leading
// ones; `tol` is an absolute tolerance on the entries
bool semi_definite(const Mat3& v, double tol) {
  const double scale = tol * 1e12;
  auto minor2 = [&](int a, int b) { return v[a][a] * v[b][b] - v[a][b] * v[b][a]; };
  const double det = v[0][0] * minor2(1, 2) - v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
                     v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
  return v[0][0] >= -tol && v[1][1] >= -tol && v[2][2] >= -tol && minor2(0, 1) >= -tol * scale &&
         minor2(0, 2) >= -tol * scale && minor2(1, 2) >= -tol * scale &&
         det >= -tol * scale * scale;
}

}  // namespace

// ---- pass 1: names, parents and joint coordinates -------------------------------------------
void Resolver::scan_bodies() {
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
    BodyDraft d{map, open_joint(map), name, parent};
    scan_joint(d, joint_names);
    drafts_.push_back(d);
  }
}

// ---- points -----------------------------------------------------------------------------------
void Resolver::read_points(const YAML::Node& node, int body, const std::string& element) {
  for (const MapEntry& e : map_entries(node, file(), element, "'points'")) {
    if (!is_identifier(e.key))
      throw UserError(loc(e.key_node), element, "point name '" + e.key + "' is not a C identifier",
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

void Resolver::read_ground() {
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

// ---- pass 2: tree order, then geometry and inertia -------------------------------------------
void Resolver::sort_bodies() {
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

int Resolver::find_draft(const std::string& name) const {
  for (size_t i = 0; i < drafts_.size(); ++i)
    if (drafts_[i].name == name) return static_cast<int>(i);
  return -1;
}

// Every unsorted body hangs from another unsorted body, so following parents from the first
// one in spec order must run into a cycle.
void Resolver::report_cycle() const {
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
                  "parent (closed loops are declared separately, under 'loops:')");
}

void Resolver::read_bodies() {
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

// Planar: the scalar izz about the centre of mass. Spatial: [ixx, iyy, izz], a 3x3 list or
// {ixx, iyy, izz, ixy, ixz, iyz}, about the centre of mass in body axes.
GiNaC::matrix Resolver::read_inertia(const MapReader& map) {
  const YAML::Node node = map.get("inertia");
  const std::string& element = map.element();
  if (dim() == 2) {
    GiNaC::matrix izz(1, 1);
    if (!node.IsDefined()) return izz;
    if (!node.IsScalar())
      throw UserError(loc(node), element,
                      "planar 'inertia' is the scalar izz, found " + describe(node),
                      "the model is planar: write the moment of inertia about the centre of mass "
                      "(kg m^2), e.g. inertia: 1e-5");
    izz(0, 0) = expr(node, element, "'inertia'");
    if (values_.value(izz(0, 0)) < 0)
      throw UserError(loc(node), element, "negative inertia",
                      "the planar inertia izz about the centre of mass is >= 0 kg m^2");
    return izz;
  }
  if (!node.IsDefined()) return GiNaC::matrix(3, 3);
  const GiNaC::matrix I = read_inertia_entries(node, element);
  check_inertia(I, node, element);
  return I;
}

GiNaC::matrix Resolver::read_inertia_entries(const YAML::Node& node, const std::string& element) {
  GiNaC::matrix I(3, 3);
  const char* shape_hint =
      "write [ixx, iyy, izz], a 3x3 list [[ixx, ixy, ixz], ...] or "
      "{ixx: .., iyy: .., izz: .., ixy: .., ixz: .., iyz: ..}";
  if (node.IsMap()) {
    // products of inertia are the off-diagonal entries of the matrix (-sum m x y), as in URDF
    MapReader map(node, file(), element, kInertiaKeys, "'inertia'");
    for (unsigned k = 0; k < 3; ++k) {
      const std::string key = kInertiaKeys[k];
      I(k, k) = expr(map.required(key,
                                  "give all three moments ixx, iyy, izz (kg m^2); the "
                                  "products ixy, ixz, iyz default to 0"),
                     element, "'" + key + "'");
    }
    const unsigned rows[] = {0, 0, 1}, cols[] = {1, 2, 2};
    for (unsigned k = 0; k < 3; ++k) {
      const GiNaC::ex v = expr_or_zero(map, kInertiaKeys[3 + k]);
      I(rows[k], cols[k]) = I(cols[k], rows[k]) = v;
    }
    return I;
  }
  if (!node.IsSequence() || node.size() != 3)
    throw UserError(loc(node), element,
                    "spatial 'inertia' must be [ixx, iyy, izz], a 3x3 list or a mapping, found " +
                        describe(node),
                    shape_hint);
  const bool full = node[0].IsSequence();
  for (size_t r = 0; r < 3; ++r) {
    if (!full) {
      I(r, r) = expr(node[r], element, "'inertia'");
      continue;
    }
    if (!node[r].IsSequence() || node[r].size() != 3)
      throw UserError(loc(node[r]), element,
                      "row " + std::to_string(r + 1) + " of 'inertia' must have 3 entries",
                      shape_hint);
    for (size_t c = 0; c < 3; ++c) I(r, c) = expr(node[r][c], element, "'inertia'");
  }
  return I;
}

// A rigid body's inertia about its centre of mass is symmetric and positive semi-definite,
// and so is its second moment of mass tr(I)/2 E - I (which is the triangle inequality
// ixx + iyy >= izz and its permutations, in any axes).
void Resolver::check_inertia(const GiNaC::matrix& I, const YAML::Node& node,
                             const std::string& element) {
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

}  // namespace sinew::detail
