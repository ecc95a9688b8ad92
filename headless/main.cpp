#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "headless/command.h"
#include "headless/unknown_name.h"
#include "sim/file_error.h"

int main(int argc, char** argv) {
  using namespace farlab::headless;
  CLI::App app;
  CommandRun run;
  build_program(app, run);
  try {
    app.parse(argc, argv);
    return run();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // A mistyped name is named first: whatever else CLI11 refused may follow from it.
    fmt::print(stderr, "farlab-headless: {}\n",
               unknown_name_message(app).value_or(fmt::format("{} (see --help)", e.what())));
    return 2;
  } catch (const UsageError& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 2;
  } catch (const farlab::FileError& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "farlab-headless: {}\n", e.what());
    return 1;
  }
}
