// The MEX gateway of a generated model (`sinew compile --mex`): <model>_mex.cpp, one function
// for Octave (mkoctfile --mex) and MATLAB (mex) that evaluates any kernel, chosen by name,
//   out = <model>('mass_matrix', q, qd, p)     qd and p optional ([] or left out: zero
//                                              velocities, the parameter defaults)
//   <model>()                                  prints the help: coordinates, parameters
//                                              with defaults, kernels with shapes and docs
// Everything it says comes from the model's table (<model>_model_info(), the ABI block), so
// the gateway is the same few lines for every model but its name. Not embedded code: it
// allocates through the MEX API, and it is not part of what `--check` checks.
#pragma once

#include <string>

namespace sinew {

// The text of <model>_mex.cpp. Deterministic.
std::string emit_mex_gateway(const std::string& model, const std::string& source);

}  // namespace sinew
