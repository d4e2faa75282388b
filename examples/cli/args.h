// The shared part of every hexcut subcommand: the command table entry, argument parsing,
// option-value parsing and the exit codes.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/status.h"

namespace hexcut::cli {

enum ExitCode {
  kExitOk = 0,
  kExitBadInput = 1,     // a file could not be read or written, or holds nonsense
  kExitUsage = 2,        // bad command line
  kExitInvalidMesh = 3,  // the resulting or given mesh fails the validity check
};

struct OptionSpec {
  const char* name;        // "--box"
  const char* alias;       // "-o" or nullptr
  const char* value_name;  // "X0,Y0,Z0,X1,Y1,Z1", or nullptr for a flag
  const char* help;
};

class Args;

struct Command {
  const char* name;
  const char* summary;   // one line for the command list
  const char* synopsis;  // "quality MESH.vtk|MESH.vtu [--json]"
  const char* details;   // what it does, printed by --help
  int min_positionals, max_positionals;
  std::vector<OptionSpec> options;
  int (*run)(const Args& args);
};

// A command's parsed arguments. "--opt value", "--opt=value" and "-o value" are accepted;
// "--" ends the options.
class Args {
 public:
  static Result<Args> parse(const Command& command, const std::vector<std::string>& argv);

  const Command& command() const { return *command_; }
  bool help() const { return help_; }
  bool flag(const std::string& name) const { return values_.count(name) > 0; }
  // The value of an option, or nullptr when it was not given.
  const std::string* value(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  const Command* command_ = nullptr;
  bool help_ = false;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
};

// `count` (or any of `counts`) comma-separated finite numbers.
Result<std::vector<double>> parse_numbers(const std::string& option, const std::string& text,
                                          const std::vector<size_t>& counts);
// Comma-separated positive integers, as many as one of `counts`.
Result<std::vector<int64_t>> parse_positive_ints(const std::string& option, const std::string& text,
                                                 const std::vector<size_t>& counts);

// The value of --threads: 1 when not given, 0 for one per hardware thread.
Result<int32_t> parse_threads(const Args& args);
// Its entry in a command's option table.
OptionSpec threads_option();

// Fails, naming the path, when `path` cannot be created: its directory is missing or not
// writable, or a directory stands in its place. For checks before long work; creates nothing.
Status check_output_path(const std::string& path);

std::string help_text(const Command& command);

// Print "hexcut CMD: message" (plus a hint for usage errors) on stderr and return the code.
int usage_error(const Command& command, const std::string& message);
int input_error(const Command& command, const std::string& message);
void note(const Command& command, const std::string& message);

// Writes one JSON document (already serialised) or text to stdout.
void print(const std::string& text);

}  // namespace hexcut::cli
