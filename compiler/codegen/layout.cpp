#include "compiler/codegen/layout.h"

#include <sstream>
#include <vector>

namespace sinew::codegen {
namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// "//" + the spaces that follow it: the prefix a wrapped comment line continues with
std::string comment_prefix(const std::string& body) {
  size_t i = 2;
  while (i < body.size() && body[i] == ' ') ++i;
  return body.substr(0, i);
}

void wrap_comment(const std::string& indent, const std::string& body, std::ostream& out) {
  const std::string prefix = comment_prefix(body);
  // continuation lines of "//   3: name" style entries line up with the text after "//"
  const std::string cont = prefix.size() > 3 ? prefix : "// ";
  std::istringstream words(body.substr(prefix.size()));
  std::string word, line = indent + prefix;
  bool empty = true;
  while (words >> word) {
    if (!empty && static_cast<int>(line.size() + 1 + word.size()) > kColumnLimit) {
      out << line << "\n";
      line = indent + cont;
      empty = true;
    }
    line += (empty ? "" : " ") + word;
    empty = false;
  }
  out << line << "\n";
}

// position of the first "(" or "{" outside string literals, or npos
size_t open_bracket(const std::string& s) {
  bool in_string = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '(' || c == '{') {
      return i;
    }
  }
  return std::string::npos;
}

// pieces of s ending with ", " (outside string literals), the last one with the rest
std::vector<std::string> split_after_commas(const std::string& s, size_t from) {
  std::vector<std::string> pieces;
  bool in_string = false;
  size_t start = from;
  for (size_t i = from; i < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == ',' && i + 1 < s.size() && s[i + 1] == ' ') {
      pieces.push_back(s.substr(start, i + 1 - start));
      start = i + 2;
      ++i;
    } else if (c == ' ' && i > 0 && s[i - 1] == '"' && i + 1 < s.size() && s[i + 1] == '"') {
      // between two adjacent string literals ("a " "b"): a place to break too
      pieces.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  pieces.push_back(s.substr(start));
  return pieces;
}

void wrap_code(const std::string& indent, const std::string& body, std::ostream& out) {
  const size_t open = open_bracket(body);
  if (open == std::string::npos) {
    out << indent << body << "\n";  // nothing to break at: one long statement
    return;
  }
  const std::vector<std::string> pieces = split_after_commas(body, open + 1);
  std::string head = indent + body.substr(0, open + 1);
  std::string cont(head.size(), ' ');
  size_t widest = 0;
  for (const std::string& p : pieces) widest = std::max(widest, p.size());
  if (cont.size() + widest > static_cast<size_t>(kColumnLimit)) {
    // no room under the bracket: break after it and continue 4 columns in
    out << head << "\n";
    cont = indent + "    ";
    head = cont;
  }
  std::string line = head;
  bool empty = true;
  for (const std::string& p : pieces) {
    if (!empty && static_cast<int>(line.size() + 1 + p.size()) > kColumnLimit) {
      out << line << "\n";
      line = cont;
      empty = true;
    }
    line += (empty ? "" : " ") + p;
    empty = false;
  }
  out << line << "\n";
}

// "code;  // comment": the position of the comment's "//", or npos
size_t trailing_comment(const std::string& s) {
  bool in_string = false;
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '/' && s[i + 1] == '/' && i > 0) {
      return i;
    }
  }
  return std::string::npos;
}

}  // namespace

std::string layout(const std::string& text) {
  std::ostringstream out;
  std::istringstream in(text);
  std::string raw;
  int depth = 0;
  bool verbatim = false;
  while (std::getline(in, raw)) {
    if (verbatim) {
      out << raw << "\n";
      if (raw == "// clang-format on") verbatim = false;
      continue;
    }
    if (raw == "// clang-format off") {
      out << raw << "\n";
      verbatim = true;
      continue;
    }
    if (raw.empty()) {
      out << "\n";
      continue;
    }
    if (starts_with(raw, "}")) --depth;
    const std::string indent(static_cast<size_t>(2 * std::max(depth, 0)), ' ');
    if (static_cast<int>(indent.size() + raw.size()) <= kColumnLimit) {
      out << indent << raw << "\n";
    } else if (starts_with(raw, "//")) {
      wrap_comment(indent, raw, out);
    } else if (const size_t c = trailing_comment(raw); c != std::string::npos) {
      size_t code_end = c;
      while (code_end > 0 && raw[code_end - 1] == ' ') --code_end;
      wrap_comment(indent, raw.substr(c), out);
      const std::string code = raw.substr(0, code_end);
      if (static_cast<int>(indent.size() + code.size()) <= kColumnLimit)
        out << indent << code << "\n";
      else
        wrap_code(indent, code, out);
    } else {
      wrap_code(indent, raw, out);
    }
    if (!raw.empty() && raw.back() == '{') ++depth;
    // "if (...) {  // comment" opens a block too
    else if (const size_t c = trailing_comment(raw);
             c != std::string::npos && raw.find_last_not_of(' ', c - 1) != std::string::npos &&
             raw[raw.find_last_not_of(' ', c - 1)] == '{')
      ++depth;
  }
  return out.str();
}

}  // namespace sinew::codegen
