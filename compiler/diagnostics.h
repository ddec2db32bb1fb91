// Two error channels, as in Halide's Error.h:
//  - UserError: the spec (or a command line) is wrong. It names the element, where it is
//    (file:line:column) and what to do. Error messages are interface: tests assert them.
//  - SINEW_ASSERT: an internal invariant broke. That is our bug, never the user's.
#pragma once

#include <stdexcept>
#include <string>

namespace sinew {

// 1-based line and column; line 0 means "no location" (e.g. a command-line value).
struct SourceLoc {
  std::string file;
  int line = 0;
  int col = 0;

  bool known() const { return line > 0; }
  // "file:line:col" or "file" or "<command line>".
  std::string str() const;
};

// A mistake in user input. what() is the full formatted message:
//   quail.yaml:12:7: error: cable 'long': pulley 'knee' not found
//     hint: declare it under 'pulleys:' or fix the name (known: ankle_pulley, toe_pulley)
class UserError : public std::runtime_error {
 public:
  UserError(SourceLoc loc, std::string element, std::string message, std::string hint = {});

  const SourceLoc& loc() const { return loc_; }
  // e.g. "cable 'long'"; empty when the error is about the file as a whole.
  const std::string& element() const { return element_; }
  const std::string& message() const { return message_; }
  const std::string& hint() const { return hint_; }

 private:
  SourceLoc loc_;
  std::string element_, message_, hint_;
};

// Internal invariant; throws std::logic_error with file:line so tests fail loudly.
[[noreturn]] void internal_error(const char* file, int line, const std::string& what);

}  // namespace sinew

#define SINEW_ASSERT(cond, what)                                 \
  do {                                                           \
    if (!(cond)) ::sinew::internal_error(__FILE__, __LINE__, what); \
  } while (0)
