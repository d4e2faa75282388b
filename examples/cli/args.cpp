#include "examples/cli/args.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "core/parallel.h"

namespace hexcut::cli {
namespace {

const OptionSpec* find_option(const Command& command, const std::string& name) {
  for (const OptionSpec& o : command.options) {
    if (name == o.name || (o.alias && name == o.alias)) return &o;
  }
  return nullptr;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

Status check_count(const std::string& option, size_t n, const std::vector<size_t>& counts) {
  for (size_t c : counts) {
    if (c == n) return Status();
  }
  std::string want;
  for (size_t i = 0; i < counts.size(); ++i) {
    want += (i == 0 ? "" : " or ") + std::to_string(counts[i]);
  }
  return Status::error(option + ": expected " + want + " comma-separated values, got " +
                       std::to_string(n));
}

}  // namespace

Result<Args> Args::parse(const Command& command, const std::vector<std::string>& argv) {
  Args args;
  args.command_ = &command;
  bool options_done = false;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (options_done || a.empty() || a[0] != '-' || a == "-") {
      args.positionals_.push_back(a);
      continue;
    }
    if (a == "--") {
      options_done = true;
      continue;
    }
    if (a == "--help" || a == "-h") {
      args.help_ = true;
      continue;
    }
    const size_t eq = a.rfind("--", 0) == 0 ? a.find('=') : std::string::npos;
    const std::string name = a.substr(0, eq);
    const OptionSpec* spec = find_option(command, name);
    if (!spec) return Status::error("unknown option '" + name + "'");
    if (args.values_.count(spec->name))
      return Status::error(std::string(spec->name) + " given twice");
    if (!spec->value_name) {
      if (eq != std::string::npos)
        return Status::error(std::string(spec->name) + " takes no value");
      args.values_[spec->name] = "";
    } else if (eq != std::string::npos) {
      args.values_[spec->name] = a.substr(eq + 1);
    } else if (i + 1 < argv.size()) {
      args.values_[spec->name] = argv[++i];  // may start with '-': "--box -1,..."
    } else {
      return Status::error(std::string(spec->name) + " needs a value (" + spec->value_name + ")");
    }
  }
  if (args.help_) return args;
  const int n = static_cast<int>(args.positionals_.size());
  if (n < command.min_positionals)
    return Status::error(std::string("missing argument (usage: hexcut ") + command.synopsis + ")");
  if (n > command.max_positionals) {
    return Status::error("unexpected argument '" + args.positionals_[command.max_positionals] +
                         "'");
  }
  return args;
}

const std::string* Args::value(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? nullptr : &it->second;
}

Result<std::vector<double>> parse_numbers(const std::string& option, const std::string& text,
                                          const std::vector<size_t>& counts) {
  std::vector<double> values;
  for (const std::string& part : split(text)) {
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v)) {
      return Status::error(option + ": '" + part + "' is not a finite number");
    }
    values.push_back(v);
  }
  if (Status s = check_count(option, values.size(), counts); !s) return s;
  return values;
}

Result<std::vector<int64_t>> parse_positive_ints(const std::string& option, const std::string& text,
                                                 const std::vector<size_t>& counts) {
  std::vector<int64_t> values;
  for (const std::string& part : split(text)) {
    char* end = nullptr;
    const long long v = std::strtoll(part.c_str(), &end, 10);
    if (part.empty() || *end != '\0' || v < 1 || part.size() > 12) {
      return Status::error(option + ": '" + part + "' is not a positive whole number");
    }
    values.push_back(v);
  }
  if (Status s = check_count(option, values.size(), counts); !s) return s;
  return values;
}

Result<int32_t> parse_threads(const Args& args) {
  const std::string* text = args.value("--threads");
  if (!text) return 1;
  if (*text == "0") return hardware_threads();
  auto n = parse_positive_ints("--threads", *text, {1});
  if (!n) return n.status();
  if (n.value()[0] > kMaxThreads)
    return Status::error("--threads: at most " + std::to_string(kMaxThreads));
  return static_cast<int32_t>(n.value()[0]);
}

OptionSpec threads_option() {
  return {"--threads", nullptr, "N",
          "threads of the smoothing sweeps, the check and the quality evaluation (default 1; "
          "0: one per hardware thread); the result is the same for any N"};
}

Status check_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string cannot = path + ": cannot open for writing (";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return Status::error(cannot + "it is a directory)");
  const fs::path parent = fs::path(path).parent_path();
  const fs::path dir = parent.empty() ? fs::path(".") : parent;
  if (!fs::is_directory(dir, ec))
    return Status::error(cannot + dir.string() + " is not a directory)");
  if (access(dir.c_str(), W_OK) != 0) return Status::error(cannot + std::strerror(errno) + ")");
  return Status();
}

std::string help_text(const Command& c) {
  std::string text = std::string("Usage: hexcut ") + c.synopsis + "\n\n" + c.details + "\n";
  if (!c.options.empty()) text += "\nOptions:\n";
  for (const OptionSpec& o : c.options) {
    std::string left = std::string("  ") + (o.alias ? std::string(o.alias) + ", " : "") + o.name;
    if (o.value_name) left += std::string(" ") + o.value_name;
    left.resize(std::max<size_t>(left.size() + 2, 34), ' ');
    text += left + o.help + "\n";
  }
  text += "  -h, --help                      this help\n";
  return text;
}

int usage_error(const Command& command, const std::string& message) {
  std::cerr << "hexcut " << command.name << ": " << message << "\n"
            << "Try 'hexcut " << command.name << " --help'.\n";
  return kExitUsage;
}

int input_error(const Command& command, const std::string& message) {
  std::cerr << "hexcut " << command.name << ": " << message << "\n";
  return kExitBadInput;
}

void note(const Command& command, const std::string& message) {
  std::cerr << "hexcut " << command.name << ": note: " << message << "\n";
}

void print(const std::string& text) {
  std::cout << text;
  if (!text.empty() && text.back() != '\n') std::cout << '\n';
  std::cout.flush();
}

}  // namespace hexcut::cli
