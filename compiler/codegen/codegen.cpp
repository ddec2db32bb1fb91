#include "compiler/codegen/codegen.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "compiler/codegen/layout.h"
#include "compiler/codegen/emit_cpp.h"
#include "compiler/codegen/emit_json.h"
#include "compiler/codegen/pipeline.h"

namespace sinew {

using codegen::write_if_changed;

GeneratedFiles emit_model(const KernelSet& ks) { return emit_model(ks, codegen::lower_model(ks)); }

GeneratedFiles emit_model(const KernelSet& ks, const codegen::LoweredModel& lm,
                          const EmitOptions& options) {
  GeneratedFiles files;
  files.header = codegen::layout(codegen::emit_header(ks, lm));
  files.source = codegen::layout(codegen::emit_source(ks, lm, options));
  files.json = codegen::emit_json(ks, lm);
  return files;
}

void write_model(const KernelSet& ks, const std::string& out_dir) {
  write_model_files(emit_model(ks), ks.model, out_dir);
}

void write_model_files(const GeneratedFiles& files, const std::string& model,
                       const std::string& out_dir) {
  const std::filesystem::path dir = std::filesystem::path(out_dir) / model;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir.string() + ": " + ec.message());
  write_if_changed((dir / (model + ".h")).string(), files.header);
  write_if_changed((dir / (model + ".cpp")).string(), files.source);
  write_if_changed((dir / (model + ".json")).string(), files.json);
}

}  // namespace sinew

namespace sinew::codegen {

bool write_if_changed(const std::string& path, const std::string& content) {
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream old;
      old << in.rdbuf();
      if (old.str() == content) return false;
    }
  }
  // unique per process, so concurrent writers of the same file do not collide
  std::string tmp = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
  return true;
}

}  // namespace sinew::codegen
