#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace farlab::testing {

struct ProgramResult {
  int status = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs a shell command line, capturing standard output and, through `err_file`, standard error.
inline ProgramResult run_command(const std::string& command, const std::string& err_file) {
  ProgramResult r;
  FILE* pipe = popen((command + " 2>" + err_file).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* e = fopen(err_file.c_str(), "r")) {
    while (std::size_t n = fread(buffer.data(), 1, buffer.size(), e)) r.err.append(buffer.data(), n);
    fclose(e);
  }
  return r;
}

// Runs farlab-headless with `args` (a shell word list) and captures both streams.
inline ProgramResult run_headless(const std::string& args, const std::string& err_file) {
  return run_command(std::string(FARLAB_HEADLESS) + " " + args, err_file);
}

}  // namespace farlab::testing
