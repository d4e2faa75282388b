// hexcut_bench: time per pipeline stage, throughput and peak memory of the standard cuts.
//
// Every run (case x resolution x smoothing on/off) happens in a fresh process: the program
// re-executes itself with --one, because a process's peak resident size (VmHWM) cannot be
// reset between runs. The parent collects one JSON object per run and prints the table or,
// with --json, the array of runs.
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/cut.h"
#include "core/cut_report.h"
#include "core/cutter_io.h"
#include "core/vtk_io.h"
#include "examples/cli/args.h"

namespace hexcut::bench {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct Case {
  const char* name;
  const char* file;  // in the models folder
  Keep keep;
};

const Case kCases[] = {
    {"cylinder", "cylinder.glb", Keep::kOutside},
    {"two_cylinders", "two_cylinders.glb", Keep::kOutside},
    {"torus", "torus.glb", Keep::kOutside},
    {"sphere", "sphere.glb", Keep::kInside},
};

const char* const kStages[] = {"classify", "label", "move", "buffer", "smooth", "check", "export"};

const cli::Command kBenchCommand = {
    "bench",
    "benchmark the cutting pipeline",
    "bench [--cells N,N,...] [--cases NAME,...] [--box X0,Y0,Z0,X1,Y1,Z1] [--smooth K]\n"
    "      [--models DIR] [--threads N] [--json] [--save FILE]",
    "Cuts the block with each case's cutter at each resolution, once with smoothing (K\n"
    "sweeps, the core's default unless --smooth) and once without, each run in a fresh\n"
    "process, and prints the time per stage (export = the .vtu with its cell arrays, which\n"
    "the check evaluates, made as the CLI streams it to its file, but counted instead of\n"
    "written), the total, grid hexes per second and the peak resident memory (VmHWM) per\n"
    "grid hex. Cases: cylinder, two_cylinders, torus (keep outside), sphere (keep inside).",
    0,
    0,
    {{"--cells", nullptr, "N,N,...", "cells along the box's longest side (default 20,40,80)"},
     {"--cases", nullptr, "NAME,...", "the cases to run (default: all four)"},
     {"--box", nullptr, "X0,Y0,Z0,X1,Y1,Z1", "the block (default -0.5,...,0.5)"},
     {"--smooth", nullptr, "K", "Laplacian sweeps of the smoothed runs"},
     {"--models", nullptr, "DIR", "folder of the models (default: the shared test models)"},
     cli::threads_option(),
     {"--json", nullptr, nullptr, "print the runs as a JSON array"},
     {"--save", nullptr, "FILE", "also write that JSON array to FILE"},
     {"--one", nullptr, "CASE", "run one cut in this process and print its JSON (internal)"}},
    nullptr,
};

struct Settings {
  std::vector<const Case*> cases;
  std::vector<int64_t> cells = {20, 40, 80};
  std::vector<double> box = {-0.5, -0.5, -0.5, 0.5, 0.5, 0.5};
  int64_t smooth = CutOptions().smooth_iterations;
  std::string models = HEXCUT_MODELS_DIR;
  int32_t threads = 1;
};

const Case* find_case(const std::string& name) {
  for (const Case& c : kCases)
    if (name == c.name) return &c;
  return nullptr;
}

Result<Settings> settings_from_args(const cli::Args& args) {
  Settings s;
  if (const std::string* cells = args.value("--cells")) {
    auto c = cli::parse_positive_ints("--cells", *cells, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
    if (!c) return c.status();
    s.cells = c.value();
  }
  if (const std::string* box = args.value("--box")) {
    auto b = cli::parse_numbers("--box", *box, {6});
    if (!b) return b.status();
    s.box = b.value();
  }
  if (const std::string* smooth = args.value("--smooth")) {
    auto k = cli::parse_numbers("--smooth", *smooth, {1});
    if (!k) return k.status();
    const double n = k.value()[0];
    if (n < 0 || n > 1000 || n != std::floor(n))
      return Status::error("--smooth: expected a whole number of sweeps from 0 to 1000");
    s.smooth = static_cast<int64_t>(n);
  }
  if (const std::string* models = args.value("--models")) s.models = *models;
  auto threads = cli::parse_threads(args);
  if (!threads) return threads.status();
  s.threads = threads.value();
  std::string names = "cylinder,two_cylinders,torus,sphere";
  if (const std::string* cases = args.value("--cases")) names = *cases;
  std::istringstream list(names);
  for (std::string name; std::getline(list, name, ',');) {
    const Case* c = find_case(name);
    if (!c) return Status::error("--cases: unknown case '" + name + "'");
    s.cases.push_back(c);
  }
  return s;
}

// Peak resident set size of this process (VmHWM), in bytes.
int64_t peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoll(line.substr(6)) * 1024;
  return -1;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The export's bytes, counted: the file is made as the CLI streams it, without the disk's time.
struct ByteCounter : ByteSink {
  size_t bytes = 0;
  void write(const char*, size_t size) override { bytes += size; }
  using ByteSink::write;
};

// CPU time per stage, split at the progress reports that open each stage: the core's own
// timings are wall-clock time, which the other users of a shared machine inflate. Time before
// the first report counts to the first stage.
class CpuStages {
 public:
  void report(const std::string& stage) {
    if (stage == current_) return;
    const double now = cpu_seconds();
    if (!current_.empty()) seconds_[current_] = seconds_.value(current_, 0.0) + now - start_;
    current_ = stage;
    start_ = now;
  }
  const json& seconds() const { return seconds_; }

 private:
  std::string current_;
  double start_ = cpu_seconds();
  json seconds_ = json::object();
};

// One cut of `c` at `cells` with `smooth` sweeps: its JSON record.
Result<json> run_one(const Case& c, int64_t cells, int64_t smooth, const Settings& s) {
  const auto start = Clock::now();
  auto set = load_cutters(s.models + "/" + c.file);
  if (!set) return set.status();
  CutOptions options;
  options.box = Box{Vec3(s.box[0], s.box[1], s.box[2]), Vec3(s.box[3], s.box[4], s.box[5])};
  options.cells = cells;
  options.keep = c.keep;
  options.smooth_iterations = static_cast<int32_t>(smooth);
  options.threads = s.threads;
  CpuStages cpu;
  auto result = cut(set->surfaces, options, [&cpu](const std::string& stage, double) {
    cpu.report(stage);
    return true;
  });
  if (!result) return result.status();

  const int64_t peak_cut = peak_resident_bytes();
  cpu.report("export");
  const auto export_start = Clock::now();
  ByteCounter vtu;
  write_vtk(vtu, result->mesh, result->cell_fields, VtkFormat::kXmlAppended);
  const double export_seconds = seconds_since(export_start);
  cpu.report("");
  const double wall = seconds_since(start);

  json stages = json::object();
  double total = export_seconds;
  for (const StageTiming& t : result->timings) {
    stages[t.stage] = t.seconds;
    total += t.seconds;
  }
  stages["export"] = export_seconds;
  json cpu_stages = cpu.seconds();
  cpu_stages.erase("done");
  double cpu_total = 0;
  for (const auto& [stage, seconds] : cpu_stages.items()) cpu_total += seconds.get<double>();
  const CutStats& st = result->stats;
  const int64_t peak = peak_resident_bytes();
  return json{{"case", c.name},
              {"keep", keep_name(c.keep)},
              {"cells", cells},
              {"smooth", smooth},
              {"threads", s.threads},
              {"grid", {st.nx, st.ny, st.nz}},
              {"grid_hexes", st.grid_hexes},
              {"hexes", st.final_hexes},
              {"nodes", st.final_nodes},
              {"valid", result->check.valid()},
              {"vtu_bytes", vtu.bytes},
              {"stages", stages},
              {"total_seconds", total},
              {"cpu_stages", cpu_stages},
              {"cpu_seconds", cpu_total},
              {"wall_seconds", wall},
              {"hexes_per_second", st.grid_hexes / total},
              {"peak_bytes", peak},
              {"peak_cut_bytes", peak_cut},  // before the export
              {"bytes_per_hex", static_cast<double>(peak) / st.grid_hexes}};
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char ch : text) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

std::string self_path() {
  std::vector<char> path(4096);
  const ssize_t n = readlink("/proc/self/exe", path.data(), path.size() - 1);
  return n > 0 ? std::string(path.data(), n) : std::string("hexcut_bench");
}

// Runs `--one` in a fresh process and parses the JSON line it prints.
Result<json> run_child(const Case& c, int64_t cells, int64_t smooth, const Settings& s) {
  char box[256];
  std::snprintf(box, sizeof box, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", s.box[0], s.box[1],
                s.box[2], s.box[3], s.box[4], s.box[5]);
  const std::string command = shell_quote(self_path()) + " --one " + c.name + " --cells " +
                              std::to_string(cells) + " --smooth " + std::to_string(smooth) +
                              " --box " + box + " --models " + shell_quote(s.models) +
                              " --threads " + std::to_string(s.threads);
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return Status::error("cannot start " + command);
  std::string out;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  if (pclose(pipe) != 0 || out.empty())
    return Status::error(std::string(c.name) + " at " + std::to_string(cells) + " cells failed");
  return json::parse(out);
}

void print_table(const json& runs) {
  std::printf("%-14s %-7s %5s %6s %9s %9s", "case", "keep", "cells", "smooth", "grid hex", "hexes");
  for (const char* stage : kStages) std::printf(" %8s", stage);
  std::printf(" %8s %8s %8s %8s %7s\n", "total s", "cpu s", "Mhex/s", "peak MB", "B/hex");
  for (const json& r : runs) {
    std::printf("%-14s %-7s %5lld %6lld %9lld %9lld", r["case"].get<std::string>().c_str(),
                r["keep"].get<std::string>().c_str(), r["cells"].get<long long>(),
                r["smooth"].get<long long>(), r["grid_hexes"].get<long long>(),
                r["hexes"].get<long long>());
    for (const char* stage : kStages) std::printf(" %8.3f", r["stages"].value(stage, 0.0));
    std::printf(" %8.3f %8.3f %8.3f %8.1f %7.0f%s\n", r["total_seconds"].get<double>(),
                r["cpu_seconds"].get<double>(), r["hexes_per_second"].get<double>() / 1e6,
                r["peak_bytes"].get<double>() / 1e6, r["bytes_per_hex"].get<double>(),
                r["valid"].get<bool>() ? "" : "  INVALID");
  }
  std::printf("(hex = grid cell; time and memory of one process per row; %d thread(s))\n",
              runs.empty() ? 1 : runs[0]["threads"].get<int>());
}

int fail(const std::string& message) {
  std::cerr << "hexcut_bench: " << message << "\n";
  return 1;
}

int run(const std::vector<std::string>& argv) {
  auto args = cli::Args::parse(kBenchCommand, argv);
  if (!args) return fail(args.message() + " (see --help)");
  if (args->help()) {
    // help_text says "Usage: hexcut bench ..."; this program is hexcut_bench.
    std::string help = cli::help_text(kBenchCommand);
    help[std::string("Usage: hexcut").size()] = '_';
    std::cout << help;
    return 0;
  }
  auto settings = settings_from_args(args.value());
  if (!settings) return fail(settings.message());
  const Settings& s = settings.value();

  if (const std::string* one = args->value("--one")) {
    const Case* c = find_case(*one);
    if (!c) return fail("--one: unknown case '" + *one + "'");
    auto record = run_one(*c, s.cells[0], s.smooth, s);
    if (!record) return fail(record.message());
    std::cout << record->dump() << "\n";
    return 0;
  }

  std::vector<int64_t> smooths = {s.smooth};
  if (s.smooth != 0) smooths.push_back(0);  // the cost of smoothing, as its own row
  json runs = json::array();
  for (const Case* c : s.cases)
    for (int64_t cells : s.cells)
      for (int64_t smooth : smooths) {
        auto record = run_child(*c, cells, smooth, s);
        if (!record) return fail(record.message());
        runs.push_back(record.value());
      }
  if (args->flag("--json"))
    std::cout << runs.dump(2) << "\n";
  else
    print_table(runs);
  if (const std::string* save = args->value("--save")) {
    if (!(std::ofstream(*save) << runs.dump(2) << "\n")) return fail("cannot write " + *save);
  }
  return 0;
}

}  // namespace
}  // namespace hexcut::bench

int main(int argc, char** argv) {
  return hexcut::bench::run(std::vector<std::string>(argv + 1, argv + argc));
}
