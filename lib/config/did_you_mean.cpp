#include "lib/config/did_you_mean.hpp"

#include <algorithm>

namespace sptune {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(1, (word.size() + 2) / 3);
  std::string best;
  std::size_t best_d = limit + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best_d <= limit ? best : std::string{};
}

std::string unknown_name_message(std::string_view what, std::string_view value, const std::vector<std::string>& allowed) {
  std::string msg = "unknown " + std::string(what) + " \"" + std::string(value) + "\"";
  const std::string guess = closest_name(value, allowed);
  if (!guess.empty()) msg += " (did you mean \"" + guess + "\"?)";
  std::string all;
  for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
  return msg + "; allowed: " + all;
}

}  // namespace sptune
