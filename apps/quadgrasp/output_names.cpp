#include "output_names.hpp"

#include "cli_error.hpp"
#include "quadgrasp/host/output_target.hpp"

namespace quadgrasp::cli {

std::string output_name(const std::string& option, const std::string& value) {
  if (value.empty()) throw CliError(option + ": the file name is empty");
  return value;
}

void check_outputs(const std::vector<NamedOutput>& outputs, const std::string& stdout_user) {
  struct Resolved {
    const NamedOutput* output;
    host::OutputTarget target;
  };
  std::vector<Resolved> seen;
  for (const NamedOutput& output : outputs) {
    if (output.path.empty()) continue;
    Resolved current{&output, {}};
    std::string error;
    if (!host::resolve_output(output.path, current.target, error)) throw CliError(error);
    if (current.target.kind == host::OutputKind::Stdout && !stdout_user.empty())
      throw CliError(output.option + ": '-' (stdout) is already taken by " + stdout_user);
    for (const Resolved& earlier : seen) {
      if (!host::same_output(earlier.target, current.target)) continue;
      if (current.target.kind == host::OutputKind::Stdout)
        throw CliError(output.option + ": '-' (stdout) is already taken by " +
                       earlier.output->option);
      if (!current.target.character_device)
        throw CliError(output.option + ": " + output.path + " is also the " +
                       earlier.output->option + " output");
    }
    seen.push_back(current);
  }
}

bool any_to_stdout(const std::vector<NamedOutput>& outputs) {
  for (const NamedOutput& output : outputs)
    if (output.path == "-") return true;
  return false;
}

}  // namespace quadgrasp::cli
