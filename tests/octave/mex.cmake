# `sinew compile --mex` from Octave: compiles a spec with the gateway, builds it with
# mkoctfile --mex, and calls it from octave-cli for a few static and dynamics kernels, comparing with
# `sinew eval --json` (the C++ values) to 1e-14; its help lists the kernels.
# cmake -DSINEW=<program> -DSPEC=<spec> -DWORK=<scratch dir> -P mex.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
get_filename_component(model "${SPEC}" NAME_WE)
run("sinew compile --mex" "${SINEW}" compile "${SPEC}" -o "${WORK}" --mex --dynamics on)
set(dir "${WORK}/${model}")
run("mkoctfile --mex" mkoctfile --mex -o "${dir}/${model}" "${dir}/${model}_mex.cpp"
    "${dir}/${model}.cpp")

set(q "0.3,-0.7")
set(qd "0.5,-1.1")
set(script "addpath('${dir}'); bad = 0;\n")
# static kernels, and dynamics kernels that read qd (bias) or only q (mass_matrix)
foreach(kernel potential potential_gradient potential_hessian cable_length_jacobian com_jacobian
               mass_matrix bias gravity kinetic_energy)
  run("sinew eval ${kernel}" "${SINEW}" eval "${SPEC}" ${kernel} --q ${q} --qd ${qd} --json
      --dynamics on)
  file(WRITE "${WORK}/${kernel}.json" "${out}")
  string(APPEND script
    "e = jsondecode(fileread('${WORK}/${kernel}.json')).value;\n"
    "v = ${model}('${kernel}', [${q}], [${qd}]);\n"
    "err = max(abs(v(:) - e(:))) / max(1, max(abs(e(:))));\n"
    "printf('%s [%d x %d]: %.3g\\n', '${kernel}', rows(v), columns(v), err);\n"
    "if !isequal(size(v), size(e)) || err > 1e-14, bad = 1; end\n")
endforeach()
string(APPEND script "${model}();\nexit(bad);\n")
file(WRITE "${WORK}/check.m" "${script}")
run("octave-cli check.m" octave-cli --no-gui --norc --quiet "${WORK}/check.m")
message(STATUS "${out}")
if(NOT out MATCHES "kernels \\(out is rows x cols\\)" OR NOT out MATCHES "potential_hessian \\[2 x 2\\]")
  message(FATAL_ERROR "the gateway's help does not list the kernels:\n${out}")
endif()
file(REMOVE_RECURSE "${WORK}")
