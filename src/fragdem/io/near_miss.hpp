// "Did you mean `young`?": the closest candidate to a misspelt key or name.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fragdem::io {

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions), ignoring case.
[[nodiscard]] int edit_distance(std::string_view a, std::string_view b);

// The candidate within a third of its length (at least 1) of `word`, closest first; none if
// nothing is that close.
[[nodiscard]] std::optional<std::string> closest_match(std::string_view word,
                                                       const std::vector<std::string>& candidates);

// "; did you mean `X`?" or "" — ready to append to a message.
[[nodiscard]] std::string did_you_mean(std::string_view word,
                                       const std::vector<std::string>& candidates);

}  // namespace fragdem::io
