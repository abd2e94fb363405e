// SPDX-License-Identifier: Apache-2.0
// A line describing the machine a measurement ran on, where this program's siblings are, and
// how long and by which command line a run was made: what a report says about itself.
#pragma once

#include <chrono>
#include <string>

namespace emo::evaluation {

// "2-core AMD EPYC 7B13 (Linux)": the CPU model from /proc/cpuinfo and the CPUs this process may
// use.
std::string machine_description();
// The directory holding the running executable (build/, where emocosim sits beside emoreport).
std::string executable_directory();
// A duration in seconds as "123.4 s (2 min 3 s)".
std::string run_time_text(double seconds);
// The seconds since `start` on the steady clock.
double seconds_since(std::chrono::steady_clock::time_point start);
// main's arguments joined by spaces, the program's path first.
std::string command_line_text(int argc, char** argv);

}  // namespace emo::evaluation
