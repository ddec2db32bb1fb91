// Numbers that docs/*.md quote from a reproduction, checked against the reproduction's JSON so
// the docs cannot drift from the results: a test formats the JSON value the way the doc
// prints it and looks for the whole quoted phrase (label and number) in the doc.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace sinew::doc_quotes {

// the text of SINEW_SOURCE_DIR/<relative>, "" when it cannot be read
inline std::string read_doc(const std::string& relative) {
  std::ifstream f(std::string(SINEW_SOURCE_DIR) + "/" + relative);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// v with `decimals` digits after the point, negative with the doc's minus sign U+2212
inline std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v));
  const bool negative = v < 0 && std::string(buf).find_first_not_of("0.") != std::string::npos;
  return (negative ? "\u2212" : "") + std::string(buf);
}

// "[a, b, c, d]" as the doc writes a vector
template <class Json>
std::string vector(const Json& a, int decimals) {
  std::string s = "[";
  for (size_t i = 0; i < a.size(); ++i)
    s += (i ? ", " : "") + fixed(a[i].template get<double>(), decimals);
  return s + "]";
}

// the doc holds `phrase` verbatim (after a line break in the doc's prose became a space)
inline void expect_quotes(const std::string& doc, const std::string& phrase) {
  std::string flat = doc;
  for (size_t i = 0; i < flat.size(); ++i)
    if (flat[i] == '\n') {
      size_t j = i + 1;
      while (j < flat.size() && flat[j] == ' ') ++j;
      flat.replace(i, j - i, " ");
    }
  EXPECT_NE(flat.find(phrase), std::string::npos) << "the doc does not quote: " << phrase;
}

}  // namespace sinew::doc_quotes
