# sinew_add_model(<target> SPEC <spec.yaml> [KERNELS <kernel>...] [VECTOR_TRIG]
#                 [PARAMETERS spec|symbolic|folded] [DYNAMICS auto|on|off])
#
# Runs the installed compiler (Sinew::sinew, `sinew compile`) on the spec at build time and
# makes <target> a static library of the generated kernels that links Sinew::runtime. Its
# include path gives the generated header as #include "<model>.h", <model> being the spec's
# `model:` name (name the target after it: sinew_add_model(my_leg SPEC my_leg.yaml) for a spec
# with `model: my_leg`). The kernels are generated again when the spec changes (the custom
# command depends on it) or when the compiler does; a changed `model:` name reconfigures.
#   KERNELS      only these kernels (`sinew compile --kernels`); default: all
#   VECTOR_TRIG  `sinew compile --vector-trig`, and the kernels compiled with -mavx2 -mfma
#                where the compiler takes them (the inline 4-wide sine and cosine; docs/codegen.md)
#   PARAMETERS   `sinew compile --parameters` (default spec: as the spec declares them)
#   DYNAMICS     `sinew compile --dynamics` (default auto)
# The files go to <binary dir>/sinew_<target>/<model>/{<model>.h, <model>.cpp, <model>.json}.
function(sinew_add_model target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "VECTOR_TRIG" "SPEC;PARAMETERS;DYNAMICS" "KERNELS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "sinew_add_model(${target}): unknown arguments ${arg_UNPARSED_ARGUMENTS}"
                        " (SPEC, KERNELS, VECTOR_TRIG, PARAMETERS, DYNAMICS)")
  endif()
  if(NOT arg_SPEC)
    message(FATAL_ERROR "sinew_add_model(${target}): SPEC <file.yaml> is required")
  endif()
  get_filename_component(spec "${arg_SPEC}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${spec}")
    message(FATAL_ERROR "sinew_add_model(${target}): SPEC ${arg_SPEC}: no such file (${spec})")
  endif()
  # The output file names need the model name before the compiler runs: the spec's top-level
  # `model:` line. Reconfigure when the spec changes, in case the name did.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${spec}")
  file(STRINGS "${spec}" model_line REGEX "^model:[ \t]*[\"']?[A-Za-z_][A-Za-z0-9_]*")
  if(NOT model_line)
    message(FATAL_ERROR "sinew_add_model(${target}): ${spec}: no top-level 'model: <name>' "
                        "line (the model's name, which names the generated files)")
  endif()
  list(GET model_line 0 model_line)
  string(REGEX REPLACE "^model:[ \t]*[\"']?([A-Za-z_][A-Za-z0-9_]*).*" "\\1" model "${model_line}")

  set(dir "${CMAKE_CURRENT_BINARY_DIR}/sinew_${target}")
  set(args compile "${spec}" -o "${dir}")
  if(arg_KERNELS)
    string(REPLACE ";" "," kernels "${arg_KERNELS}")
    list(APPEND args --kernels "${kernels}")
  endif()
  if(arg_VECTOR_TRIG)
    list(APPEND args --vector-trig)
  endif()
  if(arg_PARAMETERS)
    list(APPEND args --parameters "${arg_PARAMETERS}")
  endif()
  if(arg_DYNAMICS)
    list(APPEND args --dynamics "${arg_DYNAMICS}")
  endif()
  set(out "${dir}/${model}/${model}")
  add_custom_command(
    OUTPUT "${out}.h" "${out}.cpp" "${out}.json"
    COMMAND Sinew::sinew ${args}
    DEPENDS "${spec}" Sinew::sinew
    COMMENT "sinew: compiling ${arg_SPEC} (model ${model})"
    VERBATIM)
  add_library(${target} STATIC "${out}.cpp" "${out}.h")
  target_include_directories(${target} PUBLIC "${dir}/${model}")
  target_link_libraries(${target} PUBLIC Sinew::runtime)
  target_compile_features(${target} PUBLIC cxx_std_17)
  if(arg_VECTOR_TRIG)
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag("-mavx2 -mfma" SINEW_CXX_HAS_AVX2_FMA)
    if(SINEW_CXX_HAS_AVX2_FMA)
      set_source_files_properties("${out}.cpp" TARGET_DIRECTORY ${target} PROPERTIES
                                  COMPILE_OPTIONS "-mavx2;-mfma")
    endif()
  endif()
endfunction()
