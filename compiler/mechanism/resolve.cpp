// resolve: SpecDoc (raw YAML) -> Mechanism. This file holds the entry points, the order of
// the phases, the header keys, parameters and the lookups every section shares; the
// sections themselves are in resolve_*.cpp (see resolver.h).
#include "compiler/mechanism/resolve.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "compiler/mechanism/resolver.h"
#include "compiler/spec/suggest.h"
#include "runtime/spec_hash.h"

namespace sinew {
namespace detail {
namespace {

const std::vector<std::string> kTopKeys = {
    "model",  "planar",  "gravity", "reference_q", "support", "parameters", "ground",
    "bodies", "pulleys", "cables",  "springs",     "loops",   "contacts",   "actuators",
    "motors"};
const std::vector<std::string> kParamKeys = {"value", "symbolic", "unit", "doc"};
const std::vector<std::string> kPointRefKeys = {"point", "body", "at", "polar"};

}  // namespace

std::string quoted(const std::string& kind, const std::string& name) {
  return kind + " '" + name + "'";
}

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

Resolver::Resolver(const SpecDoc& doc, const LoadOptions& options)
    : doc_(doc),
      options_(options),
      top_(doc.root, doc.file, "", kTopKeys, "the spec"),
      values_(doc.file, scope_, defaults_) {}

Mechanism Resolver::run() {
  read_header();
  scan_bodies();
  read_parameters();
  m_.gravity = top_.has("gravity") ? vec(top_.get("gravity"), "", "'gravity'") : default_gravity();
  read_ground();
  sort_bodies();
  read_bodies();
  read_pulleys();
  read_cables();
  read_springs();
  read_loops();
  read_contacts();
  read_actuators();
  check_prescribed();
  read_motors();
  read_reference_q();
  read_support();
  return std::move(m_);
}

Vec Resolver::vec_or_origin(const MapReader& map, const std::string& key) {
  return map.has(key) ? vec(map.get(key), map.element(), "'" + key + "'") : zeros();
}

GiNaC::ex Resolver::expr_or_zero(const MapReader& map, const std::string& key) {
  return map.has(key) ? expr(map.get(key), map.element(), "'" + key + "'") : GiNaC::ex(0);
}

Vec Resolver::default_gravity() const {
  Vec g = zeros();
  g.back() = number_ex(-9.81);
  return g;
}

// an optional section left empty ("pulleys:" with everything below commented out) is the
// same as no section
bool Resolver::has_section(const std::string& key) const {
  return top_.has(key) && !top_.get(key).IsNull();
}

std::string Resolver::read_text(const YAML::Node& node, const std::string& element,
                                const std::string& what) const {
  if (!node.IsScalar())
    throw UserError(loc(node), element, what + " must be text, found " + describe(node),
                    "write a single line of text, quoted if it contains ':' or '#'");
  return node.Scalar();
}

// ---- header ---------------------------------------------------------------------------------
void Resolver::read_header() {
  m_.file = file();
  m_.loc = loc(doc_.root);
  m_.name = read_name(top_.required("model",
                                    "add 'model: <name>' (a C identifier such as "
                                    "quail_leg); it names the generated files"),
                      file(), "", "model name");
  if (top_.has("planar")) m_.dim = read_bool(top_.get("planar"), file(), "", "'planar'") ? 2 : 3;
}

// ---- parameters -----------------------------------------------------------------------------
void Resolver::read_parameters() {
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

void Resolver::read_parameter(const MapEntry& e) {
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

// ---- bodies, points and pulleys by name -----------------------------------------------------
std::vector<std::string> Resolver::body_list() const {
  std::vector<std::string> names{"ground"};
  for (const BodyDraft& d : drafts_) names.push_back(d.name);
  return names;
}

std::string Resolver::body_names() const {
  return list_names(body_list(), [](const std::string& n) { return n; });
}

int Resolver::body_id(const YAML::Node& node, const std::string& element, const std::string& what) {
  const std::string name = read_string(node, file(), element, what);
  const int id = m_.find_body(name);
  if (id < 0)
    throw UserError(loc(node), element, "body '" + name + "' not found",
                    did_you_mean(name, body_list()) + "known bodies: " + body_names());
  return id;
}

const Point& Resolver::point(const YAML::Node& node, const std::string& element) {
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

PointRef Resolver::read_point_ref(const YAML::Node& node, const std::string& element,
                                  const std::string& what) {
  return point_ref_in(MapReader(node, file(), element, kPointRefKeys, "a " + what), what);
}

PointRef Resolver::point_ref_in(const MapReader& map, const std::string& what) {
  const std::string& element = map.element();
  PointRef r;
  r.loc = map.loc();
  if (map.has("point") == map.has("body"))
    throw UserError(map.loc(), element, "a " + what + " needs exactly one of 'point' or 'body'",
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
  if (map.has("polar")) add_polar(map.get("polar"), element, r);
  return r;
}

// polar: [distance, angle] from `at` (the origin by default), the angle counter-clockwise
// from the body's x axis: how a designer places an attachment around a joint centre
void Resolver::add_polar(const YAML::Node& node, const std::string& element, PointRef& r) {
  if (dim() != 2)
    throw UserError(loc(node), element, "'polar' is only defined in planar models",
                    "give the point in Cartesian form: at: [x, y, z]");
  expect_sequence(node, file(), element, "'polar'", "write polar: [distance, angle]");
  if (node.size() != 2)
    throw UserError(loc(node), element,
                    "'polar' has " + std::to_string(node.size()) +
                        (node.size() == 1 ? " entry" : " entries") + "; it needs 2",
                    "write polar: [distance, angle] (m, rad from the body's x axis)");
  const GiNaC::ex d = expr(node[0], element, "'polar' distance");
  const GiNaC::ex a = expr(node[1], element, "'polar' angle");
  if (values_.value(d) < 0)
    throw UserError(loc(node[0]), element, "negative 'polar' distance",
                    "a distance is >= 0; turn the angle by pi instead");
  r.at[0] += d * GiNaC::cos(a);
  r.at[1] += d * GiNaC::sin(a);
}

bool Resolver::same_point(const PointRef& a, const PointRef& b) const {
  if (!a.point.empty() && a.point == b.point) return true;
  if (a.body != b.body) return false;
  for (size_t k = 0; k < a.at.size(); ++k)
    if (values_.value(a.at[k]) != values_.value(b.at[k])) return false;
  return true;
}

std::vector<int> Resolver::ancestors(int body) const {
  std::vector<int> up{body};
  while (body != 0) up.push_back(body = m_.bodies[body].joint.parent);
  return up;
}

// bodies on the tree path from a to b, both included, in order
std::vector<int> Resolver::tree_path(int a, int b) const {
  std::vector<int> up_a = ancestors(a), up_b = ancestors(b);
  while (up_a.size() > 1 && up_b.size() > 1 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2]) {
    up_a.pop_back();
    up_b.pop_back();
  }
  up_b.pop_back();  // the common ancestor is the last entry of up_a
  up_a.insert(up_a.end(), up_b.rbegin(), up_b.rend());
  return up_a;
}

// ---- reference configuration and support ---------------------------------------------------
void Resolver::read_reference_q() {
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

void Resolver::read_support() {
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

}  // namespace detail

Mechanism parse_mechanism(const std::string& yaml_text, const std::string& file_name,
                          const LoadOptions& options) {
  Mechanism m = detail::Resolver(parse_spec_doc(yaml_text, file_name), options).run();
  std::uint64_t h = fnv1a64(yaml_text);
  for (const auto& [name, value] : options.set) {
    char v[32];
    std::snprintf(v, sizeof v, "%.17g", value);
    h = fnv1a64("\n--set " + name + "=" + v, h);
  }
  m.spec_hash = hex64(h);
  return m;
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
