// The `sinew` Python module (pybind11, NumPy arrays in and out; docs/library.md):
//   m = sinew.open_model("leg.yaml", set={"K": 2e4})
//   m.eval("mass_matrix", q, qd=None, p=None)    q (nq,) -> (rows, cols); q (N, nq) -> (N, rows,
//                                                cols), the states on threads, no Python loop
//   m.equilibrium(...), m.stability(q, ...), m.sweep(vary, ...), m.simulate(q0, times, ...),
//   m.verify(...): the program's analyses in-process, the document `sinew <command> --json`
//   prints as a dict (numbers arrays as NumPy arrays)
//   m.forward_dynamics(...), m.inverse_dynamics(...): dicts of arrays
// Errors raise sinew.UserError (a bad spec, name or size) or sinew.DomainError (a kernel has
// no value at the state), both sinew.Error, with the message the program prints.
// Only this file includes pybind11; the model behind it is python_model.h.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "python/python_model.h"

namespace py = pybind11;
using sinew::python::Error;
using sinew::python::KernelDesc;
using sinew::python::Model;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::object error_type;
py::object user_error_type;
py::object domain_error_type;

[[noreturn]] void user_error(const std::string& message) {
  throw Error(Error::Kind::User, "sinew: error: " + message);
}

// A JSON value as Python: objects to dicts, arrays of numbers to 1-D arrays (integer arrays
// when every number is an integer), arrays of equal-length arrays of numbers to 2-D float
// arrays, other arrays to lists, null to None.
py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    default: break;
  }
  auto numbers = [](const nlohmann::json& a) {
    if (!a.is_array() || a.empty()) return false;
    for (const auto& v : a)
      if (!v.is_number()) return false;
    return true;
  };
  if (numbers(j)) {  // integers stay integers (an order of coordinates, counts)
    bool integers = true;
    for (const auto& v : j) integers = integers && !v.is_number_float();
    if (integers) {
      py::array_t<long long> a(static_cast<py::ssize_t>(j.size()));
      for (size_t i = 0; i < j.size(); ++i) a.mutable_data()[i] = j[i].get<long long>();
      return std::move(a);
    }
    Array a(static_cast<py::ssize_t>(j.size()));
    for (size_t i = 0; i < j.size(); ++i) a.mutable_data()[i] = j[i].get<double>();
    return std::move(a);
  }
  bool matrix = !j.empty();
  for (const auto& row : j) matrix = matrix && numbers(row) && row.size() == j[0].size();
  if (matrix) {
    const size_t rows = j.size(), cols = j[0].size();
    Array a({rows, cols});
    for (size_t r = 0; r < rows; ++r)
      for (size_t c = 0; c < cols; ++c) a.mutable_data()[r * cols + c] = j[r][c].get<double>();
    return std::move(a);
  }
  py::list l;
  for (const auto& v : j) l.append(to_python(v));
  return std::move(l);
}

// A vector of n numbers from an array-like (None: fallback); UserError naming it otherwise.
std::vector<double> vector_arg(const py::object& o, int n, const char* what,
                               const std::vector<double>& fallback) {
  if (o.is_none()) return fallback;
  const Array a = Array::ensure(o);
  if (!a || a.ndim() != 1 || a.shape(0) != n)
    user_error(std::string(what) + ": give " + std::to_string(n) + " numbers (a 1-D array)");
  return {a.data(), a.data() + n};
}

// p: None (the model's p), an array of np numbers, or a dict {name: value} over the model's p.
std::vector<double> params_arg(const Model& m, const py::object& p) {
  if (py::isinstance<py::dict>(p)) return m.with_params(p.cast<std::map<std::string, double>>());
  return vector_arg(p, m.np(), "p", m.p());
}

std::vector<std::string> names_arg(const py::object& o) {
  if (o.is_none()) return {};
  if (py::isinstance<py::str>(o)) return {o.cast<std::string>()};
  return o.cast<std::vector<std::string>>();
}

// "NAME=VALUE" items of an option of the program (--cable, --stiffness) from a dict
std::vector<std::string> assignments(const py::object& d) {
  std::vector<std::string> items;
  if (d.is_none()) return items;
  for (const auto& [k, v] : d.cast<std::map<std::string, double>>())
    items.push_back(k + "=" + py::repr(py::float_(v)).cast<std::string>());
  return items;
}

std::string str_arg(const py::object& o) { return o.is_none() ? "" : o.cast<std::string>(); }

std::string csv(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + py::repr(py::float_(x)).cast<std::string>();
  return s;
}

py::array eval(const Model& m, const std::string& kernel, const py::object& q_in,
               const py::object& qd_in, const py::object& p_in, unsigned threads) {
  const int k = m.kernel(kernel);
  const KernelDesc& d = m.kernels()[k];
  const std::vector<double> p = params_arg(m, p_in);
  const Array q = Array::ensure(q_in);
  if (!q || (q.ndim() != 1 && q.ndim() != 2) || q.shape(q.ndim() - 1) != m.nq())
    user_error("q: give " + std::to_string(m.nq()) + " coordinates (" + [&] {
      std::string s;
      for (const auto& n : m.q_names()) s += (s.empty() ? "" : ", ") + n;
      return s;
    }() + "), or an (N, " + std::to_string(m.nq()) + ") array of states");
  Array qd;
  if (!qd_in.is_none()) {
    qd = Array::ensure(qd_in);
    if (!qd || qd.ndim() != q.ndim() || qd.shape(0) != q.shape(0) ||
        qd.shape(q.ndim() - 1) != m.nq())
      user_error("qd: give an array of the shape of q");
  }
  if (q.ndim() == 1) {
    Array out({d.rows, d.cols});
    // zero velocities where a velocity kernel gets none (like `sinew eval`)
    const std::vector<double> zeros(static_cast<size_t>(m.nq()), 0.0);
    const double* qdp = qd ? qd.data() : d.uses_qd ? zeros.data() : nullptr;
    m.eval(k, q.data(), qdp, p.data(), out.mutable_data());
    return std::move(out);
  }
  const size_t n = static_cast<size_t>(q.shape(0));
  std::vector<double> zeros;
  if (!qd && d.uses_qd) zeros.assign(n * static_cast<size_t>(m.nq()), 0.0);
  Array out({n, static_cast<size_t>(d.rows), static_cast<size_t>(d.cols)});
  const double* qdp = qd ? qd.data() : zeros.empty() ? nullptr : zeros.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release unlocked;
    m.eval_batch(k, n, q.data(), qdp, p.data(), o, threads);
  }
  return std::move(out);
}

}  // namespace

PYBIND11_MODULE(sinew, mod) {
  mod.doc() = "Sinew: models of mechanisms with cables, pulleys and closed loops (docs/library.md)";
  error_type = py::reinterpret_borrow<py::object>(
      PyErr_NewException("sinew.Error", PyExc_RuntimeError, nullptr));
  user_error_type = py::reinterpret_borrow<py::object>(
      PyErr_NewException("sinew.UserError", error_type.ptr(), nullptr));
  domain_error_type = py::reinterpret_borrow<py::object>(
      PyErr_NewException("sinew.DomainError", error_type.ptr(), nullptr));
  mod.attr("Error") = error_type;
  mod.attr("UserError") = user_error_type;
  mod.attr("DomainError") = domain_error_type;
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const Error& err) {
      const py::object& type = err.kind() == Error::Kind::User     ? user_error_type
                               : err.kind() == Error::Kind::Domain ? domain_error_type
                                                                   : error_type;
      PyErr_SetString(type.ptr(), err.what());
    }
  });

  py::class_<Model, std::shared_ptr<Model>> model(mod, "Model", R"(A compiled spec: its kernels
(generated C++, JIT-compiled and cached) with their names and shapes, and the analyses.)");
  model.def_property_readonly("name", &Model::name)
      .def_property_readonly("spec", &Model::spec)
      .def_property_readonly("backend", &Model::backend)
      .def_property_readonly("nq", &Model::nq)
      .def_property_readonly("np", &Model::np)
      .def_property_readonly("q_names", &Model::q_names)
      .def_property_readonly("p_names", &Model::p_names)
      .def_property_readonly("p", [](const Model& m) {
        Array a(m.np());
        std::copy(m.p().begin(), m.p().end(), a.mutable_data());
        return a;
      }, "the kernel parameters: their defaults with open_model's set applied")
      .def_property_readonly("kernels", [](const Model& m) {
        std::vector<std::string> names;
        for (const KernelDesc& d : m.kernels()) names.push_back(d.name);
        return names;
      })
      .def("kernel_info", [](const Model& m, const std::string& name) {
        const KernelDesc& d = m.kernels()[m.kernel(name)];
        py::dict i;
        i["name"] = d.name;
        i["doc"] = d.doc;
        i["shape"] = py::make_tuple(d.rows, d.cols);
        i["row_names"] = d.row_names;
        i["col_names"] = d.col_names;
        i["uses_qd"] = d.uses_qd;
        return i;
      }, py::arg("kernel"), "name, doc (what it is, with units), shape, row and column names")
      .def("eval", &eval, py::arg("kernel"), py::arg("q"), py::arg("qd") = py::none(),
           py::arg("p") = py::none(), py::arg("threads") = 0u,
           R"(Evaluates a kernel. q: (nq,) -> array (rows, cols), checked like `sinew eval`
(DomainError for an entry without a value); q: (N, nq) -> (N, rows, cols) in one call on
`threads` threads (0: all), unchecked (NaN where an entry has no value). qd: like q (None: zero
velocities); p: None (model.p), (np,) or a dict {name: value} over model.p.)")
      .def("equilibrium", [](const Model& m, const py::object& cable, const py::object& guess,
                             bool respect_ranges) {
        const std::string g = guess.is_none() ? "" : csv(vector_arg(guess, m.nq(), "guess", {}));
        return to_python(m.equilibrium(assignments(cable), g, respect_ranges));
      }, py::arg("cable") = py::none(), py::arg("guess") = py::none(),
         py::arg("respect_ranges") = false,
         "`sinew equilibrium --json`: cable={name: held length}, guess=q0")
      .def("stability", [](const Model& m, const py::object& q, const py::object& order,
                           const py::object& stiffness, bool respect_ranges) {
        return to_python(m.stability(csv(vector_arg(q, m.nq(), "q", {})), str_arg(order),
                                     assignments(stiffness), respect_ranges));
      }, py::arg("q"), py::arg("order") = py::none(), py::arg("stiffness") = py::none(),
         py::arg("respect_ranges") = false,
         "`sinew stability --json` at q; order=\"q2,q1,...\", stiffness={cable: N/m}")
      .def("sweep", [](const Model& m, const std::string& vary, const py::object& cable,
                       const py::object& guess, const py::object& stiffness,
                       const py::object& method, bool respect_ranges) {
        const std::string g = guess.is_none() ? "" : csv(vector_arg(guess, m.nq(), "guess", {}));
        return to_python(m.sweep(vary, assignments(cable), g, assignments(stiffness),
                                 str_arg(method), respect_ranges));
      }, py::arg("vary"), py::arg("cable") = py::none(), py::arg("guess") = py::none(),
         py::arg("stiffness") = py::none(), py::arg("method") = py::none(),
         py::arg("respect_ranges") = false,
         "`sinew sweep --json -`: vary=\"NAME=FROM:TO:STEPS\"")
      .def("verify", [](const Model& m, int states, unsigned long long seed) {
        return to_python(m.verify(states, seed));
      }, py::arg("states") = 8, py::arg("seed") = 1,
         "`sinew verify --json` of this model's kernels (at model.p)")
      .def("forward_dynamics", [](const Model& m, const py::object& q, const py::object& qd,
                                  const py::object& tau, const py::object& p,
                                  const py::object& contacts) {
        const std::vector<double> zero(static_cast<size_t>(m.nq()), 0.0);
        return to_python(m.forward_dynamics(vector_arg(q, m.nq(), "q", {}),
                                            vector_arg(qd, m.nq(), "qd", zero),
                                            vector_arg(tau, m.nq(), "tau", zero), params_arg(m, p),
                                            names_arg(contacts)));
      }, py::arg("q"), py::arg("qd") = py::none(), py::arg("tau") = py::none(),
         py::arg("p") = py::none(), py::arg("contacts") = py::none(),
         "qdd and the constraint forces at (q, qd) under generalized forces tau")
      .def("inverse_dynamics", [](const Model& m, const py::object& q, const py::object& qd,
                                  const py::object& qdd, const py::object& p,
                                  const py::object& actuated, const py::object& contacts) {
        const std::vector<double> zero(static_cast<size_t>(m.nq()), 0.0);
        return to_python(m.inverse_dynamics(vector_arg(q, m.nq(), "q", {}),
                                            vector_arg(qd, m.nq(), "qd", zero),
                                            vector_arg(qdd, m.nq(), "qdd", zero), params_arg(m, p),
                                            names_arg(actuated), names_arg(contacts)));
      }, py::arg("q"), py::arg("qd") = py::none(), py::arg("qdd") = py::none(),
         py::arg("p") = py::none(), py::arg("actuated") = py::none(),
         py::arg("contacts") = py::none(),
         "actuator efforts u and constraint forces for (q, qd, qdd); actuated: coordinate names "
         "(default: the model's actuators, else every coordinate)")
      .def("simulate", [](const Model& m, const py::object& q0, const py::object& times,
                          const py::object& qd0, const py::object& tau, const py::object& p,
                          const py::object& contacts, double rtol, double atol) {
        const std::vector<double> zero(static_cast<size_t>(m.nq()), 0.0);
        const Array t = Array::ensure(times);
        if (!t || t.ndim() != 1) user_error("times: give a 1-D array of output times (s)");
        std::vector<double> tau_v;
        if (!tau.is_none()) tau_v = vector_arg(tau, m.nq(), "tau", {});
        return to_python(m.simulate(vector_arg(q0, m.nq(), "q0", {}),
                                    vector_arg(qd0, m.nq(), "qd0", zero),
                                    {t.data(), t.data() + t.shape(0)}, tau_v, params_arg(m, p),
                                    names_arg(contacts), rtol, atol));
      }, py::arg("q0"), py::arg("times"), py::arg("qd0") = py::none(), py::arg("tau") = py::none(),
         py::arg("p") = py::none(), py::arg("contacts") = py::none(), py::arg("rtol") = 1e-10,
         py::arg("atol") = 1e-10,
         "`sinew simulate --json` from (q0, qd0) at the output times (CVODE, the joint ranges as "
         "stops); tau: constant generalized forces (default none)");

  mod.def("open_model", [](const std::string& spec, const py::object& set,
                           const std::string& dynamics, bool interpreted) {
    std::map<std::string, double> s;
    if (!set.is_none()) s = set.cast<std::map<std::string, double>>();
    return std::make_shared<Model>(spec, s, dynamics, interpreted);
  }, py::arg("spec"), py::arg("set") = py::none(), py::arg("dynamics") = "on",
     py::arg("interpreted") = false,
     R"(Compiles a spec (YAML) into a model. set: {parameter: value} (`--set`); dynamics: "on"
(default: mass_matrix, bias, ... for every spec), "auto" or "off" (`sinew compile --dynamics`);
interpreted: evaluate with GiNaC instead of the generated code.)");
  // The program itself, for what the module does not offer (compile, reproduce, ...).
  mod.def("run", [](const std::vector<std::string>& args) {
    std::string out, err;
    const int status = sinew::python::run_program(args, out, err);
    return py::make_tuple(status, out, err);
  }, py::arg("args"), "the program: sinew.run([\"check\", \"leg.yaml\"]) -> "
                      "(exit status, stdout, stderr)");
  mod.def("program", &sinew::python::program,
          "the path of the sinew program sinew.run runs ($SINEW_EXE, else next to the module)");
}
