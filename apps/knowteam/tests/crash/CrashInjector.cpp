// A fault injector for crash tests, LD_PRELOAD'ed into a real process (`knowteam agent`): it
// interposes write(), fdatasync() and fsync() and, for files under one directory, counts them or
// kills the process with SIGKILL at one of them. Test use only (apps/knowteam/tests).
//
//   KNOWTEAM_CRASH_DIR         the directory whose files (and the directory itself) are watched
//   KNOWTEAM_CRASH_MODE        before-sync: at the KNOWTEAM_CRASH_AT-th sync (fdatasync or fsync)
//                                of a watched file, SIGKILL instead of syncing: the record is
//                                written, not synced — what a crash of the process leaves;
//                              torn: at the KNOWTEAM_CRASH_AT-th write() to a watched regular
//                                file, only the first half of its bytes are written, then SIGKILL
//   KNOWTEAM_CRASH_AT          1-based number of the sync or write that kills
//   KNOWTEAM_CRASH_COUNT_FILE  (instead of mode and number) count only: every watched sync and
//                              write is traced to this file as it happens ("sync 3 <path>",
//                              "write 4 <path>"), and at a normal exit the totals
//                              ("total syncs 6 writes 4")
//
// Without KNOWTEAM_CRASH_DIR everything passes through untouched. The project writes its record
// files with write() and syncs them with fdatasync()/fsync() (libs/core RecordFile), so these
// three calls are every durable write it makes; pwrite, writev and mmap are not watched.
#include <climits>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using WriteFunction = ssize_t (*)(int, const void*, size_t);
using SyncFunction = int (*)(int);

enum class Mode { PassThrough, Count, BeforeSync, Torn };

struct Settings {
  Mode mode = Mode::PassThrough;
  char dir[PATH_MAX] = {};
  std::size_t dirLength = 0;
  unsigned long crashAt = 0;
  int traceFd = -1;
};

Settings settings;  // written once, by the constructor, before the program's threads start
std::atomic<unsigned long> syncs{0};
std::atomic<unsigned long> writes{0};

template <typename Function>
Function real(const char* name) {
  return reinterpret_cast<Function>(dlsym(RTLD_NEXT, name));
}

WriteFunction realWrite() {
  static const WriteFunction function = real<WriteFunction>("write");
  return function;
}

void writeText(int fd, const char* text) {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = realWrite()(fd, text, left);
    if (n <= 0) {
      return;
    }
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void refuse(const char* what) {
  char line[512];
  std::snprintf(line, sizeof line, "knowteam crash injector: %s\n", what);
  writeText(2, line);
  _exit(125);
}

// The path of `fd` if it is a file (or directory, `directories`) under the watched directory.
bool watched(int fd, bool directories, char (&path)[PATH_MAX]) {
  struct stat status {};
  if (fstat(fd, &status) != 0 ||
      !(S_ISREG(status.st_mode) || (directories && S_ISDIR(status.st_mode)))) {
    return false;
  }
  char link[64];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n < 0) {
    return false;
  }
  path[n] = '\0';
  const std::size_t length = settings.dirLength;
  return std::strncmp(path, settings.dir, length) == 0 &&
         (path[length] == '\0' || path[length] == '/');
}

void trace(const char* kind, unsigned long number, const char* path) {
  if (settings.traceFd < 0) {
    return;
  }
  char line[PATH_MAX + 64];
  std::snprintf(line, sizeof line, "%s %lu %s\n", kind, number, path);
  writeText(settings.traceFd, line);
}

[[noreturn]] void crash(const char* kind, unsigned long number, const char* path) {
  char line[PATH_MAX + 96];
  std::snprintf(line, sizeof line, "knowteam crash injector: SIGKILL at %s %lu (%s)\n", kind,
                number, path);
  writeText(2, line);
  raise(SIGKILL);
  _exit(137);  // not reached: SIGKILL cannot be caught
}

// What a watched sync does: counts, and in before-sync mode kills at the chosen one.
void beforeSync(int fd) {
  char path[PATH_MAX];
  if (settings.mode == Mode::PassThrough || settings.mode == Mode::Torn ||
      !watched(fd, true, path)) {
    return;
  }
  const unsigned long number = ++syncs;
  trace("sync", number, path);
  if (settings.mode == Mode::BeforeSync && number == settings.crashAt) {
    crash("sync", number, path);
  }
}

unsigned long parseNumber(const char* text) {
  char* end = nullptr;
  const unsigned long value = std::strtoul(text, &end, 10);
  if (end == text || *end != '\0' || value == 0) {
    refuse("KNOWTEAM_CRASH_AT must be a positive number");
  }
  return value;
}

void configure() {
  const char* dir = std::getenv("KNOWTEAM_CRASH_DIR");
  if (dir == nullptr) {
    return;
  }
  if (realpath(dir, settings.dir) == nullptr) {
    refuse("KNOWTEAM_CRASH_DIR names no directory");
  }
  settings.dirLength = std::strlen(settings.dir);
  const char* countFile = std::getenv("KNOWTEAM_CRASH_COUNT_FILE");
  const char* mode = std::getenv("KNOWTEAM_CRASH_MODE");
  const char* at = std::getenv("KNOWTEAM_CRASH_AT");
  if (countFile != nullptr) {
    settings.traceFd = open(countFile, O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (settings.traceFd < 0) {
      refuse("cannot open KNOWTEAM_CRASH_COUNT_FILE");
    }
    settings.mode = Mode::Count;
  } else if (mode != nullptr && at != nullptr) {
    settings.crashAt = parseNumber(at);
    if (std::strcmp(mode, "before-sync") == 0) {
      settings.mode = Mode::BeforeSync;
    } else if (std::strcmp(mode, "torn") == 0) {
      settings.mode = Mode::Torn;
    } else {
      refuse("KNOWTEAM_CRASH_MODE must be before-sync or torn");
    }
  } else {
    refuse(
        "KNOWTEAM_CRASH_DIR needs KNOWTEAM_CRASH_COUNT_FILE, or KNOWTEAM_CRASH_MODE and "
        "KNOWTEAM_CRASH_AT");
  }
}

__attribute__((constructor)) void start() {
  configure();
}

__attribute__((destructor)) void finish() {
  if (settings.traceFd >= 0) {
    char line[96];
    std::snprintf(line, sizeof line, "total syncs %lu writes %lu\n", syncs.load(), writes.load());
    writeText(settings.traceFd, line);
    close(settings.traceFd);
    settings.traceFd = -1;
  }
}

}  // namespace

extern "C" ssize_t write(int fd, const void* buffer, size_t count) {
  char path[PATH_MAX];
  if (settings.mode != Mode::Count && settings.mode != Mode::Torn) {
    return realWrite()(fd, buffer, count);
  }
  if (count == 0 || !watched(fd, false, path)) {
    return realWrite()(fd, buffer, count);
  }
  const unsigned long number = ++writes;
  trace("write", number, path);
  if (settings.mode == Mode::Torn && number == settings.crashAt) {
    if (count / 2 > 0) {
      realWrite()(fd, buffer, count / 2);
    }
    crash("write", number, path);
  }
  return realWrite()(fd, buffer, count);
}

extern "C" int fdatasync(int fd) {
  static const SyncFunction function = real<SyncFunction>("fdatasync");
  beforeSync(fd);
  return function(fd);
}

extern "C" int fsync(int fd) {
  static const SyncFunction function = real<SyncFunction>("fsync");
  beforeSync(fd);
  return function(fd);
}
