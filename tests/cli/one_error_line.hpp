#pragma once
// The command line's promise for bad input: exit 2 and exactly one stderr line, which starts
// "quadgrasp: error: " and names the problem.
#include <catch2/catch.hpp>

#include <string>

#include "cli_run.hpp"

namespace quadgrasp::test {

inline void check_one_error_line(const CliRun& r, const std::string& expected) {
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  REQUIRE(r.err_lines().size() == 1);
  CHECK(r.err.rfind("quadgrasp: error: ", 0) == 0);
  CHECK(r.err.find(expected) != std::string::npos);
}

}  // namespace quadgrasp::test
