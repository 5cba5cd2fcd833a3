// Names of singularity modes, objectives and solvers (quantize.hpp): the one list.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flexhex/quant/quantize.hpp"

namespace flexhex::quant {
namespace {

constexpr std::array<std::pair<std::string_view, SingularityMode>, 3> kModes{{
    {"fixed", SingularityMode::kFixed},
    {"flexible", SingularityMode::kFlexible},
    {"padded", SingularityMode::kPadded},
}};
constexpr std::array<std::pair<std::string_view, ObjectiveKind>, 2> kObjectives{{
    {"arc", ObjectiveKind::kArc},
    {"feature", ObjectiveKind::kFeature},
}};
constexpr std::array<std::pair<std::string_view, SolverKind>, 4> kSolvers{{
    {"auto", SolverKind::kAuto},
    {"isp", SolverKind::kIsp},
    {"exact", SolverKind::kExact},
    {"brute", SolverKind::kBrute},
}};

template <class Table, class E>
std::string_view nameOf(const Table& table, E value) {
  for (const auto& [name, v] : table)
    if (v == value) return name;
  return "unknown";
}

template <class Table>
std::vector<std::string> namesOf(const Table& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.first);
  return out;
}

template <class Table>
auto valueOf(const Table& table, std::string_view name)
    -> std::optional<typename Table::value_type::second_type> {
  for (const auto& [n, v] : table)
    if (n == name) return v;
  return std::nullopt;
}

}  // namespace

std::string_view toString(SingularityMode mode) {
  return nameOf(kModes, mode);
}
std::string_view toString(ObjectiveKind objective) {
  return nameOf(kObjectives, objective);
}
std::string_view toString(SolverKind solver) {
  return nameOf(kSolvers, solver);
}
std::vector<std::string> singularityModeNames() {
  return namesOf(kModes);
}
std::vector<std::string> objectiveNames() {
  return namesOf(kObjectives);
}
std::vector<std::string> solverNames() {
  return namesOf(kSolvers);
}
std::optional<SingularityMode> parseSingularityMode(std::string_view name) {
  return valueOf(kModes, name);
}
std::optional<ObjectiveKind> parseObjective(std::string_view name) {
  return valueOf(kObjectives, name);
}
std::optional<SolverKind> parseSolver(std::string_view name) {
  return valueOf(kSolvers, name);
}

}  // namespace flexhex::quant
