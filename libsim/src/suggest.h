// "Did you mean" for misspelt names: the nearest candidate by edit distance.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shardkit::sim::detail {

// Edit distance with adjacent transpositions (optimal string alignment), ignoring
// ASCII case, so "gravty", "Gravtiy" and "gravity" are all near "Gravity".
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate, or "" when none is close enough to be a plausible typo.
// Ties go to the earlier candidate.
std::string_view nearest_name(std::string_view word, const std::vector<std::string_view>& candidates);

// "; did you mean 'X'?" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace shardkit::sim::detail
