#pragma once
// Levenshtein distance, for the did-you-mean suggestions of misspelt names.

#include <cstddef>
#include <string_view>

namespace saltbed {

// Insertions, deletions and substitutions that turn a into b.
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace saltbed
