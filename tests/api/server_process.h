#ifndef VLPG_TESTS_API_SERVER_PROCESS_H_
#define VLPG_TESTS_API_SERVER_PROCESS_H_

// Starts the real `vlpg-nav serve` as a child process for black-box API tests.

#include <fcntl.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace vlpg::testing {

// A unique empty folder under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "vlpg-api-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// 'overrides' merged into the current environment, as execve() wants it (built before fork(),
// since a child of a multi-threaded process may only call async-signal-safe functions).
class ChildEnvironment {
 public:
  explicit ChildEnvironment(const std::map<std::string, std::string>& overrides) {
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string entry = *e;
      const std::string key = entry.substr(0, entry.find('='));
      if (!overrides.count(key)) entries_.push_back(entry);
    }
    for (const auto& [k, v] : overrides) entries_.push_back(k + "=" + v);
    for (std::string& e : entries_) pointers_.push_back(e.data());
    pointers_.push_back(nullptr);
  }
  char** envp() { return pointers_.data(); }

 private:
  std::vector<std::string> entries_;
  std::vector<char*> pointers_;
};

// 'argv' as execve() wants it.
class ChildArgs {
 public:
  explicit ChildArgs(const std::vector<std::string>& argv) : strings_(argv) {
    for (std::string& a : strings_) pointers_.push_back(a.data());
    pointers_.push_back(nullptr);
  }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> strings_;
  std::vector<char*> pointers_;
};

// Runs 'argv' (argv[0] is the program) with 'env' added to the environment, waits for it and
// returns its exit code (-signal when killed); stdout and stderr go to 'log'.
inline int run_program(const std::vector<std::string>& argv, const std::filesystem::path& log,
                       const std::map<std::string, std::string>& env = {}) {
  ChildEnvironment child_env(env);
  ChildArgs args(argv);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    execve(args.argv()[0], args.argv(), child_env.envp());
    _exit(127);
  }
  close(fd);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// A program running in the background (e.g. `vlpg-nav sim-robot`), its stdout and stderr in
// 'log'; killed with SIGKILL if still running when destroyed.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log,
               const std::map<std::string, std::string>& env = {})
      : log_(log) {
    ChildEnvironment child_env(env);
    ChildArgs args(argv);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      execve(args.argv()[0], args.argv(), child_env.envp());
      _exit(127);
    }
    close(fd);
  }
  ~ChildProcess() { stop(SIGKILL); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Sends 'signal' and waits; returns the exit code (-signal when killed by one), or 0 if it
  // had already been stopped.
  int stop(int signal) {
    if (pid_ <= 0) return 0;
    ::kill(pid_, signal);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  std::string log_text() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;
};

// A graph of the default world for tests: a coarse lattice survey (~1000 nodes, ~1.5 s),
// built once per CLI binary and copied into 'db'.
inline void seed_default_graph(const std::filesystem::path& db) {
  const std::filesystem::path cli = VLPG_CLI_PATH;
  const auto stamp = std::filesystem::last_write_time(cli).time_since_epoch().count();
  const std::filesystem::path cached = std::filesystem::path(VLPG_TEST_HELPER_DIR) /
                                       ("api_seed_" + std::to_string(stamp) + ".sqlite");
  if (!std::filesystem::exists(cached)) {
    const std::filesystem::path tmp =
        cached.string() + ".tmp" + std::to_string(static_cast<long>(getpid()));
    const int rc = run_program({cli.string(), "survey", "--world",
                                std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house",
                                "--db", tmp.string(), "--spacing", "0.7"},
                               tmp.string() + ".log");
    if (rc != 0) throw std::runtime_error("survey for the test graph failed");
    std::filesystem::rename(tmp, cached);  // Atomic: concurrent test processes never see half.
  }
  std::filesystem::copy_file(cached, db, std::filesystem::copy_options::overwrite_existing);
}

// `vlpg-nav serve` in a child process, its stderr (JSON-line logs) captured.
class ServerProcess {
 public:
  struct Config {
    std::filesystem::path db;
    std::filesystem::path web_root;  // Empty: the repository's web/.
    std::vector<std::string> extra_args;
    std::map<std::string, std::string> env;
  };

  // Starts the server and waits (up to 'timeout') for its "listening" log line; throws when
  // it exits first or does not come up.
  explicit ServerProcess(const Config& config,
                         std::chrono::seconds timeout = std::chrono::seconds(30)) {
    start(config);
    std::unique_lock lock(mutex_);
    const bool up = cv_.wait_for(lock, timeout, [this] { return port_ != 0 || eof_; });
    if (!up || port_ == 0) {
      lock.unlock();
      const std::string text = log_text();
      kill_hard();
      throw std::runtime_error("server did not start; log:\n" + text);
    }
  }

  // Starts the server without waiting; wait_exit() then gives its exit code.
  struct NoWait {};
  ServerProcess(const Config& config, NoWait) { start(config); }

  ~ServerProcess() {
    if (pid_ > 0) kill_hard();
    if (reader_.joinable()) reader_.join();
  }
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  unsigned short port() const { return port_; }
  pid_t pid() const { return pid_; }

  // Sends SIGTERM and waits for the exit code (-signal when killed by one).
  int terminate() {
    ::kill(pid_, SIGTERM);
    return wait_exit();
  }
  void kill_hard() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    wait_exit();
  }
  int wait_exit() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    if (reader_.joinable()) reader_.join();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }

  std::string log_text() const {
    const std::lock_guard lock(mutex_);
    std::string all;
    for (const std::string& l : lines_) all += l + "\n";
    return all;
  }
  // The structured log lines whose "msg" is 'msg'.
  std::vector<nlohmann::json> log_lines(const std::string& msg) const {
    const std::lock_guard lock(mutex_);
    std::vector<nlohmann::json> out;
    for (const std::string& l : lines_) {
      const auto j = nlohmann::json::parse(l, nullptr, false);
      if (!j.is_discarded() && j.is_object() && j.value("msg", "") == msg) out.push_back(j);
    }
    return out;
  }
  // Resident memory of the server, kB (VmRSS).
  long rss_kb() const {
    std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
    std::string key;
    while (status >> key) {
      if (key == "VmRSS:") {
        long kb = 0;
        status >> kb;
        return kb;
      }
    }
    return -1;
  }

 private:
  void start(const Config& config) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    std::vector<std::string> argv = {
        VLPG_CLI_PATH,
        "serve",
        "--port",
        "0",
        "--db",
        config.db.string(),
        "--world",
        std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house",
        "--web-root",
        config.web_root.empty() ? std::string(VLPG_SOURCE_DIR) + "/web" : config.web_root.string()};
    argv.insert(argv.end(), config.extra_args.begin(), config.extra_args.end());
    ChildEnvironment child_env(config.env);
    ChildArgs args(argv);
    const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      close(fds[0]);
      dup2(fds[1], 2);
      dup2(null, 1);
      execve(args.argv()[0], args.argv(), child_env.envp());
      _exit(127);
    }
    close(null);
    close(fds[1]);
    reader_ = std::thread([this, fd = fds[0]] { read_log(fd); });
  }

  void read_log(int fd) {
    std::string pending;
    char buf[4096];
    for (;;) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n <= 0) break;
      pending.append(buf, static_cast<std::size_t>(n));
      std::size_t nl;
      while ((nl = pending.find_first_of("\n\r")) != std::string::npos) {
        std::string line = pending.substr(0, nl);
        pending.erase(0, nl + 1);
        if (line.empty()) continue;
        const auto j = nlohmann::json::parse(line, nullptr, false);
        const std::lock_guard lock(mutex_);
        if (!j.is_discarded() && j.is_object() && j.value("msg", "") == "listening") {
          port_ = static_cast<unsigned short>(j.value("port", 0));
        }
        lines_.push_back(std::move(line));
        cv_.notify_all();
      }
    }
    close(fd);
    const std::lock_guard lock(mutex_);
    if (!pending.empty()) lines_.push_back(pending);
    eof_ = true;
    cv_.notify_all();
  }

  pid_t pid_ = -1;
  std::thread reader_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::string> lines_;
  unsigned short port_ = 0;
  bool eof_ = false;
};

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_API_SERVER_PROCESS_H_
