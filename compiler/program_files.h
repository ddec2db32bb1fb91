// Where the program finds the files it reads at run time: the specs of the paper
// reproductions (specs/) and the figure script (examples/plot_figures.py). They are looked up
// relative to the running executable (/proc/self/exe), never through a path of the source
// tree compiled in, so the program works wherever it is installed (docs/design.md):
//   installed:  P/bin/sinew        reads P/share/sinew/{specs/, examples/plot_figures.py}
//   build tree: build/sinew and build/tests/test_* read build/share/sinew/, links into the
//               source tree that CMake makes at configure time (CMakeLists.txt)
#pragma once

#include <string>

namespace sinew {

// The directory of the program's files: $SINEW_DATA_DIR when set and not empty, else the
// first of <exe dir>/share/sinew and <exe dir>/../share/sinew that holds specs/. Throws
// std::runtime_error naming the places looked at when none does.
std::string data_dir();

// data_dir() + "/" + relative, e.g. data_file("specs/quail_leg.yaml"). Throws
// std::runtime_error naming the path when the file is not there.
std::string data_file(const std::string& relative);

}  // namespace sinew
