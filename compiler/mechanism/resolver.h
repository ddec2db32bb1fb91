// Internal to the spec front end: the Resolver that turns a SpecDoc into a Mechanism. Its
// phases live in one file per spec section (resolve.cpp: header, parameters, shared
// lookups; resolve_bodies.cpp; resolve_joints.cpp; resolve_cables.cpp; resolve_loops.cpp).
// Users include compiler/mechanism/resolve.h instead.
//
// Names become ids here, once; every check that needs the whole spec (parents, cycles,
// cable paths, loops) happens here, so later stages can trust the Mechanism. The phases run
// in an order chosen so that every name an error message could mention is already known
// when the error is detected.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compiler/mechanism/expr.h"
#include "compiler/mechanism/resolve.h"
#include "compiler/spec/node_reader.h"
#include "compiler/spec/spec_doc.h"
#include "compiler/spec/value_reader.h"

namespace sinew::detail {

// "body 'tibia'"
std::string quoted(const std::string& kind, const std::string& name);
// "body 'tibia'" when the entry has a usable name, else "body #3": errors found while
// opening the mapping (duplicate or unknown keys) still say which entry they are in
std::string entry_element(const YAML::Node& node, const std::string& kind, size_t index);
// "1 coordinate", "3 coordinates"
std::string plural(size_t n, const std::string& word);

// "a, b, c" (or "none") of name(item) over items
template <class Range, class Name>
std::string list_names(const Range& items, Name name) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ", ") + name(item);
  return s.empty() ? "none" : s;
}

// What pass 1 learns about a body before the parameters exist: its name, parent and the
// names of its joint's coordinates (a parameter may not shadow them).
struct BodyDraft {
  MapReader map;
  MapReader joint;
  std::string name;
  YAML::Node parent_node;
  JointType type = JointType::Revolute;
  std::vector<std::string> coord_names{};  // joint_dofs(type) names, in coordinate order
  std::vector<YAML::Node> coord_nodes{};   // where each name was written (or the joint name)
  int parent = -1;                         // spec index of the parent; -1 is ground
  int id = 0;                              // Mechanism body id after sorting
};

class Resolver {
 public:
  Resolver(const SpecDoc& doc, const LoadOptions& options);
  Mechanism run();

 private:
  // ---- shared helpers (resolve.cpp) ----
  const std::string& file() const { return doc_.file; }
  SourceLoc loc(const YAML::Node& node) const { return loc_of(node, doc_.file); }
  size_t dim() const { return static_cast<size_t>(m_.dim); }
  GiNaC::ex expr(const YAML::Node& node, const std::string& element, const std::string& what) {
    return values_.expr(node, element, what);
  }
  Vec vec(const YAML::Node& node, const std::string& element, const std::string& what) {
    return values_.vec(node, dim(), element, what);
  }
  Vec vec_or_origin(const MapReader& map, const std::string& key);
  GiNaC::ex expr_or_zero(const MapReader& map, const std::string& key);
  Vec zeros() const { return Vec(dim(), GiNaC::ex(0)); }
  Vec default_gravity() const;
  bool has_section(const std::string& key) const;
  std::string read_text(const YAML::Node& node, const std::string& element,
                        const std::string& what) const;
  int body_id(const YAML::Node& node, const std::string& element, const std::string& what);
  const Point& point(const YAML::Node& node, const std::string& element);
  // {point: p} or {body: b, at: [..]}; `what` names it in messages ("spring end")
  PointRef read_point_ref(const YAML::Node& node, const std::string& element,
                          const std::string& what);
  // the same keys read from an already opened mapping (a contact entry)
  PointRef point_ref_in(const MapReader& map, const std::string& what);
  void add_polar(const YAML::Node& node, const std::string& element, PointRef& r);
  bool same_point(const PointRef& a, const PointRef& b) const;
  std::vector<int> ancestors(int body) const;  // body, its parent, ..., 0
  std::vector<int> tree_path(int a, int b) const;
  std::vector<std::string> body_list() const;
  std::string body_names() const;

  // A list of named objects: a sequence of mappings, each with a unique `name`.
  template <class F>
  void read_list(const std::string& key, const std::string& kind,
                 const std::vector<std::string>& keys, F read_one);

  void read_header();
  void read_parameters();
  void read_parameter(const MapEntry& e);
  void read_reference_q();
  void read_support();

  // ---- bodies (resolve_bodies.cpp) ----
  void scan_bodies();
  void read_points(const YAML::Node& node, int body, const std::string& element);
  void read_ground();
  void sort_bodies();
  int find_draft(const std::string& name) const;
  [[noreturn]] void report_cycle() const;
  void read_bodies();
  GiNaC::matrix read_inertia(const MapReader& map);
  GiNaC::matrix read_inertia_entries(const YAML::Node& node, const std::string& element);
  void check_inertia(const GiNaC::matrix& I, const YAML::Node& node, const std::string& element);

  // ---- joints, coordinates, actuators (resolve_joints.cpp) ----
  MapReader open_joint(const MapReader& body) const;  // the body's 'joint:' mapping
  void scan_joint(BodyDraft& d, std::set<std::string>& joint_names);
  void read_joint_range(const MapReader& jm, const Joint& j);
  void read_joint_stops(const MapReader& jm, const Joint& j);  // 'stops:', after the range
  JointType joint_type(const MapReader& joint) const;
  Joint read_joint(const BodyDraft& d);
  Vec read_axis(const MapReader& jm, JointType type);
  void check_unit(const Vec& axis, const YAML::Node& node, const std::string& element,
                  const std::string& what);
  GiNaC::matrix read_rotation(const YAML::Node& node, const std::string& element);
  void read_joint_actuation(const MapReader& jm, const Joint& j);
  void read_joint_program(const MapReader& jm, const Joint& j);  // 'prescribed:'
  void check_prescribed() const;
  void read_actuators();

  // ---- pulleys, cables, springs (resolve_cables.cpp) ----
  void read_pulleys();
  void read_cables();
  PathElement read_path_element(const YAML::Node& node, size_t index, const MapReader& cable);
  void check_path(const Cable& c, const std::string& element) const;
  void check_wrap_on_path(const PathElement& wrap, int a, int b, const std::string& element) const;
  void read_cable_model(const YAML::Node& node, const std::string& element, Cable& c);
  void read_springs();

  // ---- loops and contacts (resolve_loops.cpp) ----
  void read_loops();
  void check_loop_can_move(const Loop& l, const YAML::Node& node, const std::string& element);
  void read_contacts();

  // ---- linear motors (resolve_motors.cpp) ----
  void read_motors();

  const SpecDoc& doc_;
  const LoadOptions& options_;
  MapReader top_;
  ExprScope scope_;
  GiNaC::exmap defaults_;  // parameter symbol -> numeric default, for checks at the defaults
  ValueReader values_;
  std::vector<BodyDraft> drafts_;                       // in spec order
  std::map<std::string, std::string> coordinate_body_;  // coordinate name -> body name
  std::map<int, SourceLoc> actuated_at_;
  std::optional<SourceLoc> prescribed_at_;  // the first 'prescribed:' of the spec  // coordinate -> the joint's 'actuated' that set it
  Mechanism m_;
};

template <class F>
void Resolver::read_list(const std::string& key, const std::string& kind,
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

}  // namespace sinew::detail
