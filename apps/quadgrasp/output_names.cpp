#include "output_names.hpp"

#include <cctype>

#include "cli_error.hpp"
#include "quadgrasp/host/output_target.hpp"

namespace quadgrasp::cli {

std::string output_name(const std::string& option, const std::string& value) {
  if (value.empty()) throw CliError(option + ": the file name is empty");
  return value;
}

std::string picture_name(const std::string& option, const std::string& value, const char* what) {
  const std::string name = output_name(option, value);
  std::string suffix = name.substr(name.find_last_of('.') == std::string::npos
                                       ? name.size()
                                       : name.find_last_of('.'));
  for (char& c : suffix) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (suffix == ".png" || suffix == ".jpg" || suffix == ".jpeg")
    throw CliError(option + ": " + name + ": " + what);
  return name;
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
