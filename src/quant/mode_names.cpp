// Names of modes and objectives, read both ways.
#include "flexhex/quant/mode_names.hpp"

#include <array>
#include <utility>

namespace flexhex::quant {
namespace {

constexpr std::array<std::pair<ObjectiveKind, const char*>, 2> kObjectives{{
    {ObjectiveKind::kArc, "arc"},
    {ObjectiveKind::kFeature, "feature"},
}};

}  // namespace

std::optional<SingularityMode> parseSingularityMode(std::string_view name) {
  for (const SingularityMode mode :
       {SingularityMode::kFixed, SingularityMode::kFlexible, SingularityMode::kPadded})
    if (name == modeName(mode)) return mode;
  return std::nullopt;
}

const char* objectiveKindName(ObjectiveKind kind) {
  for (const auto& [k, name] : kObjectives)
    if (k == kind) return name;
  return "unknown";
}

std::optional<ObjectiveKind> parseObjectiveKind(std::string_view name) {
  for (const auto& [k, n] : kObjectives)
    if (name == n) return k;
  return std::nullopt;
}

}  // namespace flexhex::quant
