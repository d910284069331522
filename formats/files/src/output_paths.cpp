#include "shardkit/io/output_paths.h"

#include <sys/stat.h>

#include <filesystem>
#include <map>

#include "shardkit/io/atomic_file.h"

namespace shardkit::io {
namespace {

// One key per file: an existing file by device and inode (which sees through
// symlinks and hard links), a file yet to be made by its absolute, normalised path
// with the symlinks of its existing folders resolved. The prefixes keep the two
// kinds apart.
std::string file_key(const std::string& path) {
  // Appending, not "#" + ...: GCC 12 warns falsely (-Wrestrict) on literal + string&&.
  std::string key;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0)
    return key.append("#").append(std::to_string(st.st_dev)).append(":").append(std::to_string(st.st_ino));
  std::error_code ec;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return key.append("/").append(ec ? path : canonical.lexically_normal().string());
}

bool names_a_file(const NamedPath& p) { return !p.path.empty() && p.path != "-"; }

std::string spelled(const NamedPath& p) { return p.what + " " + p.path; }

}  // namespace

Status check_distinct_files(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  std::map<std::string, const NamedPath*> seen;
  for (const NamedPath& in : inputs)
    if (names_a_file(in)) seen.emplace(file_key(in.path), &in);
  for (const NamedPath& out : outputs) {
    if (!names_a_file(out)) continue;
    auto [it, added] = seen.emplace(file_key(out.path), &out);
    if (!added) return input_error(spelled(out) + ": the same file as " + spelled(*it->second));
  }
  return {};
}

Status check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  for (const NamedPath& out : outputs)
    if (Status s = check_output_path(out.path); !s) return s;
  return check_distinct_files(outputs, inputs);
}

}  // namespace shardkit::io
