// SPDX-License-Identifier: Apache-2.0
#include "evaluation/gnuplot_figure.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "evaluation/jobs/job_pool.hpp"

namespace emo::evaluation {

void draw_figure(const std::string& out_dir, const std::string& name,
                 const std::function<std::string(const std::string& png_path,
                                                 const std::string& svg_path)>& script) {
  const std::string png = out_dir + "/" + name + ".png", svg = out_dir + "/" + name + ".svg";
  const std::string gp = out_dir + "/" + name + "_figure.gp",
                    log = out_dir + "/" + name + "_figure.log";
  write_text_file(gp, script(png + ".tmp", svg + ".tmp"));
  const auto plot = run_jobs({{"gnuplot", {"gnuplot", gp}, log}}, 1);
  if (plot[0].exit_status != 0) throw std::runtime_error("gnuplot failed; see " + log);
  std::filesystem::rename(png + ".tmp", png);
  std::filesystem::rename(svg + ".tmp", svg);
}

}  // namespace emo::evaluation
