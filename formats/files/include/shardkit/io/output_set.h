// Several output files written as one commit: each goes to a temporary file in its
// destination's folder, and only when every one of them is written are they all
// renamed over their destinations. A failed or killed run therefore leaves the old
// set of files or the new one, never a mix (docs/robustness.md, "Outputs and signals").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shardkit/io/byte_pieces.h"
#include "shardkit/result.h"

namespace shardkit::io {

class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();  // removes the temporary files of a set that was not committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Writes the bytes to a temporary file beside `path`; "-" keeps them for standard
  // output, which is written at commit time. Nothing reaches `path` before commit().
  Status stage(const std::string& path, const std::vector<std::uint8_t>& bytes);
  Status stage(const std::string& path, std::string_view text);
  // The same for bytes in pieces, written with writev as they lie.
  Status stage(const std::string& path, const BytePieces& bytes);

  // Writes the standard-output part, then renames every temporary file over its
  // destination, in the order staged. SIGINT and SIGTERM wait for the renames.
  Status commit();

 private:
  struct Staged {
    std::string path, temp;
    int slot = -1;  // in the signal handler's table of temporary files
  };
  std::vector<Staged> files_;
  std::vector<std::uint8_t> stdout_bytes_;
  bool to_stdout_ = false;
  void discard();
};

// A writer of one file, as a set of one: `stage(set)` stages it, then the set commits.
template <class Stage>
Status write_alone(Stage&& stage) {
  OutputSet set;
  if (Status s = stage(set); !s) return s;
  return set.commit();
}

// Makes SIGINT and SIGTERM remove the temporary files of every set being written
// and exit with 130 and 143 (128 + the signal), after "TOOL: interrupted" on stderr.
// `tool` must live for the process (a string literal).
void remove_temporary_files_on_signals(const char* tool);

}  // namespace shardkit::io
