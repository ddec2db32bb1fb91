#include "compiler/diagnostics.h"

#include <sstream>

namespace sinew {

std::string SourceLoc::str() const {
  if (file.empty() && !known()) return "<command line>";
  std::ostringstream s;
  s << (file.empty() ? "<input>" : file);
  if (known()) s << ':' << line << ':' << col;
  return s.str();
}

static std::string format(const SourceLoc& loc, const std::string& element,
                          const std::string& message, const std::string& hint) {
  std::ostringstream s;
  s << loc.str() << ": error: ";
  if (!element.empty()) s << element << ": ";
  s << message;
  if (!hint.empty()) s << "\n  hint: " << hint;
  return s.str();
}

UserError::UserError(SourceLoc loc, std::string element, std::string message, std::string hint)
    : std::runtime_error(format(loc, element, message, hint)),
      loc_(std::move(loc)),
      element_(std::move(element)),
      message_(std::move(message)),
      hint_(std::move(hint)) {}

void internal_error(const char* file, int line, const std::string& what) {
  std::ostringstream s;
  s << "sinew internal error at " << file << ':' << line << ": " << what
    << " (this is a bug in sinew, not in your spec)";
  throw std::logic_error(s.str());
}

}  // namespace sinew
