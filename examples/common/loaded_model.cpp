#include "examples/common/loaded_model.h"

#include <cmath>

#include <stdexcept>

#include "compiler/mechanism/resolve.h"
#include "compiler/open_model.h"
#include "generated/registry.h"

namespace sinew {

Eigen::VectorXd LoadedModel::defaults() const {
  const std::vector<double>& d = kernels->p_defaults();
  return Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
}

Eigen::VectorXd LoadedModel::with(Eigen::VectorXd p, const std::string& name,
                                  double value) const {
  p[param(name)] = value;
  return p;
}

int LoadedModel::param(const std::string& name) const {
  const int j = kernels->find_param(name);
  if (j < 0)
    throw std::invalid_argument("model '" + kernels->name() + "' has no parameter '" + name +
                                "' (parameters: " + join_names(kernels->p_names()) + ")");
  return j;
}

LoadedModel load_model(const std::string& path, bool prefer_linked) {
  LoadedModel m;
  m.mech = std::make_unique<Mechanism>(load_mechanism(path));
  OpenOptions opt;
  if (prefer_linked) opt.linked = linked_model;
  m.kernels = open_model(*m.mech, opt);
  // the static view is planar (its com is 2 x 1); spatial models go without it
  if (m.kernels->description().dim == 2)
    m.statics = std::make_unique<StaticModel>(
        *m.kernels, add_joint_ranges(static_model_info(*m.kernels), *m.mech));
  return m;
}

namespace {

Eigen::MatrixXd eval(const KernelModel& k, const std::string& name, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& p) {
  const int id = k.find(name);
  if (id < 0) return {};
  const KernelShape s = k.shape(id);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(s.rows, s.cols);
  k.eval(id, q.data(), nullptr, p.data(), out.data());
  return out;
}

nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    a.push_back(row);
  }
  return a;
}

}  // namespace

nlohmann::json pose_json(const LoadedModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& p,
                         const std::string& label, const std::string& style) {
  const Mechanism& mech = *m.mech;
  const KernelModel& k = *m.kernels;
  const Eigen::MatrixXd joints = eval(k, "joint_positions", q, p);  // bodies 1.. origins
  const Eigen::MatrixXd points = eval(k, "point_positions", q, p);
  auto origin = [&](int body) -> Eigen::Vector2d {
    if (body == 0) return Eigen::Vector2d::Zero();
    return joints.row(body - 1).transpose();
  };
  // bones: each body's origin to its children's origins and to its named points
  nlohmann::json lines = nlohmann::json::array();
  for (const Body& b : mech.bodies) {
    if (b.id == 0) continue;
    const Eigen::Vector2d a = origin(b.joint.parent), c = origin(b.id);
    if (b.joint.parent != 0) lines.push_back({a.x(), a.y(), c.x(), c.y()});
  }
  for (size_t i = 0; i < mech.points.size(); ++i) {
    const Eigen::Vector2d a = origin(mech.points[i].body);
    lines.push_back({a.x(), a.y(), points(i, 0), points(i, 1)});
  }
  nlohmann::json pose = {{"label", label}, {"style", style}, {"lines", lines},
                         {"joints", rows(joints)}};
  if (k.find("pulley_centers") >= 0) {
    // a pulley swept down to radius 0 (a plain point) is not drawn
    const Eigen::MatrixXd c = eval(k, "pulley_centers", q, p);
    nlohmann::json pulleys = nlohmann::json::array();
    for (Eigen::Index i = 0; i < c.rows(); ++i)
      if (c(i, 2) > 0) pulleys.push_back({c(i, 0), c(i, 1), c(i, 2)});
    pose["pulleys"] = pulleys;
  }
  if (k.find("cable_segments") >= 0) {
    const Eigen::MatrixXd seg = eval(k, "cable_segments", q, p);
    const Eigen::MatrixXd centres = eval(k, "pulley_centers", q, p);
    pose["cable_segments"] = rows(seg);
    // wrap arcs between the end of the piece arriving at a pulley and the start of the one
    // leaving it; counter-clockwise from theta0 to theta1 (docs/figures.md)
    nlohmann::json arcs = nlohmann::json::array();
    int row = 0;
    for (const Cable& c : mech.cables) {
      for (size_t e = 1; e + 1 < c.path.size(); ++e) {
        const PathElement& pe = c.path[e];
        if (pe.kind != PathElement::Kind::Wrap || centres(pe.pulley, 2) <= 0) continue;
        const Eigen::Vector2d ctr = centres.row(pe.pulley).head<2>().transpose();
        const Eigen::Vector2d in = seg.row(row + e - 1).segment<2>(2).transpose() - ctr;
        const Eigen::Vector2d out = seg.row(row + e).head<2>().transpose() - ctr;
        double a = std::atan2(in.y(), in.x()), b = std::atan2(out.y(), out.x());
        if (pe.side == Side::Left) std::swap(a, b);  // clockwise wrap
        arcs.push_back({ctr.x(), ctr.y(), centres(pe.pulley, 2), a, b});
      }
      row += static_cast<int>(c.path.size()) - 1;
    }
    pose["cable_arcs"] = arcs;
  }
  const Eigen::Vector2d com = m.statics->com(q, p);
  pose["com"] = {com.x(), com.y()};
  if (const auto support = m.statics->support(p)) pose["support"] = {(*support)[0], (*support)[1]};
  return pose;
}

}  // namespace sinew
