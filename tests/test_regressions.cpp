// Replays tests/data/regressions: inputs that once crashed or misled a reader or the pipeline.
// A file named "<target>-<ok|err>-<what>.<ext>" goes through that fuzz target's body, which
// must find its outcome sound, and must load (ok) or be refused (err) as its name says.
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/file_bytes.h"
#include "tests/fuzz/fuzz_bodies.h"

using namespace hexcut;

namespace {

// Replays every file of `dir`; returns how many.
int replay(const std::string& dir) {
  namespace fs = std::filesystem;
  int replayed = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (name == "README.md") continue;
    INFO(name);
    const fuzz::FuzzBody body = fuzz::fuzz_body_for(name);
    REQUIRE(body != nullptr);
    const bool expect_ok = name.find("-ok-") != std::string::npos;
    REQUIRE((expect_ok || name.find("-err-") != std::string::npos));
    Result<std::string> bytes = read_file_bytes(entry.path().string());
    REQUIRE(bytes.ok());
    const fuzz::Outcome outcome =
        body(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size());
    CHECK(outcome.problem == "");
    CHECK(outcome.open_problem == "");
    CHECK(outcome.accepted == expect_ok);
    ++replayed;
  }
  return replayed;
}

}  // namespace

TEST_CASE("regressions: every kept input is handled soundly") {
  CHECK(replay(HEXCUT_REGRESSIONS_DIR) > 0);
}
