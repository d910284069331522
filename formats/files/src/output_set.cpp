#include "shardkit/io/output_set.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/uio.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>
#include <vector>

#include "shardkit/io/atomic_file.h"

namespace shardkit::io {
namespace {

// The temporary files being written, where a signal handler can reach them: a fixed
// table (a handler may not allocate or lock), each slot free, being filled, or live.
// render writes at most one frame per job (64 jobs at most) at a time, so 128 slots
// never run out in practice.
constexpr int kSlots = 128;
constexpr std::size_t kNameBytes = 4096;  // PATH_MAX
enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };
struct Slot {
  std::atomic<int> state{kFree};
  char name[kNameBytes];
};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");
Slot g_slots[kSlots];
std::atomic<int> g_committing{0};      // sets renaming now: a signal waits for them
std::atomic<int> g_pending_signal{0};  // the signal that arrived meanwhile
const char* g_tool = "shardkit";

// Claims a slot and publishes `name` in it before the file exists, so that no
// moment has a file the handler does not know of. -1 when the table is full.
// (create_temporary has checked that the name fits.)
int claim_slot(const std::string& name) {
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[i].name, name.c_str(), name.size() + 1);
    g_slots[i].state.store(kLive);
    return i;
  }
  return -1;
}

void release_slot(int slot) {
  if (slot >= 0) g_slots[slot].state.store(kFree);
}

void write_stderr(const char* text) {
  ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

// Async-signal-safe: unlink, write and _exit only.
[[noreturn]] void remove_temporaries_and_exit(int sig) {
  for (Slot& slot : g_slots)
    if (slot.state.load() == kLive) ::unlink(slot.name);
  write_stderr(g_tool);
  write_stderr(sig == SIGINT ? ": interrupted\n" : ": terminated\n");
  ::_exit(128 + sig);
}

extern "C" void on_signal(int sig) {
  // Storing first and looking again after pairs with finish_commit(): one of the
  // two always sees the other, so a signal during the renames is never lost.
  if (g_committing.load() > 0) {
    g_pending_signal.store(sig);
    if (g_committing.load() > 0) return;
  }
  remove_temporaries_and_exit(sig);
}

void start_commit() { g_committing.fetch_add(1); }

void finish_commit() {
  if (g_committing.fetch_sub(1) == 1)
    if (int sig = g_pending_signal.load(); sig != 0) remove_temporaries_and_exit(sig);
}

Status cannot_write(const std::string& path, int error = errno) {
  return input_error(path + ": cannot write: " + std::strerror(error));
}

Status write_all(int fd, const std::uint8_t* data, std::size_t size, const std::string& name) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return cannot_write(name);
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return {};
}

// writev in batches of at most IOV_MAX pieces; a short write resumes inside its piece.
Status write_all(int fd, const BytePieces& bytes, const std::string& name) {
  const auto& pieces = bytes.pieces;
  std::vector<iovec> batch;
  std::size_t next = 0, skip = 0;  // the first piece not wholly written, and its bytes written
  while (next < pieces.size()) {
    batch.clear();
    for (std::size_t k = next; k < pieces.size() && batch.size() < IOV_MAX; ++k) {
      const std::size_t from = k == next ? skip : 0;
      batch.push_back({const_cast<std::uint8_t*>(pieces[k].data()) + from, pieces[k].size() - from});
    }
    ssize_t n = ::writev(fd, batch.data(), static_cast<int>(batch.size()));
    if (n < 0) {
      if (errno == EINTR) continue;
      return cannot_write(name);
    }
    auto left = static_cast<std::size_t>(n);
    while (next < pieces.size() && left >= pieces[next].size() - skip) {
      left -= pieces[next].size() - skip;
      skip = 0;
      ++next;
    }
    skip += left;
  }
  return {};
}

// ".NAME.tmp-PID-N" beside the destination: the same folder keeps rename() atomic,
// and the process id and a counter make it unique among running processes.
std::string temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
  std::string name = ".";  // appended, not "." + ...: GCC 12 warns falsely (-Wrestrict) on literal + string&&
  name.append(target.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  name.append("-").append(std::to_string(counter.fetch_add(1)));
  return (dir / name).string();
}

// A new file (never one that exists) under a published name; mode 0666 less the
// umask, as a plain open would give.
Result<int> create_temporary(const std::string& path, std::string& temp, int& slot) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp = temporary_name(path);
    if (temp.size() >= kNameBytes) return input_error(path + ": cannot write: the path is too long");
    slot = claim_slot(temp);
    if (slot < 0) return internal_error(path + ": cannot write: too many output files at once");
    int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    const int error = errno;
    release_slot(slot);
    slot = -1;
    if (error != EEXIST) return cannot_write(path, error).error();
  }
  return input_error(path + ": cannot write: no free temporary name");
}

// A test hook (docs/robustness.md): hold every commit for this many milliseconds
// after its files are written, so a test can signal a run whose temporary files exist.
void hold_for_tests() {
  const char* ms = std::getenv("SHARDKIT_TEST_HOLD_COMMIT_MS");
  if (ms && *ms) std::this_thread::sleep_for(std::chrono::milliseconds(std::atoi(ms)));
}

}  // namespace

OutputSet::~OutputSet() { discard(); }

void OutputSet::discard() {
  for (const Staged& f : files_) {
    if (!f.temp.empty()) ::unlink(f.temp.c_str());
    release_slot(f.slot);
  }
  files_.clear();
}

Status OutputSet::stage(const std::string& path, std::string_view text) {
  return stage(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

Status OutputSet::stage(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  BytePieces one;
  one.add(bytes.data(), bytes.size());
  return stage(path, one);
}

Status OutputSet::stage(const std::string& path, const BytePieces& bytes) {
  if (path == "-") {
    stdout_bytes_ = bytes.joined();
    to_stdout_ = true;
    return {};
  }
  if (Status s = check_output_path(path); !s) return s;
  Staged file{path, "", -1};
  Result<int> fd = create_temporary(path, file.temp, file.slot);
  if (!fd) return fd.error();
  files_.push_back(file);  // from here on discard() removes it
  Status status = write_all(*fd, bytes, path);
  if (::close(*fd) != 0 && status.ok()) status = cannot_write(path);
  return status;
}

Status OutputSet::commit() {
  hold_for_tests();
  if (to_stdout_) {
    to_stdout_ = false;  // written once, even if commit() is called again
    if (Status s = write_all(STDOUT_FILENO, stdout_bytes_.data(), stdout_bytes_.size(), "<stdout>"); !s) return s;
  }
  start_commit();
  Status status;
  for (Staged& f : files_) {
    if (std::rename(f.temp.c_str(), f.path.c_str()) != 0) {
      status = cannot_write(f.path);
      break;
    }
    f.temp.clear();  // renamed: nothing left to remove
  }
  discard();
  finish_commit();
  return status;
}

void remove_temporary_files_on_signals(const char* tool) {
  g_tool = tool;
  struct sigaction action {};
  action.sa_handler = on_signal;
  // Each blocks the other while it runs, so the first signal's exit code stands.
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

}  // namespace shardkit::io
