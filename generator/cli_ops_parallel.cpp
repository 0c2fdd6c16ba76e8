#include "cli_ops_parallel.hpp"

#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <map>
#include <stdexcept>

namespace dyngen::cli {

namespace {

constexpr int kFields = 5;  // mul, add, div, sin, cos

std::vector<gen::OpCount> counts_of(const gen::GenerateResult& r) {
  std::vector<gen::OpCount> out;
  for (const gen::GeneratedFunction& f : r.functions) out.push_back(f.ops);
  return out;
}

std::vector<long> flatten(const gen::GenerateResult& r) {
  std::vector<long> out{static_cast<long>(r.functions.size())};
  for (const gen::OpCount& c : counts_of(r)) out.insert(out.end(), {c.mul, c.add, c.div, c.sin, c.cos});
  return out;
}

std::vector<gen::OpCount> unflatten(const std::vector<long>& v) {
  std::vector<gen::OpCount> out;
  for (std::size_t k = 1; k + kFields <= v.size(); k += kFields) {
    gen::OpCount c;
    c.mul = v[k], c.add = v[k + 1], c.div = v[k + 2], c.sin = v[k + 3], c.cos = v[k + 4];
    out.push_back(c);
  }
  return out;
}

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n <= 0) return false;
    p += n, size -= static_cast<std::size_t>(n);
  }
  return true;
}

// The child's side: generate, send the counts, leave without running the parent's exit handlers.
[[noreturn]] void child(int fd, const RobotDescription& robot, const gen::GenerateOptions& o) {
  int status = 0;
  try {
    const std::vector<long> v = flatten(gen::generate(robot, o, nullptr));
    status = write_all(fd, v.data(), v.size() * sizeof(long)) ? 0 : 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dyngen: %s\n", e.what());
    status = 3;
  }
  ::close(fd);
  std::fflush(stderr);
  ::_exit(status);
}

}  // namespace

std::vector<std::vector<gen::OpCount>> function_counts(const RobotDescription& robot,
                                                       const std::vector<gen::GenerateOptions>& options, unsigned workers) {
  std::vector<std::vector<gen::OpCount>> out(options.size());
  struct Running {
    std::size_t job;
    int fd;
    std::vector<long> data;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  // A child's counts are a few hundred bytes, far below a pipe's buffer: it never blocks on write,
  // so reading its pipe after it has exited cannot deadlock.
  auto reap_one = [&] {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    auto it = running.find(pid);
    if (it == running.end()) throw std::runtime_error("dyngen ops: lost a child process");
    Running r = std::move(it->second);
    running.erase(it);
    long buffer[256];
    for (ssize_t n; (n = ::read(r.fd, buffer, sizeof buffer)) > 0;)
      r.data.insert(r.data.end(), buffer, buffer + n / static_cast<ssize_t>(sizeof(long)));
    ::close(r.fd);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || r.data.empty() ||
        r.data.size() != 1 + kFields * static_cast<std::size_t>(r.data[0]))
      throw std::runtime_error(fmt::format("dyngen ops: generation {} of {} failed", r.job + 1, options.size()));
    out[r.job] = unflatten(r.data);
  };
  while (next < options.size()) {
    if (running.size() >= std::max(1u, workers)) {
      reap_one();
      continue;
    }
    int fds[2];
    std::fflush(nullptr);  // nothing buffered is written twice
    const bool piped = workers > 1 && ::pipe(fds) == 0;
    const pid_t pid = piped ? ::fork() : -1;
    if (pid == 0) {
      ::close(fds[0]);
      child(fds[1], robot, options[next]);
    }
    if (pid < 0) {  // one at a time, in this process
      if (piped) ::close(fds[0]), ::close(fds[1]);
      out[next] = counts_of(gen::generate(robot, options[next], nullptr));
      ++next;
      continue;
    }
    ::close(fds[1]);
    running.emplace(pid, Running{next++, fds[0], {}});
  }
  while (!running.empty()) reap_one();
  return out;
}

}  // namespace dyngen::cli
