#pragma once
// The output files a command was asked for, checked before any work: no empty name, no two
// outputs on one file (through links, "." and ".." alike; devices such as /dev/null may be
// shared), and stdout ("-") for one output at most.
#include <string>
#include <vector>

namespace quadgrasp::cli {

struct NamedOutput {
  std::string option;  // "--csv"
  std::string path;    // empty: not asked for
};

// The value of an output option; throws CliError naming `option` when it is empty.
std::string output_name(const std::string& option, const std::string& value);

// The name of a picture output; refused when it ends in .png/.jpg/.jpeg (any case), which
// would hold Netpbm bytes under another format's name. `what` is "the overlay is a PPM
// picture; name it .ppm (pnmtopng converts it)" or the like.
std::string picture_name(const std::string& option, const std::string& value, const char* what);

// Throws CliError naming the second of two outputs on one file. `stdout_user` is the option
// that already writes to stdout ("--json"), or empty.
void check_outputs(const std::vector<NamedOutput>& outputs, const std::string& stdout_user);

// True when one of `outputs` is "-": the summary then stays off stdout.
bool any_to_stdout(const std::vector<NamedOutput>& outputs);

}  // namespace quadgrasp::cli
