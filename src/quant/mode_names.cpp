// Names of modes and objectives: one table each, read both ways.
#include "flexhex/quant/mode_names.hpp"

#include <array>
#include <utility>

namespace flexhex::quant {
namespace {

constexpr std::array<std::pair<SingularityMode, const char*>, 3> kModes{{
    {SingularityMode::kFixed, "fixed"},
    {SingularityMode::kFlexible, "flexible"},
    {SingularityMode::kPadded, "padded"},
}};

constexpr std::array<std::pair<ObjectiveKind, const char*>, 2> kObjectives{{
    {ObjectiveKind::kArc, "arc"},
    {ObjectiveKind::kFeature, "feature"},
}};

template <class Table, class Value>
const char* nameIn(const Table& table, Value value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "unknown";
}

template <class Table>
auto parseIn(const Table& table, std::string_view name)
    -> std::optional<typename Table::value_type::first_type> {
  for (const auto& [v, n] : table)
    if (name == n) return v;
  return std::nullopt;
}

}  // namespace

const char* singularityModeName(SingularityMode mode) {
  return nameIn(kModes, mode);
}
std::optional<SingularityMode> parseSingularityMode(std::string_view name) {
  return parseIn(kModes, name);
}

const char* objectiveKindName(ObjectiveKind kind) {
  return nameIn(kObjectives, kind);
}
std::optional<ObjectiveKind> parseObjectiveKind(std::string_view name) {
  return parseIn(kObjectives, name);
}

}  // namespace flexhex::quant
