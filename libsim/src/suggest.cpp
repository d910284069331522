#include "suggest.h"

#include <algorithm>

namespace shardkit::sim::detail {
namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }
char same(char c) { return c; }

// Longer words tolerate more typos; a third of the word keeps "x" from matching "at".
std::size_t tolerance(std::string_view word) { return std::max<std::size_t>(1, word.size() / 3); }

constexpr std::size_t kLongestWord = 64;  // past this nothing is a typo, and the table stays small

// Optimal string alignment distance, comparing characters after fold().
std::size_t osa_distance(std::string_view a, std::string_view b, char (*fold)(char)) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      std::size_t cost = fold(a[i - 1]) == fold(b[j - 1]) ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && fold(a[i - 1]) == fold(b[j - 2]) && fold(a[i - 2]) == fold(b[j - 1]))
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  }
  return at(n, m);
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) { return osa_distance(a, b, lower); }

std::string_view nearest_name(std::string_view word, const std::vector<std::string_view>& candidates) {
  if (word.empty() || word.size() > kLongestWord) return {};
  // Case is ignored, except to break ties: "sorce" suggests "source", "Sorce" "Source".
  std::string_view best;
  std::size_t best_distance = 0, best_exact = 0;
  for (std::string_view candidate : candidates) {
    std::size_t d = edit_distance(word, candidate);
    if (d > tolerance(word)) continue;
    std::size_t exact = osa_distance(word, candidate, same);
    if (best.empty() || d < best_distance || (d == best_distance && exact < best_exact)) {
      best = candidate;
      best_distance = d;
      best_exact = exact;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string_view best = nearest_name(word, candidates);
  return best.empty() ? std::string() : "; did you mean '" + std::string(best) + "'?";
}

}  // namespace shardkit::sim::detail
