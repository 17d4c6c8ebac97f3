#pragma once
// Enough of PGM for the committed test images (P5, maxval 255, no comments); the real reader
// is ports/host's, which the core's tests do not depend on.
#include <string>

#include "drawn_parts.hpp"

namespace quadgrasp::test {

// The image at `path`; fails the running test case when it cannot be read.
Canvas read_test_pgm(const std::string& path);

}  // namespace quadgrasp::test
