// resolve, cables: pulleys, cable paths (attachments, eyelets, wraps) and their models, and
// linear springs between two points.
#include <algorithm>

#include "compiler/mechanism/resolver.h"
#include "compiler/spec/suggest.h"

namespace sinew::detail {
namespace {

const std::vector<std::string> kPulleyKeys = {"name", "body", "center", "radius"};
const std::vector<std::string> kCableKeys = {"name", "path", "model"};
const std::vector<std::string> kPathKeys = {"attach", "at", "point", "pulley", "side", "wrap"};
const std::vector<std::string> kElasticKeys = {"stiffness", "rest_length", "tension_only"};
const std::vector<std::string> kSpringKeys = {"name", "from", "to", "stiffness", "rest_length"};

const char* kCableModelHint =
    "write model: inextensible, or model: {elastic: {stiffness: K, rest_length: l_v}}";

}  // namespace

// ---- pulleys --------------------------------------------------------------------------------
void Resolver::read_pulleys() {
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
void Resolver::read_cables() {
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

PathElement Resolver::read_path_element(const YAML::Node& node, size_t index,
                                        const MapReader& cable) {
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
  if (map.has("wrap") && !map.has("pulley"))
    throw UserError(loc(map.get("wrap")), element, "'wrap' belongs to pulley wraps only",
                    "remove 'wrap' or make the element {pulley: <name>, side: left|right, "
                    "wrap: when_touching|always}");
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
    if (map.has("wrap")) {
      const YAML::Node wn = map.get("wrap");
      const std::string wrap = read_string(wn, file(), element, "wrap");
      if (wrap != "when_touching" && wrap != "always")
        throw UserError(loc(wn), element, "unknown wrap '" + wrap + "'",
                        "use when_touching (the cable leaves the pulley when its wrap angle "
                        "is not positive; the default) or always (it follows the arc for any "
                        "wrap angle)");
      e.wrap = wrap == "always" ? WrapMode::Always : WrapMode::WhenTouching;
    }
  }
  return e;
}

void Resolver::check_path(const Cable& c, const std::string& element) const {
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
      throw UserError(path[i].loc, element,
                      "pulley '" + m_.pulleys[path[i].pulley].name + "' is wrapped twice in a row",
                      "merge the two wraps into one; a single wrap may exceed half a turn");
    size_t to = i + 1;
    while (path[to].kind != PathElement::Kind::Attach) ++to;
    check_wrap_on_path(path[i], path[from].body, path[to].body, element);
  }
}

// A stretch of cable between two attachments spans the joints on the tree path between
// their bodies; a pulley on any other body cannot be on its way.
void Resolver::check_wrap_on_path(const PathElement& wrap, int a, int b,
                                  const std::string& element) const {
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

void Resolver::read_cable_model(const YAML::Node& node, const std::string& element, Cable& c) {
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
  const YAML::Node k = elastic.required("stiffness", "add 'stiffness: <N/m>' to the elastic model");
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
void Resolver::read_springs() {
  read_list(
      "springs", "spring", kSpringKeys, [this](const MapReader& map, const std::string& name) {
        Spring s;
        s.name = name;
        s.loc = map.loc();
        s.from = read_point_ref(map.required("from",
                                             "add 'from: {point: <name>}' or "
                                             "'from: {body: <name>, at: [x, y]}'"),
                                map.element(), "spring end");
        const YAML::Node to = map.required("to",
                                           "add 'to: {point: <name>}' or "
                                           "'to: {body: <name>, at: [x, y]}'");
        s.to = read_point_ref(to, map.element(), "spring end");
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

}  // namespace sinew::detail
