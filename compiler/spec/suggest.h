// "did you mean ...?" for misspelt names and keys: the typo a spec most often has.
#pragma once

#include <string>
#include <vector>

namespace sinew {

// "did you mean 'mass'? " when one candidate is within a small edit distance of `word`
// (the closest, first in `candidates` on ties), else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace sinew
