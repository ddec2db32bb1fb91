// Code generation entry points: KernelSet -> generated/<model>/{<model>.h,.cpp,.json}.
// Pipeline: compiler/codegen/pipeline.h; formats: docs/codegen.md.
#pragma once

#include <string>

#include "compiler/model/kernel_set.h"

namespace sinew::codegen {
struct LoweredModel;
}

namespace sinew {

inline constexpr const char* kSinewVersion = "0.1.0";

// Choices of the emitted C++ that do not change what is computed.
struct EmitOptions {
  // Sines and cosines of the coordinates in batches (the sincos4 helper of the
  // generated source, docs/codegen.md): 4 at a time with glibc's vector functions (libmvec)
  // where the file is compiled for AVX2 on x86-64 glibc with -DSINEW_LIBMVEC and linked with
  // -lmvec, one std::sin/std::cos pair at a time otherwise. Off: one sincos per pair, in
  // schedule order (the default; generated/ is emitted so).
  bool vector_trig = false;
};

struct GeneratedFiles {
  std::string header, source, json;
};

// The three files of a model. Deterministic: the same KernelSet gives byte-identical text.
// header and source are laid out by compiler/codegen/layout.h (no formatter is run). Internal error (SINEW_ASSERT) on expressions code generation cannot lower.
GeneratedFiles emit_model(const KernelSet& ks);
// The same from an already lowered model (codegen::lower_model, compiler/codegen/pipeline.h).
GeneratedFiles emit_model(const KernelSet& ks, const codegen::LoweredModel& lm,
                          const EmitOptions& options = {});

// Writes out_dir/<model>/<model>.{h,cpp,json}, creating directories; a file whose content
// is already the same is not rewritten (timestamps stay, builds do not redo work).
// Throws std::runtime_error when a file cannot be written.
void write_model(const KernelSet& ks, const std::string& out_dir);
// The same for files already emitted; model is the directory and file stem (ks.model).
void write_model_files(const GeneratedFiles& files, const std::string& model,
                       const std::string& out_dir);

}  // namespace sinew

namespace sinew::codegen {

// Writes path (via a temporary file and a rename, so readers never see half a file)
// unless it already holds exactly content. Returns whether it wrote.
bool write_if_changed(const std::string& path, const std::string& content);

}  // namespace sinew::codegen
