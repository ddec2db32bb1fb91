// The files every `sinew reproduce` writes: the results JSON, and the figure description
// (docs/figures.md) drawn to PNG and PDF by examples/plot_figures.py.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sinew {

// Writes `doc` to `path` (pretty-printed) and says so on stderr; false with a message when
// the file cannot be written.
bool write_json_file(const std::string& path, const nlohmann::json& doc);

// Writes DIR/figures.json {paper, source, figures} and, when `draw`, runs
// /usr/bin/python3 examples/plot_figures.py on it. False (with a message) when drawing
// failed; the tables written before are kept.
bool write_figures(const std::string& dir, const std::string& paper, const std::string& source,
                   const nlohmann::json& figures, bool draw);

}  // namespace sinew
