#include "experiment/results_log.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <system_error>

#include "sim/file_error.h"
#include "sim/json_reader.h"

namespace farlab::experiment {

namespace {

[[noreturn]] void throw_errno(const std::filesystem::path& path, std::string_view what) {
  throw std::system_error(errno, std::generic_category(), fmt::format("{}: cannot {}", path.string(), what));
}

}  // namespace

ResultsLog parse_results_log(std::string_view text, std::string_view source) {
  const std::string file(source);
  ResultsLog log;
  std::map<std::string, std::size_t> line_of_key;
  std::size_t number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t newline = text.find('\n', start);
    const bool complete = newline != std::string_view::npos;
    const std::size_t end = complete ? newline : text.size();
    const std::string_view raw = text.substr(start, end - start);
    const bool last = !complete || end + 1 == text.size();
    const std::size_t line_start = start;
    start = end + 1;
    ++number;
    const std::string where = fmt::format("line {}", number);
    if (complete && raw.find_first_not_of(" \t\r") == std::string_view::npos) {
      log.good_bytes = start;
      continue;
    }
    const nlohmann::json line = nlohmann::json::parse(raw, nullptr, false);
    std::optional<ResultRecord> record;
    std::string problem;
    if (!complete) {
      problem = "has no line end";
    } else if (line.is_discarded() || !line.is_object()) {
      problem = "is not a JSON object";
    } else {
      try {
        record = record_from_json(line, file);
      } catch (const FileError& e) {
        if (!last) throw FileError(file, where + (e.field.empty() ? "" : ": " + e.field), e.problem);
        problem = e.field.empty() ? e.problem : e.field + " " + e.problem;
      }
    }
    if (!record) {
      if (!last) throw FileError(file, where, problem);
      log.damaged_end = true;
      log.warnings.push_back(fmt::format("{}: {}: cut short (a run killed while writing?): {}; the job will be rerun",
                                         file, where, problem));
      log.good_bytes = line_start;
      break;
    }
    log.good_bytes = start;
    const std::string key = record->id.key();
    if (const auto seen = line_of_key.find(key); seen != line_of_key.end()) {
      log.warnings.push_back(
          fmt::format("{}: {}: repeats the job of line {} ({}): ignored", file, where, seen->second, key));
      continue;
    }
    line_of_key.emplace(key, number);
    log.records.push_back(std::move(*record));
    log.line_of.push_back(number);
  }
  return log;
}

ResultsLog read_results_log(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  if (std::filesystem::file_size(path, ec) == 0 && !ec) return {};
  return parse_results_log(read_file_bytes(path), path.string());
}

ResultsAppender::ResultsAppender(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw_errno(path, "open for appending");
  // Two experiments appending to one file would each skip only their own jobs on resume.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    if (error == EWOULDBLOCK)
      throw std::runtime_error(fmt::format("{}: another experiment is writing it", path.string()));
    errno = error;
    throw_errno(path, "lock");
  }
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::truncate(std::uintmax_t bytes) {
  if (::ftruncate(fd_, static_cast<off_t>(bytes)) != 0 || ::fsync(fd_) != 0) throw_errno(path_, "cut the damaged end");
}

void ResultsAppender::append(std::string_view line) {
  std::size_t written = 0;
  // One write() puts the whole line in the file at once; the loop only finishes a short write
  // (a full disk, a signal), which cannot interleave with another line: this is the only writer.
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_errno(path_, "append a result");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw_errno(path_, "flush a result to disk");
}

}  // namespace farlab::experiment
