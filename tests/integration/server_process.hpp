#pragma once
// A real m3plan-server process for a test: started on a free loopback port (--listen
// 127.0.0.1:0, the port read from --port-file), stopped with SIGTERM.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace m3plan::test {

class ServerProcess {
 public:
  explicit ServerProcess(const std::string& config, const std::string& logFile = {}) {
    const auto dir = std::filesystem::temp_directory_path() / ("m3plan-test-" + std::to_string(::getpid()) + "-" +
                                                               std::to_string(counter()++));
    std::filesystem::create_directories(dir);
    portFile_ = (dir / "port").string();
    // A process with the same PID may have left its port file here: never read a stale port.
    std::filesystem::remove(portFile_);
    log_ = logFile.empty() ? (dir / "server.log").string() : logFile;
    pid_ = ::fork();
    if (pid_ == 0) {
      const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, STDERR_FILENO);
        ::dup2(fd, STDOUT_FILENO);
      }
      std::vector<std::string> args{M3PLAN_SERVER_BIN, "--config", config, "--listen", "127.0.0.1:0", "--port-file", portFile_};
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < until) {
      std::ifstream in(portFile_);
      if (in >> port_ && port_ > 0) return;
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw std::runtime_error("m3plan-server exited at start-up (log: " + log_ + ")");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    throw std::runtime_error("m3plan-server did not start within 60 s (log: " + log_ + ")");
  }
  ~ServerProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  const std::string& logFile() const { return log_; }
  pid_t pid() const { return pid_; }

  /// Sends `signal` and waits for the exit; returns the exit code (−1 if killed by a signal, −2
  /// if it did not exit within `timeout`).
  int stop(int signal = SIGTERM, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    if (pid_ <= 0) return -1;
    ::kill(pid_, signal);
    return waitExit(timeout);
  }
  int waitExit(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -2;
  }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  pid_t pid_ = -1;
  int port_ = 0;
  std::string portFile_;
  std::string log_;
};

}  // namespace m3plan::test
