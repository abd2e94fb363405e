// SPDX-License-Identifier: Apache-2.0
// A figure drawn by gnuplot from a script the program writes, as emoreport and emosweep draw
// theirs.
#pragma once

#include <functional>
#include <string>

namespace emo::evaluation {

// Draws OUT/<name>.png and OUT/<name>.svg with the gnuplot script `script(png, svg)` returns,
// kept as OUT/<name>_figure.gp, gnuplot's own output in OUT/<name>_figure.log. The images are
// drawn under temporary names and renamed into place, so that a failed run leaves the previous
// figure rather than half of one. Throws std::runtime_error "gnuplot failed; see <log>".
void draw_figure(const std::string& out_dir, const std::string& name,
                 const std::function<std::string(const std::string& png_path,
                                                 const std::string& svg_path)>& script);

}  // namespace emo::evaluation
