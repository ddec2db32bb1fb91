#include "compiler/codegen/validate.h"

#include <cctype>
#include <set>

#include "compiler/diagnostics.h"

namespace sinew::codegen {

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

void validate(const KernelSet& ks) {
  const std::string m = "model '" + ks.model + "': ";
  SINEW_ASSERT(is_c_identifier(ks.model), m + "model name is not a C identifier");
  const KernelInputs& in = ks.in;
  size_t nq = in.q.size(), np = in.p.size();
  SINEW_ASSERT(in.q_names.size() == nq, m + "q_names must have one name per q");
  SINEW_ASSERT(in.p_names.size() == np, m + "p_names must have one name per p");
  SINEW_ASSERT(in.p_defaults.size() == np, m + "p_defaults must have one value per p");
  SINEW_ASSERT(in.qd.empty() || in.qd.size() == nq, m + "qd must be empty or have nq symbols");
  SINEW_ASSERT(in.q_units.empty() || in.q_units.size() == nq, m + "q_units must be empty or nq");
  SINEW_ASSERT(in.p_units.empty() || in.p_units.size() == np, m + "p_units must be empty or np");
  std::set<std::string> names;
  for (const Kernel& k : ks.kernels) {
    const std::string km = m + "kernel '" + k.name + "': ";
    SINEW_ASSERT(is_c_identifier(k.name), km + "name is not a C identifier");
    SINEW_ASSERT(
        k.name != "evaluate_all" && k.name != "model_info" && k.name != "nq" && k.name != "np",
        km + "name clashes with a generated function");
    SINEW_ASSERT(names.insert(k.name).second, km + "duplicate kernel name");
    SINEW_ASSERT(k.row_names.empty() || static_cast<int>(k.row_names.size()) == k.rows(),
                 km + "row_names must be empty or have one name per row");
    SINEW_ASSERT(k.col_names.empty() || static_cast<int>(k.col_names.size()) == k.cols(),
                 km + "col_names must be empty or have one name per column");
    SINEW_ASSERT(!k.uses_qd || in.qd.size() == nq, km + "uses qd but the model has no qd symbols");
  }
}

}  // namespace sinew::codegen
