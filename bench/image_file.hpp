#pragma once
// Reading the frames the user names on the command line.
#include <string>

#include "grey_frame.hpp"

namespace quadgrasp::bench {

// Reads a binary PGM file into `frame` (named after the file). On failure returns false and
// sets `error` to one line naming the file and the problem.
bool read_pgm_file(const std::string& path, GreyFrame& frame, std::string& error);

}  // namespace quadgrasp::bench
