#pragma once
// A measurement run in a forked child, so that its peak memory (the growth of the child's resident
// set) is its own and a crash in it ends the child, not the benchmark. For bench_arrangement and
// bench_boolean.
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>

namespace bench {

inline long maxrss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// The resident set now (KiB), from /proc/self/statm; 0 where it cannot be read.
inline long rss_kb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  long size = 0, resident = 0;
  const bool ok = std::fscanf(f, "%ld %ld", &size, &resident) == 2;
  std::fclose(f);
  return ok ? resident * (sysconf(_SC_PAGESIZE) / 1024) : 0;
}

template <class M>
struct ChildRun {
  M value{};            ///< what the measurement returned, when ok
  long peak_kb = 0;     ///< its peak resident set above the child's after warm()
  bool ok = false;      ///< the child sent its value back
  std::string failure;  ///< otherwise how the child ended ("killed by signal 11: Segmentation fault")
};

// Runs f in a child process; the child sends f's value back through a pipe (M is copied as bytes).
// The child first runs warm (a small run of the same method, and whatever input conversion should
// not count): a forked child does not inherit the parent's mappings of code and other file pages
// (Linux copies only the page tables of anonymous memory), so without it the child would count as
// the method's memory the code it faults in again (a sizeable part of a small input's peak). Its
// peak is then measured from what is resident after that: the current resident set as the base
// (ru_maxrss lags behind it after a fork) and the larger of ru_maxrss and the resident set at the
// end as the peak.
template <class M>
ChildRun<M> in_child(const std::function<M()>& f, const std::function<void()>& warm) {
  static_assert(std::is_trivially_copyable_v<M>, "the value crosses a pipe as bytes");
  ChildRun<M> run;
  // Free memory the parent's heap still holds is resident: a child reusing it would not count it
  // as its own, so how much it counted would depend on what the parent did before. Return it first.
  malloc_trim(0);
  int fd[2];
  if (pipe(fd) != 0) {
    run.failure = "no pipe";
    return run;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    run.failure = "no fork";
    return run;
  }
  if (pid == 0) {
    close(fd[0]);
    warm();
    const long before = std::max(maxrss_kb(), rss_kb());
    const M m = f();
    const long peak = std::max(maxrss_kb(), rss_kb()) - before;
    if (write(fd[1], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) _exit(1);
    if (write(fd[1], &peak, sizeof peak) != static_cast<ssize_t>(sizeof peak)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  // Pipes may hand a write over in parts.
  const auto read_all = [&](void* to, std::size_t n) {
    char* p = static_cast<char*>(to);
    while (n > 0) {
      const ssize_t k = read(fd[0], p, n);
      if (k <= 0) return false;
      p += k;
      n -= static_cast<std::size_t>(k);
    }
    return true;
  };
  M m;
  long peak = 0;
  const bool got = read_all(&m, sizeof m) && read_all(&peak, sizeof peak);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got) {
    run.value = m;
    run.peak_kb = peak;
    run.ok = true;
  } else if (WIFSIGNALED(status)) {
    run.failure = "killed by signal " + std::to_string(WTERMSIG(status)) + ": " + strsignal(WTERMSIG(status));
  } else {
    run.failure = "exited with status " + std::to_string(WEXITSTATUS(status)) + " before it reported";
  }
  return run;
}

}  // namespace bench
