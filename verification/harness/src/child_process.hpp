// A child process for the protocols (private to the harness): `sh -c command` with stdin, stdout
// and stderr on pipes, fed and drained by one poll loop, killed with its process group at a deadline;
// and the end of its stderr as the protocols' messages quote it.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ep1d::harness::detail {

/// A child process running `sh -c command` with its stdin, stdout and stderr on pipes.
class Child {
 public:
  explicit Child(const std::string& command) {
    int in[2], out[2], err[2];
    if (::pipe(in) || ::pipe(out) || ::pipe(err)) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid_ == 0) {
      ::setpgid(0, 0);  // its own process group, so a timeout kills what the shell started too
      ::dup2(in[0], 0);
      ::dup2(out[1], 1);
      ::dup2(err[1], 2);
      for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) ::close(fd);
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::setpgid(pid_, pid_);
    ::close(in[0]);
    ::close(out[1]);
    ::close(err[1]);
    stdin_ = in[1];
    stdout_ = out[0];
    stderr_ = err[0];
    for (int fd : {stdin_, stdout_, stderr_}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    for (int fd : {stdin_, stdout_, stderr_})
      if (fd >= 0) ::close(fd);
    if (pid_ > 0 && !reaped_) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  /// Writes `input`, collects stdout and stderr until both close or the deadline passes.
  /// Returns false on timeout (the process group is then killed).
  bool communicate(const std::string& input, std::chrono::steady_clock::time_point deadline, std::string& out,
                   std::string& err) {
    std::size_t written = 0;
    if (input.empty()) close_stdin();
    char buf[65536];
    while (stdout_ >= 0 || stderr_ >= 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        ::kill(-pid_, SIGKILL);
        return false;
      }
      pollfd fds[3];
      int n = 0;
      if (stdin_ >= 0) fds[n++] = {stdin_, POLLOUT, 0};
      if (stdout_ >= 0) fds[n++] = {stdout_, POLLIN, 0};
      if (stderr_ >= 0) fds[n++] = {stderr_, POLLIN, 0};
      const int ms = int(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count()) + 1;
      if (::poll(fds, nfds_t(n), ms) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      }
      for (int k = 0; k < n; ++k) {
        if (!fds[k].revents) continue;
        if (fds[k].fd == stdin_) {
          const ssize_t w = ::write(stdin_, input.data() + written, input.size() - written);
          if (w > 0) written += std::size_t(w);
          if ((w < 0 && errno != EAGAIN) || written == input.size() || (fds[k].revents & (POLLERR | POLLHUP))) close_stdin();
        } else {
          std::string& sink = fds[k].fd == stdout_ ? out : err;
          const ssize_t r = ::read(fds[k].fd, buf, sizeof buf);
          if (r > 0) {
            sink.append(buf, std::size_t(r));
            if (&sink == &err && err.size() > 4096) err.erase(0, err.size() - 2048);  // keep the tail
          } else if (r == 0 || errno != EAGAIN) {
            ::close(fds[k].fd);
            (fds[k].fd == stdout_ ? stdout_ : stderr_) = -1;
          }
        }
      }
    }
    return true;
  }

  /// Waits for the exit; returns a description ("exit status 3", "killed by signal 9") or "" for status 0.
  std::string wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
    if (WIFEXITED(status)) return WEXITSTATUS(status) == 0 ? "" : "exit status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
    return "ended abnormally";
  }

 private:
  void close_stdin() {
    if (stdin_ >= 0) ::close(stdin_);
    stdin_ = -1;
  }
  pid_t pid_ = -1;
  bool reaped_ = false;
  int stdin_ = -1, stdout_ = -1, stderr_ = -1;
};

/// The end of a child's stderr for a message: "; its stderr ends: " and its last `keep` characters
/// without trailing line ends, or "" when nothing is left.
inline std::string stderr_note(const std::string& err, std::size_t keep) {
  std::string tail = err.size() > keep ? err.substr(err.size() - keep) : err;
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  return tail.empty() ? "" : "; its stderr ends: " + tail;
}

}  // namespace ep1d::harness::detail
